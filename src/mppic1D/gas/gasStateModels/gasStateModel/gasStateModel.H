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

Class
    Foam::mppic1D::gasStateModel

Description
    Base class of the gas equation of state \f$ p(a, \theta) \f$ with
    \f$ a = \epsilon\rho_G \f$ and its derivatives, which linearise the
    advanced-time pressure [21]:
    \f$ \tilde p_i = p^n_i + p_a (a_i - a^n_i) + p_\theta (\tilde\theta_i
    - \theta^n_i) \f$.  Evaluated per cell.

Usage
    In constant/gasProperties:
    \verbatim
    equationOfState
    {
        type    adiabaticPerfectGas;   // adiabaticPerfectGas | none
        ...
    }
    \endverbatim

SourceFiles
    gasStateModel.C
    gasStateModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef mppic1D_gasStateModel_H
#define mppic1D_gasStateModel_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "scalarField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace mppic1D
{

/*---------------------------------------------------------------------------*\
                        Class gasStateModel Declaration
\*---------------------------------------------------------------------------*/

class gasStateModel
{
public:

    //- Runtime type information
    TypeName("gasStateModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        gasStateModel,
        dictionary,
        (const dictionary& dict),
        (dict)
    );


    // Constructors

        //- Construct from the model's dictionary, which may hold "type"
        //  and the model's keywords only
        gasStateModel(const dictionary& dict, const wordList& keywords);

        gasStateModel(const gasStateModel&) = delete;


    //- Selector: reads "type" of dict
    static autoPtr<gasStateModel> New(const dictionary& dict);


    //- Destructor
    virtual ~gasStateModel() = default;


    // Member Functions

        //- False for "none" (a vacuum): no gas equations are solved
        virtual bool active() const
        {
            return true;
        }

        //- Density of the initial gas at rest [kg/m3]
        virtual scalar rhoRef() const = 0;

        //- Pressure and its derivatives with respect to a and theta
        virtual void correct
        (
            const scalarField& a,
            const scalarField& theta,
            scalarField& p,
            scalarField& dpda,
            scalarField& dpdtheta
        ) const = 0;

        //- Largest sound speed [m/s] over the cells of a, theta and
        //  pressure p
        virtual scalar maxSoundSpeed
        (
            const scalarField& a,
            const scalarField& theta,
            const scalarField& p
        ) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace mppic1D
} // End namespace Foam

#endif

// ************************************************************************* //
