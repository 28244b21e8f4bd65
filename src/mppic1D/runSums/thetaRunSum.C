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
#include "scalarLanes.H"
#include <cstring>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::mppic1D::thetaRunSum::thetaRunSum(scalarField& pad)
:
    pad_(pad),
    k_(0),
    lo_(0),
    hi_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

__attribute__((target_clones("avx512f", "default")))
void Foam::mppic1D::thetaRunSum::add
(
    const label m,
    const label* __restrict__ k,
    const scalar* __restrict__ w,
    const scalar* __restrict__ vol
)
{
    // Segment range (integer reductions: vectorised)
    label kMin = k[0], kMax = k[0];
    for (label j = 0; j < m; ++j)
    {
        kMin = k[j] < kMin ? k[j] : kMin;
        kMax = k[j] > kMax ? k[j] : kMax;
    }

    // One or two neighbouring segments, one volume (one species and
    // nParticle): per segment the sum of the weights, in eight lanes
    // (scalarLanes.H)
    if (kMax - kMin <= 1 && sameVolume(m, vol))
    {
        const scalarLanes zero = {0, 0, 0, 0, 0, 0, 0, 0};
        const scalarLanes one = zero + 1, k0 = zero + scalar(kMin);
        scalarLanes wLo = zero, wHi = zero, nHi = zero;
        label j = 0;
        for (; j + 8 <= m; j += 8)
        {
            scalarLanes wl;
            std::memcpy(&wl, w + j, sizeof(scalarLanes));
            const auto upper = segmentLanes(k + j) > k0;
            wLo += upper ? zero : wl;
            wHi += upper ? wl : zero;
            nHi += upper ? one : zero;
        }
        for (label l = 0; j + l < m; ++l)
        {
            const bool upper = k[j + l] > kMin;
            wLo[l] += upper ? 0 : w[j + l];
            wHi[l] += upper ? w[j + l] : 0;
            nHi[l] += upper ? 1 : 0;
        }
        scalar lanes[3][8];
        std::memcpy(lanes, &wLo, sizeof(lanes[0]));
        std::memcpy(lanes[1], &wHi, sizeof(lanes[1]));
        std::memcpy(lanes[2], &nHi, sizeof(lanes[2]));
        const scalar n = laneTotal(lanes[2]);
        addLanes(kMin, m - n, vol[0], lanes[0]);
        if (kMax > kMin)
        {
            addLanes(kMax, n, vol[0], lanes[1]);
        }
        return;
    }

    if (kMax > kMin)
    {
        for (label j = 0; j < m; ++j)
        {
            if (k[j] != k_) start(k[j]);
            lo_ += (1 - w[j])*vol[j];
            hi_ += w[j]*vol[j];
        }
        return;
    }

    // One segment, volumes that differ: lanes of the volume sums
    const label k0 = kMin;
    scalarLanes lo = {0, 0, 0, 0, 0, 0, 0, 0};
    scalarLanes hi = lo;
    label j = 0;
    for (; j + 8 <= m; j += 8)
    {
        scalarLanes wl, vl;
        std::memcpy(&wl, w + j, sizeof(scalarLanes));
        std::memcpy(&vl, vol + j, sizeof(scalarLanes));
        lo += (1 - wl)*vl;
        hi += wl*vl;
    }
    for (label l = 0; j + l < m; ++l)
    {
        lo[l] += (1 - w[j + l])*vol[j + l];
        hi[l] += w[j + l]*vol[j + l];
    }

    if (k0 != k_) start(k0);
    lo_ += laneTotal(&lo[0]);
    hi_ += laneTotal(&hi[0]);
}


void Foam::mppic1D::thetaRunSum::finish()
{
    start(0);
}


// ************************************************************************* //
