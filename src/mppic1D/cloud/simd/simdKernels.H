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
    Foam::mppic1D::simdKernels

Description
    The parcel loops of the library (the fused kernel on a uniform column,
    the drag per parcel at x~, its face sums and the move with it, the
    lane sums of
    thetaRunSum and faceRunSum, the sort check), one
    source (simdKernelsTemplates.H over simdLanes.H) compiled once per
    instruction set, and the table of the one taken: chosen once, when
    the library loads, as the widest the processor runs:

        avx512  8 lanes a register  (x86-64 with AVX-512F)
        avx2    4                   (x86-64 with AVX2)
        sse2    2                   (any x86-64; neon on aarch64)
        scalar  1                   (any processor)

    The environment variable MPPIC_SIMD (avx512, avx2, sse2, neon or
    scalar), read at load, forces one; a name that is not one of these,
    or a path this processor cannot run, stops the run when the model
    starts (check). Every path gives the same bits: lane l holds parcel
    j = l mod 8 of a chunk whatever the register width.

SourceFiles
    simdKernels.C
    simdKernelsScalar.C
    simdKernelsVector2.C
    simdKernelsAvx2.C
    simdKernelsAvx512.C

\*---------------------------------------------------------------------------*/

#ifndef mppic1D_simdKernels_H
#define mppic1D_simdKernels_H

#include "fusedParcelKernel.H"
#include "dragLaw.H"
#include "parcelForcing.H"
#include "parcelArrays.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace mppic1D
{

/*---------------------------------------------------------------------------*\
                         Class simdKernels Declaration
\*---------------------------------------------------------------------------*/

struct simdKernels
{
    typedef fusedParcelKernel::uniformColumn column;
    typedef fusedParcelKernel::inputs inputs;
    typedef fusedParcelKernel::outputs outputs;
    typedef fusedParcelKernel::laneSums laneSums;

    //- The drag per parcel at x~ (provisional): the model's law, with
    //  the gas state at n [31], [32] (padded rho_G, face u_G) and the time
    //  step; drag false: no drag (D is not formed)
    struct dragInputs
    {
        dragLaw law;
        bool drag;
        const scalar* rhoG;
        const scalar* uFace;
        scalar dt;

        //- dragVoidFraction interpolated (else the upwind cell's [33])
        bool interpolateEps;

        //- Whether the m parcels share one radius (D_s then formed once)
        bool oneRadius;

        //- With D_s per parcel and one nParticle, that nParticle: the
        //  kernels form the parcel volumes of the radii where they use
        //  them (parcelArrays::volumeOf; no volumes pass); 0: volumes
        //  given
        scalar volumeNumber;
    };

    //- The sums of stressInterpolation conservative (doc/scheme.md
    //  section 5.2.2) in dragSums: whether asked for, and the narrow hat's
    //  share beta of the weights (parcelForcing::faceWeights)
    struct weightInputs
    {
        bool sum;
        scalar beta;
    };

    //- The number of terms of dragSums: vol and the five of the sums, and
    //  with the weights the four of vol lo, vol hi, vol b lo, vol b hi
    static constexpr label nTerms = 6, nWeightedTerms = 10;

    //- The parcel update [35], [19] of parcels whose x~ segment, weight
    //  and D are given (moveDragged): the non-drag acceleration and u~_G
    //  per segment, the stress acceleration's change towards the lower and
    //  upper segment (null: not interpolated), the time step and the wall
    //  restitution
    struct draggedMove
    {
        const scalar* acc;
        const scalar* accLo;
        const scalar* accHi;
        const scalar* uGas;
        scalar dt, e;
        bool drag;

        //- The drag law of the sums where the move forms D again (no Re
        //  term: D_s times the factor of the cell, or of the cells at the
        //  weight of x~, dragSums' operations in their order); null: D
        //  given
        const dragInputs* law;

        //- dragInputs::volumeNumber: the volumes of a chunk in one
        //  interior segment formed of the radii (vol not read); 0: vol
        scalar volumeNumber;
    };

    //- Name of the path (MPPIC_SIMD) and scalars a register
    const char* name;
    label width;

    //- fusedParcelKernel::move on a uniform column (chunk x + p0 ..)
    void (*moveUniform)
    (
        const column&, const label p0, const label m, scalar* x,
        scalar* v, const inputs&, outputs&
    );

    //- fusedParcelKernel::moveInLanes
    void (*moveInLanes)
    (
        const column&, const label p0, const label m, scalar* x,
        scalar* v, const inputs&, outputs&, laneSums&
    );

    //- thetaRunSum::add of m parcels in segments kMin, kMin + 1: lanes of
    //  the lower weights, the upper weights and the number in the upper
    //  segment
    void (*thetaSegments)
    (
        const label m, const label* k, const scalar* w, const label kMin,
        scalar lanes[3][8]
    );

    //- thetaRunSum::add of m parcels in one segment: lanes of the lower
    //  and upper weights times the volumes
    void (*thetaVolumes)
    (
        const label m, const scalar* w, const scalar* vol,
        scalar lanes[2][8]
    );

    //- faceRunSum::add of m parcels of one volume in segments kMin,
    //  kMin + 1: per segment lanes of the number with v > 0, the sum of v
    //  over those and over the others, and the number in the upper one
    void (*faceSegments)
    (
        const label m, const label* k, const scalar* v, const label kMin,
        scalar lanes[2][4][8]
    );

    //- faceRunSum::add of m parcels in one segment: lanes of the volume
    //  with v > 0, with v <= 0, and volume times v for either
    void (*faceVolumes)
    (
        const label m, const scalar* vol, const scalar* v,
        scalar lanes[4][8]
    );

    //- On a uniform column, the segment k and upper weight w of the x~
    //  [24] of m parcels (x, v, radius r as stored) and their D [6],
    //  [31]-[33] from the drag law (the drag per parcel)
    void (*provisional)
    (
        const column&, const label m, const scalar* x, const scalar* v,
        const float* r, const dragInputs&, label* k, scalar* w, scalar* D
    );

    //- On a uniform column, [35] with the D of x~ (segment k, weight w:
    //  D given, or with draggedMove::law formed of the radii r as stored,
    //  r[0] alone where the parcels share one) and [19] of m parcels,
    //  reflected at the walls; the segment and weight of x^{n+1}, the
    //  range kNewRange of those segments and the largest |v^{n+1}| so far
    //  in eight lanes. k null: every x~ in segment kOne, D given and
    //  the stress acceleration not interpolated (k and w not read); in an
    //  interior segment such a chunk may be summed for theta^{n+1} too
    //  (summed 1: thetaRunSum::addSegmentLanes' lanes of one volume,
    //  theta[0 .. 2]; 2: with the volumes vol that differ (null: one),
    //  thetaRunSum::addVolumeLanes' of one segment, theta[0 .. 1]; kNew
    //  and wNew not formed; with draggedMove::volumeNumber the volumes
    //  of the radii, summed 1 where the radii are one); otherwise summed 0
    void (*moveDragged)
    (
        const column&, const label m, scalar* x, scalar* v, const label* k,
        const scalar* w, const scalar* D, const float* r, const draggedMove&,
        const label kOne, const scalar* vol, label* kNew, scalar* wNew,
        label kNewRange[2], scalar* vMax, scalar theta[3][8], label& summed
    );

    //- The sums of m > 0 parcels of the drag per parcel on a uniform
    //  column (x, v, radius r as stored, volume vol, oneVolume: vol[0] for
    //  all): the range kMin .. kMax of the segments of x~, D as provisional
    //  forms it (0 without drag); for segments kMin, kMin + 1 (kMax - kMin
    //  <= 1), per segment lanes of vol and of the five terms of the sums:
    //  the face-sum terms [A1]-[A6] of dragLaw::faceTerms (vol b, vol D b,
    //  vol D b v) and theta(x~)'s [40] (1 - w) vol and w vol, and where
    //  the weights are asked for vol lo, vol hi, vol b lo and vol b hi
    //  (parcelForcing::faceWeights of w); otherwise the segment k and
    //  weight w of each x~ and the terms but vol into t. With
    //  dragInputs::volumeNumber vol is not read: the volumes formed, and
    //  into vol where the terms go into t
    void (*dragSums)
    (
        const column&, const label m, const scalar* x, const scalar* v,
        const float* r, scalar* vol, const bool oneVolume,
        const dragInputs&, const weightInputs&, label* k,
        scalar* w, scalar* D, label& kMin, label& kMax,
        scalar t[nWeightedTerms - 1][fusedParcelKernel::maxChunk],
        scalar lanes[2][nWeightedTerms][8]
    );

    //- On a uniform column, the range kMin .. kMax of the segments of
    //  the x~ [24] of m > 0 parcels (reflected at the walls), as the sums
    //  locate them
    void (*segmentRange)
    (
        const column&, const label m, const scalar* x, const scalar* v,
        const scalar dt, label& kMin, label& kMax
    );

    //- parcelArrays::volumes of m parcels of nParticle nP (null: n0 for
    //  all) and radius r as stored: parcelArrays::volumeOf each
    void (*volumes)
    (
        const label m, const scalar* nP, const scalar n0, const float* r,
        scalar* vol
    );

    //- mppicColumn::sorted on a uniform column: the number of parcels
    //  whose sort key (segment nS + species) is below the last one's
    label (*descents)
    (
        const label n, const scalar* x, const speciesIndex* typeId,
        const label N, const label nS, const scalar xc0, const scalar rdx
    );


    // Static Member Functions

        //- The path taken (chosen at load)
        static const simdKernels& active();

        //- Every path compiled into the library, widest first, and
        //  whether this processor runs it
        static label nCompiled();
        static const simdKernels& compiled(const label i);
        static bool runs(const simdKernels& k);

        //- How the path was chosen ("MPPIC_SIMD", or the widest this
        //  processor runs)
        static const char* chosenBy();

        //- Stop (FatalError) when MPPIC_SIMD names no path, or one this
        //  processor cannot run
        static void check();
};


//- The paths, defined in their translation units (compiled only on the
//  processors that have them)
extern const simdKernels simdKernelsScalar;
extern const simdKernels simdKernelsVector2;
#if defined(__x86_64__)
extern const simdKernels simdKernelsAvx2;
extern const simdKernels simdKernelsAvx512;
#endif


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace mppic1D
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
