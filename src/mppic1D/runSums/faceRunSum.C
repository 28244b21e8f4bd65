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

    // Segment range and one species? (integer reductions: vectorised)
    label kMin = k[0], kMax = k[0], differ = 0;
    for (label j = 0; j < m; ++j)
    {
        kMin = k[j] < kMin ? k[j] : kMin;
        kMax = k[j] > kMax ? k[j] : kMax;
    }
    if (s)
    {
        for (label j = 0; j < m; ++j)
        {
            differ |= s[j] ^ s[0];
        }
    }
    const label s0 = s ? s[0] : 0;
    const scalarLanes zero = {0, 0, 0, 0, 0, 0, 0, 0};

    // One or two neighbouring segments, one species and volume: per
    // segment the number of parcels with v > 0 and the sums of v
    if (!differ && kMax - kMin <= 1 && sameVolume(m, vol))
    {
        const scalarLanes one = zero + 1, k0 = zero + scalar(kMin);
        scalarLanes a[2][4] = {{zero, zero, zero, zero}, {zero, zero, zero, zero}};
        label j = 0;
        for (; j + 8 <= m; j += 8)
        {
            scalarLanes ul;
            std::memcpy(&ul, v + j, sizeof(scalarLanes));
            const auto upper = segmentLanes(k + j) > k0;
            const scalarLanes n = ul > 0 ? one : zero;
            const scalarLanes vu = ul > 0 ? ul : zero;
            const scalarLanes vd = ul > 0 ? zero : ul;
            a[0][0] += upper ? zero : n;
            a[0][1] += upper ? zero : vu;
            a[0][2] += upper ? zero : vd;
            a[1][0] += upper ? n : zero;
            a[1][1] += upper ? vu : zero;
            a[1][2] += upper ? vd : zero;
            a[1][3] += upper ? one : zero;
        }
        for (label l = 0; j + l < m; ++l)
        {
            const label r = k[j + l] > kMin;
            const bool up = v[j + l] > 0;
            a[r][0][l] += up ? 1 : 0;
            a[r][1][l] += up ? v[j + l] : 0;
            a[r][2][l] += up ? 0 : v[j + l];
            a[1][3][l] += r;
        }
        scalar a8[2][4][8];
        std::memcpy(a8, a, sizeof(a8));
        const scalar nHi = laneTotal(a8[1][3]);
        addLanes(kMin*nS + s0, m - nHi, vol[0], a8[0][0], a8[0][1], a8[0][2]);
        if (kMax > kMin)
        {
            addLanes(kMax*nS + s0, nHi, vol[0], a8[1][0], a8[1][1], a8[1][2]);
        }
        return;
    }

    if (differ || kMax > kMin)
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

    // One segment and species, volumes that differ: lanes of the volume
    // sums
    const label key0 = kMin*nS + s0;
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


void Foam::mppic1D::faceRunSum::finish()
{
    start(0);
}


// ************************************************************************* //
