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

#include "Stokes.H"
#include "checkedRead.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace mppic1D
{
namespace dragModels
{
    defineTypeNameAndDebug(Stokes, 0);
    addToRunTimeSelectionTable(dragModel, Stokes, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::mppic1D::dragModels::Stokes::Stokes
(
    const dictionary& dict,
    const dictionary& gasDict,
    const scalar rhoS
)
:
    dragModel(dict, rhoS, {}),
    muG_(getPositive(gasDict, "mu"))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::mppic1D::dragModels::Stokes::D
(
    const label n,
    const float* r,
    const scalar*,
    const scalar*,
    const label*,
    const scalar*,
    scalar* D
) const
{
    const scalar c = 4.5*muG_/rhoS_;
    for (label i = 0; i < n; ++i)
    {
        D[i] = dragLaw::stokesRate(c, r[i]);
    }
}


// ************************************************************************* //
