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

#include "ORourke.H"
#include "checkedRead.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace mppic1D
{
namespace dragModels
{
    defineTypeNameAndDebug(ORourke, 0);
    addToRunTimeSelectionTable(dragModel, ORourke, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::mppic1D::dragModels::ORourke::ORourke
(
    const dictionary& dict,
    const dictionary& gasDict,
    const scalar rhoS
)
:
    dragModel(dict, rhoS, {"ReynoldsTerm", "epsExponent", "epsExponentRe"}),
    muG_(getPositive(gasDict, "mu")),
    ReynoldsTerm_(dict.getOrDefault<bool>("ReynoldsTerm", true)),
    n1_(getNonNegativeOrDefault(dict, "epsExponent", 2.65)),
    n2_(getNonNegativeOrDefault(dict, "epsExponentRe", 1.78))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::mppic1D::dragModels::ORourke::correct(const scalarField& eps)
{
    f1_.setSize(eps.size());
    f2_.setSize(eps.size());
    // (pow(1, y) is 1 exactly: cells without particles need no pow)
    forAll(eps, i)
    {
        const bool clear = eps[i] == 1;
        f1_[i] = clear ? 1 : std::pow(eps[i], -n1_);
        f2_[i] = ReynoldsTerm_ ? (clear ? 1 : std::pow(eps[i], -n2_))/6 : 0;
    }
}


Foam::mppic1D::dragLaw Foam::mppic1D::dragModels::ORourke::law() const
{
    return
    {
        true, 4.5*muG_/rhoS_, true, f1_.cdata(),
        ReynoldsTerm_ ? f2_.cdata() : nullptr, 2/muG_
    };
}


void Foam::mppic1D::dragModels::ORourke::D
(
    const label n,
    const float* r,
    const scalar* slip,
    const scalar* rhoG,
    const label* epsCell,
    const scalar* epsWeight,
    scalar* D
) const
{
    // The void-fraction factors of the parcel's cell [33], or interpolated
    auto factor = [&](const scalarField& f, const label i)
    {
        return
            epsWeight
          ? dragLaw::interpolated
            (
                f[epsCell[i]], f[epsCell[i] + 1], epsWeight[i]
            )
          : f[epsCell[i]];
    };

    const scalar c = 4.5*muG_/rhoS_;

    if (ReynoldsTerm_)
    {
        const scalar cRe = 2/muG_;
        for (label i = 0; i < n; ++i)
        {
            const scalar Re = cRe*rhoG[i]*slip[i]*r[i];
            D[i] =
                dragLaw::rate
                (
                    dragLaw::stokesRate(c, r[i]), factor(f1_, i),
                    factor(f2_, i), std::cbrt(Re*Re)
                );
        }
    }
    else
    {
        for (label i = 0; i < n; ++i)
        {
            D[i] = dragLaw::stokesRate(c, r[i])*factor(f1_, i);
        }
    }
}


// ************************************************************************* //
