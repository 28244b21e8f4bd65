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

InNamespace
    Foam::mppic1D

Description
    The segment range of a chunk of parcels, for the run sums
    (thetaRunSum, faceRunSum): whether the chunk lies in one segment or in
    two neighbouring ones, the case they sum in lanes.

\*---------------------------------------------------------------------------*/

#ifndef mppic1D_segmentSpan_H
#define mppic1D_segmentSpan_H

#include "label.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace mppic1D
{

//- Whether the segments k of m > 0 parcels lie within two neighbouring
//  segments, kMin and kMax (equal for one). The range is formed block by
//  block (integer reductions: vectorised) and the scan stops at the first
//  block past a span of two: a chunk over many segments (few parcels a
//  cell) costs one block, not the chunk. kMax > kMin when false
inline bool neighbourSegments
(
    const label m,
    const label* __restrict__ k,
    label& kMin,
    label& kMax
)
{
    const label block = 32;
    kMin = kMax = k[0];
    for (label j0 = 0; j0 < m; j0 += block)
    {
        const label j1 = m - j0 > block ? j0 + block : m;
        for (label j = j0; j < j1; ++j)
        {
            kMin = k[j] < kMin ? k[j] : kMin;
            kMax = k[j] > kMax ? k[j] : kMax;
        }
        if (kMax - kMin > 1)
        {
            return false;
        }
    }
    return true;
}

} // End namespace mppic1D
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
