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

\*---------------------------------------------------------------------------*/

#include "thetaRunSum.H"
#include "simdKernels.H"
#include "simdLanes.H"
#include "segmentSpan.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::mppic1D::thetaRunSum::thetaRunSum(scalarField& pad)
:
    pad_(pad),
    k_(0),
    run_{0, 0}
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::mppic1D::thetaRunSum::add
(
    const label m,
    const label* __restrict__ k,
    const scalar* __restrict__ w,
    const scalar* __restrict__ vol
)
{
    label kMin, kMax;
    const bool neighbours = neighbourSegments(m, k, kMin, kMax);
    add(m, k, w, vol, kMin, kMax, neighbours && sameVolume(m, vol));
}


void Foam::mppic1D::thetaRunSum::add
(
    const label m,
    const label* __restrict__ k,
    const scalar* __restrict__ w,
    const scalar* __restrict__ vol,
    const label kMin,
    const label kMax,
    const bool oneVolume
)
{
    const bool neighbours = kMax - kMin <= 1;

    // One or two neighbouring segments, one volume (one species and
    // nParticle): per segment the sum of the weights, in eight lanes
    if (neighbours && oneVolume)
    {
        scalar lanes[3][8];
        simdKernels::active().thetaSegments(m, k, w, kMin, lanes);
        addSegmentLanes(m, kMin, kMax, vol[0], lanes);
        return;
    }

    // Per parcel, the run in registers (the members would be stored and
    // read back each parcel: pad_ may alias them)
    if (!neighbours || kMax > kMin)
    {
        scalar* __restrict__ pad = pad_.data();
        label kRun = k_;
        scalar lo = run_[0], hi = run_[1];
        for (label j = 0; j < m; ++j)
        {
            if (k[j] != kRun)
            {
                pad[kRun] += lo;
                pad[kRun + 1] += hi;
                kRun = k[j];
                lo = hi = 0;
            }
            lo += (1 - w[j])*vol[j];
            hi += w[j]*vol[j];
        }
        k_ = kRun;
        run_[0] = lo;
        run_[1] = hi;
        return;
    }

    // One segment, volumes that differ: lanes of the volume sums
    scalar lanes[2][8];
    simdKernels::active().thetaVolumes(m, w, vol, lanes);
    addVolumeLanes(kMin, lanes);
}


void Foam::mppic1D::thetaRunSum::finish()
{
    start(0);
}


// ************************************************************************* //
