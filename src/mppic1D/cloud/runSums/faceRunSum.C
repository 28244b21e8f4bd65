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
#include "simdKernels.H"
#include "simdLanes.H"
#include "segmentSpan.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::mppic1D::faceRunSum::faceRunSum(scalarField& sums, const label nSpecies)
:
    sums_(sums),
    nS_(nSpecies),
    key_(0),
    run_{0, 0, 0, 0}
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::mppic1D::faceRunSum::add
(
    const label m,
    const label* __restrict__ k,
    const speciesIndex* __restrict__ s,
    const scalar* __restrict__ vol,
    const scalar* __restrict__ v
)
{
    const label nS = nS_;

    // Segment range and one species? (integer reductions: vectorised)
    label kMin, kMax, differ = 0;
    const bool neighbours = neighbourSegments(m, k, kMin, kMax);
    if (s && neighbours)
    {
        for (label j = 0; j < m; ++j)
        {
            differ |= s[j] ^ s[0];
        }
    }
    const label s0 = s ? s[0] : 0;

    // One or two neighbouring segments, one species and volume: per
    // segment the number of parcels with v > 0 and the sums of v
    if (!differ && neighbours && sameVolume(m, vol))
    {
        scalar a8[2][4][8];
        simdKernels::active().faceSegments(m, k, v, kMin, a8);
        const scalar nHi = laneTotal(a8[1][3]);
        addLanes(kMin*nS + s0, m - nHi, vol[0], a8[0][0], a8[0][1], a8[0][2]);
        if (kMax > kMin)
        {
            addLanes(kMax*nS + s0, nHi, vol[0], a8[1][0], a8[1][1], a8[1][2]);
        }
        return;
    }

    // Per parcel, the run in registers (the members would be stored and
    // read back each parcel: sums_ may alias them)
    if (differ || !neighbours || kMax > kMin)
    {
        scalar* __restrict__ sums = sums_.data();
        label keyRun = key_;
        scalar r0 = run_[0], r1 = run_[1], r2 = run_[2], r3 = run_[3];
        for (label j = 0; j < m; ++j)
        {
            const label key = k[j]*nS + (s ? s[j] : 0);
            if (key != keyRun)
            {
                scalar* f = sums + 4*keyRun;
                f[0] += r0;
                f[1] += r1;
                f[2] += r2;
                f[3] += r3;
                r0 = r1 = r2 = r3 = 0;
                keyRun = key;
            }
            const bool up = v[j] > 0;
            r0 += up ? vol[j] : 0;
            r1 += up ? 0 : vol[j];
            r2 += up ? vol[j]*v[j] : 0;
            r3 += up ? 0 : vol[j]*v[j];
        }
        key_ = keyRun;
        run_[0] = r0;
        run_[1] = r1;
        run_[2] = r2;
        run_[3] = r3;
        return;
    }

    // One segment and species, volumes that differ: lanes of the volume
    // sums
    const label key0 = kMin*nS + s0;
    scalar a[4][8];
    simdKernels::active().faceVolumes(m, vol, v, a);
    if (key0 != key_) start(key0);
    for (label i = 0; i < 4; ++i)
    {
        run_[i] += laneTotal(a[i]);
    }
}


void Foam::mppic1D::faceRunSum::finish()
{
    start(0);
}


// ************************************************************************* //
