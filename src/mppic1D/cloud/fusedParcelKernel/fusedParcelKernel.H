/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | OpenFOAM: The Open Source CFD Toolbox
   \\    /   O peration     |
    \\  /    A nd           | mppicDenseFoam: 1D MP-PIC for dense
     \\/     M anipulation  | particulate flows (Andrews & O'Rourke 1996)
-------------------------------------------------------------------------------
License
    This file is part of mppicDenseFoam, built on OpenFOAM.

    mppicDenseFoam is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by the
    Free Software Foundation, either version 3 of the License, or (at your
    option) any later version. See <http://www.gnu.org/licenses/>.

Class
    Foam::mppic1D::fusedParcelKernel

Description
    The arithmetic of the fused parcel pass over a chunk of parcels: the
    final update [35] and [19] with the D of x~ [24] and its upwind cell
    [33], then the segment and hat weight of x^{n+1} (for theta^{n+1}
    [23]) and of the next step's x~ (for its sums [40], [A1]-[A6]).

    On a uniform column the loops are those of simdKernels (one source,
    simdKernelsTemplates.H, compiled per instruction set and chosen at
    load): moveInLanes for a chunk whose x~ lie in one segment or two
    neighbouring ones, in one loop of eight lanes that also forms the
    chunk's sums per segment, and move for the others. A graded column
    uses columnMesh's binary search. Every path's segments, weights and
    sums are those of columnMesh, thetaRunSum and faceRunSum to the last
    bit (parcelMotion.H; the library is built without floating-point
    contraction), so that theta summed is what a restart recomputes.

SourceFiles
    fusedParcelKernel.C

\*---------------------------------------------------------------------------*/

#ifndef mppic1D_fusedParcelKernel_H
#define mppic1D_fusedParcelKernel_H

#include "columnMesh.H"
#include "speciesIndex.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace mppic1D
{

/*---------------------------------------------------------------------------*\
                      Class fusedParcelKernel Declaration
\*---------------------------------------------------------------------------*/

class fusedParcelKernel
{
public:

    //- Largest chunk of parcels a call takes
    static const label maxChunk = 256;

    //- Per-step inputs
    struct inputs
    {
        //- Time step [s] and wall restitution
        scalar dt, e;

        //- [35] as v^{n+1} = B v^n + A, per species, segment and sign of
        //  v^n (index 2 (s (N + 1) + k) + (v > 0)): B = 1/(1 + dt D) and
        //  A = B dt a_k + dt D/(1 + dt D) u~_k, with the D of the upwind
        //  cell [33] and the non-drag acceleration a_k of segment k
        const scalar* B;
        const scalar* A;

        //- Species of each parcel (null: one species)
        const speciesIndex* typeId;

        //- Per segment, the stress acceleration's change towards the lower
        //  and upper segment (mppicColumn::accLo_, accHi_); null: none
        const scalar* accLo;
        const scalar* accHi;

        //- 2 (s (N + 1) + k) + span when the chunk's x~ all lie in
        //  segments k .. k + span (span 0 or 1) and its parcels are of
        //  species s (the last step's nextCode), else -1
        label code;

        //- A bound on |v^n| of every parcel (GREAT: none known). Below a
        //  quarter cell per step, an x~ in a segment away from the walls
        //  was not reflected
        scalar speedBound;
    };

    //- Per-parcel results of a chunk
    struct outputs
    {
        //- Segment and upper hat weight of x^{n+1}
        label* kNew;
        scalar* wNew;

        //- Segment and upper hat weight of the next step's x~
        label* kNext;
        scalar* wNext;

        //- Largest |v^{n+1}| so far, in eight lanes (updated)
        scalar* vMax;

        //- inputs::code of the next x~ (the next step's code)
        label nextCode;
    };

    //- The constants of a uniform column (rdx 0: graded)
    struct uniformColumn
    {
        label N;
        scalar lo, hi, xc0, rdx;
    };

    //- A chunk's sums from moveInLanes, of parcels of one volume, per
    //  segment (lower, upper) in eight lanes (lane l holds the parcels
    //  j = l mod 8, as thetaRunSum and faceRunSum sum them). The numbers
    //  of parcels (integers: exact in any order) are in lane 0, the other
    //  lanes 0
    struct laneSums
    {
        //- Whether all x^{n+1}, and all next x~, lie in segments
        //  k .. k + span
        bool newFits, nextFits;
        label k, span;

        //- Sum of the upper weights at x^{n+1} and at the next x~, and
        //  the number of parcels in the upper segment
        scalar wNew[2][8], wNext[2][8], nHiNew[8], nHiNext[8];

        //- Those numbers in the upper segment, summed over the lanes
        scalar nHiNewTotal, nHiNextTotal;

        //- At the next x~: number of parcels with v > 0, sum of v over
        //  those and over the others
        scalar nUp[2][8], vUp[2][8], vDn[2][8];
    };


private:

    // Private Data

        const columnMesh& column_;

        //- Uniform-column constants
        const uniformColumn uniform_;


    // Private Member Functions

        //- Chunk on a graded column
        void moveGraded
        (
            const label p0,
            const label m,
            scalar* __restrict__ x,
            scalar* __restrict__ v,
            const inputs& in,
            outputs& out
        ) const;


public:

    // Constructors

        explicit fusedParcelKernel(const columnMesh& column);


    // Member Functions

        //- The constants of the column (rdx 0: graded)
        const uniformColumn& uniform() const
        {
            return uniform_;
        }

        //- nextCode of a chunk from kNext and the species
        static label chunkCode
        (
            const label m,
            const label* kNext,
            const speciesIndex* typeId,
            const label N
        );

        //- Move parcels p0 .. p0 + m - 1 and locate their x^{n+1} and next
        //  x~ (outputs indexed 0 .. m - 1)
        void move
        (
            const label p0,
            const label m,
            scalar* x,
            scalar* v,
            const inputs& in,
            outputs& out
        ) const;

        //- Whether moveInLanes takes a chunk of m parcels: a uniform
        //  column, a chunk of whole lanes (m a multiple of 8: the last
        //  chunk too, mostly) whose x~ lie in one segment or two
        //  neighbouring ones and whose parcels are of one species
        //  (in.code)
        bool inLanes(const label m, const inputs& in) const
        {
            return uniform_.rdx > 0 && m > 0 && m % 8 == 0 && in.code >= 0;
        }

        //- move for a chunk that inLanes takes, in one loop of lanes that
        //  also forms the chunk's sums per segment, on the guess that
        //  x^{n+1}, and the next x~, lie in the segments of x~ too. Where
        //  a guess fails (sums.newFits or nextFits false), the segments
        //  and weights are in out as move leaves them and the caller sums
        //  those. The sums equal those of thetaRunSum::add and
        //  faceRunSum::add on move's outputs to the last bit
        void moveInLanes
        (
            const label p0,
            const label m,
            scalar* x,
            scalar* v,
            const inputs& in,
            outputs& out,
            laneSums& sums
        ) const;

        //- Locate the next x~ only (the parcels do not move)
        void locateNext
        (
            const label p0,
            const label m,
            const scalar* x,
            const scalar* v,
            const speciesIndex* typeId,
            const scalar dt,
            outputs& out
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace mppic1D
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
