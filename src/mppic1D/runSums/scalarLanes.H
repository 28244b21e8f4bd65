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

Description
    Eight lanes of scalars (a GCC vector type: one 512-bit register, or
    four 128-bit ones) and the fixed order in which the run sums add them.
    Lane l of a chunk's sum holds its parcels j = l mod 8 in order, so
    the sum does not depend on the instruction set, and every path that
    sums such a chunk (thetaRunSum::add, faceRunSum::add, the fused
    kernel's moveInLanes) gives the same bits.

    Lanes cross function boundaries as scalar[8] only: the vector type's
    calling convention differs between the function clones.

    A chunk of one segment, or of two neighbouring ones, whose parcels
    have one volume (one species and nParticle) is summed per segment as
    vol times lane sums of the weights, and of the number and velocity of
    parcels with v > 0 and v <= 0; the lower segment's run first.

\*---------------------------------------------------------------------------*/

#ifndef mppic1D_scalarLanes_H
#define mppic1D_scalarLanes_H

#include "scalar.H"
#include "label.H"
#include <cstdint>
#include <cstring>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace mppic1D
{

//- Eight scalars in one vector, and eight labels
typedef scalar scalarLanes __attribute__((vector_size(8*sizeof(scalar))));
typedef label labelLanes __attribute__((vector_size(8*sizeof(label))));

//- The lanes' total, added pairwise in a fixed order
inline scalar laneTotal(const scalar* l)
{
    return ((l[0] + l[1]) + (l[2] + l[3])) + ((l[4] + l[5]) + (l[6] + l[7]));
}

//- Lanes of eight parcels' segments k[0..7], as scalars
inline scalarLanes segmentLanes(const label* __restrict__ k)
{
    labelLanes kl;
    std::memcpy(&kl, k, sizeof(labelLanes));
    return __builtin_convertvector(kl, scalarLanes);
}


//- Whether the m volumes are one (equal bits; integer or-reduction)
inline bool sameVolume(const label m, const scalar* __restrict__ vol)
{
    uint64_t v0, differ = 0;
    std::memcpy(&v0, vol, sizeof(v0));
    for (label j = 0; j < m; ++j)
    {
        uint64_t vj;
        std::memcpy(&vj, vol + j, sizeof(vj));
        differ |= vj ^ v0;
    }
    return differ == 0;
}

} // End namespace mppic1D
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
