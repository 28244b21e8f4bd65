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

Function
    Foam::mppic1D::blockRelativeResidual

Description
    The relative residual of a block system with 2x2 blocks: each
    component's max |R - A x| over the max |R| of that component (the two
    unknowns differ in units), the residual row by row (rowResidual(i)),
    reduced as it is formed. blockTridiagonal2 and blockPentadiagonal2.

\*---------------------------------------------------------------------------*/

#ifndef mppic1D_blockRelativeResidual_H
#define mppic1D_blockRelativeResidual_H

#include "vector2D.H"
#include "Field.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace mppic1D
{

template<class RowResidual>
scalar blockRelativeResidual
(
    const Field<vector2D>& source,
    const RowResidual& rowResidual
)
{
    const label n = source.size();
    scalar rMax[2] = {0, 0}, sMax[2] = {0, 0};
    for (label i = 0; i < n; ++i)
    {
        const vector2D r = rowResidual(i);
        for (direction c = 0; c < 2; ++c)
        {
            rMax[c] = max(rMax[c], mag(r[c]));
            sMax[c] = max(sMax[c], mag(source[i][c]));
        }
    }

    scalar worst = 0;
    for (direction c = 0; c < 2; ++c)
    {
        if (sMax[c] > 0) worst = max(worst, rMax[c]/sMax[c]);
    }
    return worst;
}


} // End namespace mppic1D
} // End namespace Foam

#endif

// ************************************************************************* //
