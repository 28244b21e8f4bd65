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
    typedef scalar lanes __attribute__((vector_size(8*sizeof(scalar))));
    lanes lo = {0, 0, 0, 0, 0, 0, 0, 0};
    lanes hi = lo;
    label j = 0;
    for (; j + 8 <= m; j += 8)
    {
        lanes wl, vl;
        std::memcpy(&wl, w + j, sizeof(lanes));
        std::memcpy(&vl, vol + j, sizeof(lanes));
        lo += (1 - wl)*vl;
        hi += wl*vl;
    }
    for (label l = 0; j + l < m; ++l)
    {
        lo[l] += (1 - w[j + l])*vol[j + l];
        hi[l] += w[j + l]*vol[j + l];
    }

    if (k0 != k_) start(k0);
    lo_ += ((lo[0] + lo[1]) + (lo[2] + lo[3]))
         + ((lo[4] + lo[5]) + (lo[6] + lo[7]));
    hi_ += ((hi[0] + hi[1]) + (hi[2] + hi[3]))
         + ((hi[4] + hi[5]) + (hi[6] + hi[7]));
}


void Foam::mppic1D::thetaRunSum::finish()
{
    start(0);
}


// ************************************************************************* //
