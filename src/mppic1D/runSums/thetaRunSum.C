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

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

inline void Foam::mppic1D::thetaRunSum::start(const label k)
{
    pad_[k_] += lo_;
    pad_[k_ + 1] += hi_;
    k_ = k;
    lo_ = hi_ = 0;
}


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
    // One segment? (an integer or-reduction: vectorised)
    const label k0 = k[0];
    label differ = 0;
    for (label j = 0; j < m; ++j)
    {
        differ |= k[j] ^ k0;
    }
    const bool one = differ == 0;

    if (!one)
    {
        for (label j = 0; j < m; ++j)
        {
            if (k[j] != k_) start(k[j]);
            lo_ += (1 - w[j])*vol[j];
            hi_ += w[j]*vol[j];
        }
        return;
    }

    // One segment: eight lanes (GCC vector type: the same lane-wise sums
    // in every instruction set), added in a fixed order
    // One volume (one species, one nParticle): the sum of the weights
    // only, in eight lanes (scalarLanes.H)
    if (sameVolume(m, vol))
    {
        scalarLanes wSum = {0, 0, 0, 0, 0, 0, 0, 0};
        label j = 0;
        for (; j + 8 <= m; j += 8)
        {
            scalarLanes wl;
            std::memcpy(&wl, w + j, sizeof(scalarLanes));
            wSum += wl;
        }
        for (label l = 0; j + l < m; ++l)
        {
            wSum[l] += w[j + l];
        }
        scalar w8[8];
        std::memcpy(w8, &wSum, sizeof(w8));
        addLanes(k0, m, vol[0], w8);
        return;
    }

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


void Foam::mppic1D::thetaRunSum::addLanes
(
    const label k,
    const label m,
    const scalar vol,
    const scalar* w
)
{
    const scalar W = laneTotal(w);
    if (k != k_) start(k);
    lo_ += vol*(m - W);
    hi_ += vol*W;
}


void Foam::mppic1D::thetaRunSum::finish()
{
    start(0);
}


// ************************************************************************* //
