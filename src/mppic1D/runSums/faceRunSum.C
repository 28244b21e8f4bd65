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

#include "faceRunSum.H"
#include "scalarLanes.H"
#include <cstring>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

inline void Foam::mppic1D::faceRunSum::start(const label key)
{
    scalar* f = &sums_[4*key_];
    for (label i = 0; i < 4; ++i)
    {
        f[i] += run_[i];
        run_[i] = 0;
    }
    key_ = key;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::mppic1D::faceRunSum::faceRunSum(scalarField& sums, const label nSpecies)
:
    sums_(sums),
    nS_(nSpecies),
    key_(0),
    run_{0, 0, 0, 0}
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

__attribute__((target_clones("avx512f", "default")))
void Foam::mppic1D::faceRunSum::add
(
    const label m,
    const label* __restrict__ k,
    const label* __restrict__ s,
    const scalar* __restrict__ vol,
    const scalar* __restrict__ v
)
{
    const label nS = nS_;
    // One segment and species? (integer or-reductions: vectorised)
    const label key0 = k[0]*nS + (s ? s[0] : 0);
    label differ = 0;
    for (label j = 0; j < m; ++j)
    {
        differ |= k[j] ^ k[0];
    }
    if (s)
    {
        for (label j = 0; j < m; ++j)
        {
            differ |= s[j] ^ s[0];
        }
    }
    const bool one = differ == 0;

    if (!one)
    {
        for (label j = 0; j < m; ++j)
        {
            const label key = k[j]*nS + (s ? s[j] : 0);
            if (key != key_) start(key);
            const bool up = v[j] > 0;
            run_[0] += up ? vol[j] : 0;
            run_[1] += up ? 0 : vol[j];
            run_[2] += up ? vol[j]*v[j] : 0;
            run_[3] += up ? 0 : vol[j]*v[j];
        }
        return;
    }

    // One segment and species: eight lanes (as thetaRunSum), added in a
    // fixed order
    const scalarLanes zero = {0, 0, 0, 0, 0, 0, 0, 0};

    // One volume: the number of parcels with v > 0 and the sums of v
    if (sameVolume(m, vol))
    {
        const scalarLanes one = zero + 1;
        scalarLanes a[3] = {zero, zero, zero};
        label j = 0;
        for (; j + 8 <= m; j += 8)
        {
            scalarLanes ul;
            std::memcpy(&ul, v + j, sizeof(scalarLanes));
            a[0] += ul > 0 ? one : zero;
            a[1] += ul > 0 ? ul : zero;
            a[2] += ul > 0 ? zero : ul;
        }
        for (label l = 0; j + l < m; ++l)
        {
            const bool up = v[j + l] > 0;
            a[0][l] += up ? 1 : 0;
            a[1][l] += up ? v[j + l] : 0;
            a[2][l] += up ? 0 : v[j + l];
        }
        scalar a8[3][8];
        std::memcpy(a8, a, sizeof(a8));
        addLanes(key0, m, vol[0], a8[0], a8[1], a8[2]);
        return;
    }

    scalarLanes a[4] = {zero, zero, zero, zero};
    label j = 0;
    for (; j + 8 <= m; j += 8)
    {
        scalarLanes vl, ul;
        std::memcpy(&vl, vol + j, sizeof(scalarLanes));
        std::memcpy(&ul, v + j, sizeof(scalarLanes));
        const scalarLanes vv = vl*ul;
        a[0] += ul > 0 ? vl : zero;
        a[1] += ul > 0 ? zero : vl;
        a[2] += ul > 0 ? vv : zero;
        a[3] += ul > 0 ? zero : vv;
    }
    for (label l = 0; j + l < m; ++l)
    {
        const scalar vl = vol[j + l];
        const scalar vv = vl*v[j + l];
        const bool up = v[j + l] > 0;
        a[0][l] += up ? vl : 0;
        a[1][l] += up ? 0 : vl;
        a[2][l] += up ? vv : 0;
        a[3][l] += up ? 0 : vv;
    }

    if (key0 != key_) start(key0);
    for (label i = 0; i < 4; ++i)
    {
        run_[i] += laneTotal(&a[i][0]);
    }
}


void Foam::mppic1D::faceRunSum::addLanes
(
    const label key,
    const label m,
    const scalar vol,
    const scalar* nUp,
    const scalar* vUp,
    const scalar* vDn
)
{
    const scalar n = laneTotal(nUp);
    if (key != key_) start(key);
    run_[0] += vol*n;
    run_[1] += vol*(m - n);
    run_[2] += vol*laneTotal(vUp);
    run_[3] += vol*laneTotal(vDn);
}


void Foam::mppic1D::faceRunSum::finish()
{
    start(0);
}


// ************************************************************************* //
