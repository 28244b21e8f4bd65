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
    Foam::mppic1D::thetaRunSum

Description
    Sum of hat-weighted parcel volumes into the padded cells (theta [23],
    [40]), chunk by chunk, in parcel order.

    Consecutive parcels of one segment (the parcels are kept sorted) add
    into registers, and a segment's total goes to memory once per run. A
    chunk whose parcels lie in one segment, or in two neighbouring ones
    when they have one volume, is summed in eight lanes (vectorised) and
    the lanes added in a fixed order: the result depends
    on the parcels and the chunk boundaries only, so every caller (the
    parcel move, a restart) that sums the same parcels in the same chunks
    gets the same bits.

SourceFiles
    thetaRunSumI.H
    thetaRunSum.C

\*---------------------------------------------------------------------------*/

#ifndef mppic1D_thetaRunSum_H
#define mppic1D_thetaRunSum_H

#include "scalarField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace mppic1D
{

/*---------------------------------------------------------------------------*\
                         Class thetaRunSum Declaration
\*---------------------------------------------------------------------------*/

class thetaRunSum
{
    // Private Data

        //- Padded cell sums (index = cell + 1; segment k adds to k, k + 1)
        scalarField& pad_;

        //- Segment of the current run and its lower and upper sums (one
        //  array: start zeroes both in one store, which the vectorised
        //  addition of both in addLanes then reads whole)
        label k_;
        scalar run_[2];


    // Private Member Functions

        //- Close the current run and start one in segment k
        inline void start(const label k);


public:

    // Constructors

        //- Add to pad (not zeroed here)
        explicit thetaRunSum(scalarField& pad);


    // Member Functions

        //- Add m parcels: segment k, upper weight w, volume vol
        void add
        (
            const label m,
            const label* k,
            const scalar* w,
            const scalar* vol
        );

        //- add, given the range kMin .. kMax of the segments k (neighbours:
        //  kMax - kMin <= 1) and whether the m volumes are one (equal bits)
        void add
        (
            const label m,
            const label* k,
            const scalar* w,
            const scalar* vol,
            const label kMin,
            const label kMax,
            const bool oneVolume
        );

        //- Add n parcels of one segment k and one volume vol, given the
        //  sum of their weights w in eight lanes (simdLanes.H)
        inline void addLanes
        (
            const label k,
            const scalar n,
            const scalar vol,
            const scalar* w
        );

        //- Add m parcels of one volume vol in segments kMin, kMax
        //  (kMax - kMin <= 1) given the lanes of thetaSegments (simdKernels:
        //  the weights in the lower and upper segment, the number in the
        //  upper one)
        inline void addSegmentLanes
        (
            const label m,
            const label kMin,
            const label kMax,
            const scalar vol,
            const scalar lanes[3][8]
        );

        //- Add parcels of one segment k given the lanes of thetaVolumes
        //  (simdKernels: their (1 - w) vol and w vol)
        inline void addVolumeLanes(const label k, const scalar lanes[2][8]);

        //- Write the last run into the padded cells
        void finish();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace mppic1D
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "thetaRunSumI.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
