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

#include "adiabaticPerfectGas.H"
#include "checkedRead.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace mppic1D
{
namespace gasStateModels
{
    defineTypeNameAndDebug(adiabaticPerfectGas, 0);
    addToRunTimeSelectionTable(gasStateModel, adiabaticPerfectGas, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::mppic1D::gasStateModels::adiabaticPerfectGas::adiabaticPerfectGas
(
    const dictionary& dict
)
:
    gasStateModel(dict, {"pRef", "rhoRef", "gamma"}),
    pRef_(getPositive(dict, "pRef")),
    rhoRef_(getPositive(dict, "rhoRef")),
    gamma_(getInRangeOrDefault(dict, "gamma", 1.4, 1, 10))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::mppic1D::gasStateModels::adiabaticPerfectGas::correct
(
    const scalarField& a,
    const scalarField& theta,
    scalarField& p,
    scalarField& dpda,
    scalarField& dpdtheta
) const
{
    // Three loops: the divisions in loops of their own, which the
    // compiler vectorises, apart from the calls of log and exp (a loop
    // with calls keeps its divisions scalar, a chain after each call)
    const label n = a.size();
    const scalar* __restrict__ aP = a.cdata();
    const scalar* __restrict__ thetaP = theta.cdata();
    scalar* __restrict__ pP = p.data();
    scalar* __restrict__ dpdaP = dpda.data();
    scalar* __restrict__ dpdthetaP = dpdtheta.data();

    // rho/rhoRef
    for (label i = 0; i < n; ++i)
    {
        pP[i] = aP[i]/((1 - thetaP[i])*rhoRef_);
    }

    // (rho/rhoRef)^gamma as exp(gamma ln(rho/rhoRef)): 60% of the
    // instructions of pow here, and to round-off as accurate near rhoRef,
    // where the logarithm is small
    for (label i = 0; i < n; ++i)
    {
        pP[i] = pRef_*std::exp(gamma_*std::log(pP[i]));
    }

    for (label i = 0; i < n; ++i)
    {
        dpdaP[i] = gamma_*pP[i]/aP[i];
        dpdthetaP[i] = gamma_*pP[i]/(1 - thetaP[i]);
    }
}


Foam::scalar Foam::mppic1D::gasStateModels::adiabaticPerfectGas::maxSoundSpeed
(
    const scalarField& a,
    const scalarField& theta,
    const scalarField& p
) const
{
    // Four running maxima: one is a chain through every cell, the loop's
    // latency. The largest c2 above 0 is the same value in whatever order
    // the cells are taken (a NaN is never taken)
    const label n = a.size();
    scalar c2Max[4] = {0, 0, 0, 0};
    label i = 0;
    auto take = [&](const label j, scalar& m)
    {
        const scalar c2 = gamma_*p[j]*(1 - theta[j])/a[j];
        m = c2 > m ? c2 : m;
    };
    for (; i + 4 <= n; i += 4)
    {
        for (label j = 0; j < 4; ++j)
        {
            take(i + j, c2Max[j]);
        }
    }
    for (; i < n; ++i)
    {
        take(i, c2Max[0]);
    }
    for (label j = 1; j < 4; ++j)
    {
        c2Max[0] = c2Max[j] > c2Max[0] ? c2Max[j] : c2Max[0];
    }
    return std::sqrt(c2Max[0]);
}


// ************************************************************************* //
