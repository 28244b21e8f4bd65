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
    The gas on the column grid (columnGas.H): initial state and the stages
    of a step. Equation numbers [n] are those of Andrews & O'Rourke (1996).

\*---------------------------------------------------------------------------*/

#include "columnGas.H"
#include "checkedRead.H"
#include "Function1.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::mppic1D::columnGas::columnGas
(
    const columnMesh& column,
    const IOobject& io
)
:
    column_(column),
    dict_(io),
    equationOfState_
    (
        gasStateModel::New
        (
            checkKeywords
            (
                dict_,
                {"equationOfState", "mu", "columnEnds"},
                {"initialVelocity"}
            ).subDict("equationOfState")
        )
    ),
    ends_(column, dict_),
    alphaRho_(column.nCells(), Zero),
    alphaRhoUf_(column.nCells() + 1, Zero),
    p_(column.nCells(), Zero),
    dpdAlphaRho_(column.nCells(), Zero),
    dpdTheta_(column.nCells(), Zero),
    pressureCurrent_(false),
    rhoGPadded_(column.nCells() + 2, Zero),
    uFace_(column.nCells() + 1, Zero),
    soundSpeedMax_(0),
    massInitial_(0)
{
    if (ends_.open() && !active())
    {
        FatalIOErrorInFunction(dict_)
            << "Open column ends (columnEnds in " << dict_.name() << ") need"
            << " a gas: equationOfState is 'none'" << nl
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::mppic1D::columnGas::mass() const
{
    scalar m = 0;
    forAll(alphaRho_, i) m += alphaRho_[i]*column_.dx()[i];
    return m*column_.area();
}


Foam::scalar Foam::mppic1D::columnGas::maxFaceSpeed() const
{
    const scalarField& a = alphaRho_;
    const scalarField& M = alphaRhoUf_;
    scalar u = 0;
    if (active())
    {
        for (label k = 1; k < column_.nCells(); ++k)
        {
            u = max(u, mag(2*M[k]/(a[k - 1] + a[k])));
        }
    }
    return u;
}


Foam::scalar Foam::mppic1D::columnGas::massDefect() const
{
    const scalar balance =
        massInitial_ + massIn_.value() - massOut_.value();
    return (mass() - balance)/max(massInitial_, mag(massIn_.value()));
}


void Foam::mppic1D::columnGas::initialise(const scalarField& theta)
{
    const label N = column_.nCells();
    alphaRho_.setSize(N);
    alphaRhoUf_ = 0;
    pressureCurrent_ = false;

    massIn_ = compensatedSum();
    massOut_ = compensatedSum();
    massInitial_ = 0;

    if (!active())
    {
        alphaRho_ = 0;
        return;
    }

    const scalar rho0 = equationOfState_->rhoRef();
    forAll(alphaRho_, i) alphaRho_[i] = (1 - theta[i])*rho0;

    if (dict_.found("initialVelocity"))
    {
        autoPtr<Function1<scalar>> u
        (
            Function1<scalar>::New("initialVelocity", dict_)
        );
        for (label k = 1; k < N; ++k)
        {
            alphaRhoUf_[k] =
                0.5*(alphaRho_[k - 1] + alphaRho_[k])
               *u->value(column_.xf()[k]);
        }
    }
    massInitial_ = mass();
}


void Foam::mppic1D::columnGas::stateAtN(const scalarField& theta)
{
    const label N = column_.nCells();
    const scalarField& a = alphaRho_;
    const scalarField& M = alphaRhoUf_;
    const bool gas = active();

    if (!pressureCurrent_)
    {
        equationOfState_->correct(a, theta, p_, dpdAlphaRho_, dpdTheta_);
    }
    pressureCurrent_ = false;   // a and theta change in this step

    // rho_G padded with a ghost at each end, which repeats the wall cell:
    // [31] takes it for the half cells (the division in a loop of its own,
    // which the compiler vectorises)
    if (gas)
    {
        const scalar* __restrict__ aP = a.cdata();
        const scalar* __restrict__ thetaP = theta.cdata();
        scalar* __restrict__ rhoG = rhoGPadded_.data() + 1;
        for (label i = 0; i < N; ++i)
        {
            rhoG[i] = aP[i]/(1 - thetaP[i]);
        }
    }
    else
    {
        rhoGPadded_ = 0;
    }
    rhoGPadded_[0] = rhoGPadded_[1];
    rhoGPadded_[N + 1] = rhoGPadded_[N];

    // Largest sound speed of the state at n (for the acoustic Courant)
    soundSpeedMax_ = gas ? equationOfState_->maxSoundSpeed(a, theta, p_) : 0;

    // Gas velocity at the faces [32]; zero on the walls, M/a of the end
    // cell on an open end face (the ghost beyond it repeats the end cell)
    uFace_ = 0;
    if (gas)
    {
        for (label k = 1; k < N; ++k)
        {
            uFace_[k] = 2*M[k]/(a[k - 1] + a[k]);
        }
        if (ends_[0].open()) uFace_[0] = M[0]/a[0];
        if (ends_[1].open()) uFace_[N] = M[N]/a[N - 1];
    }
}


void Foam::mppic1D::columnGas::advance
(
    const scalarField& alphaRhoUfNew,
    const scalar dt,
    const scalarField& dtDx
)
{
    // [14] in flux form with the back-substituted fluxes: equal to the
    // grid solve's a^{n+1} up to its residual, and conserving the gas mass
    // to round-off whatever that residual
    if (active())
    {
        forAll(alphaRho_, i)
        {
            alphaRho_[i] -= dtDx[i]*(alphaRhoUfNew[i + 1] - alphaRhoUfNew[i]);
        }
    }
    alphaRhoUf_ = alphaRhoUfNew;

    // What crossed the end faces: the interior fluxes cancel in pairs, so
    // that stored = initial + in - out to round-off
    if (ends_.open())
    {
        const scalar Adt = column_.area()*dt;
        massIn_.add(Adt*alphaRhoUfNew[0]);
        massOut_.add(Adt*alphaRhoUfNew[column_.nCells()]);
    }
}


void Foam::mppic1D::columnGas::correctPressure(const scalarField& theta)
{
    equationOfState_->correct(alphaRho_, theta, p_, dpdAlphaRho_, dpdTheta_);
    pressureCurrent_ = true;
}


// ************************************************************************* //
