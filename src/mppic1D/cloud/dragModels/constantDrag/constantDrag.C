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

#include "constantDrag.H"
#include "checkedRead.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace mppic1D
{
namespace dragModels
{
    defineTypeNameAndDebug(constantDrag, 0);
    addToRunTimeSelectionTable(dragModel, constantDrag, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::mppic1D::dragModels::constantDrag::constantDrag
(
    const dictionary& dict,
    const dictionary&,
    const scalar rhoS
)
:
    dragModel(dict, rhoS, {"D"}),
    D_(getNonNegative(dict, "D"))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::mppic1D::dragModels::constantDrag::D
(
    const label n,
    const float*,
    const scalar*,
    const scalar*,
    const label*,
    const scalar*,
    scalar* D
) const
{
    for (label i = 0; i < n; ++i)
    {
        D[i] = D_;
    }
}


// ************************************************************************* //
