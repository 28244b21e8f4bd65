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
    Foam::mppic1D::gasStateModels::adiabaticPerfectGas

Description
    Isentropic perfect gas [3], [22]:
    \f[
        p = p_{ref}\left[\frac{a}{(1-\theta)\rho_{ref}}\right]^\gamma,
        \quad p_a = \frac{\gamma p}{a},
        \quad p_\theta = \frac{\gamma p}{1-\theta},
        \quad c^2 = \frac{\gamma p}{\rho_G}
    \f]

Usage
    \table
        Property | Description                    | Required | Default
        type     | adiabaticPerfectGas            | yes |
        pRef     | reference pressure [Pa], > 0   | yes |
        rhoRef   | density at pRef [kg/m3], > 0   | yes |
        gamma    | heat capacity ratio, >= 1      | no  | 1.4
    \endtable
    \verbatim
    equationOfState { type adiabaticPerfectGas; pRef 1e5; rhoRef 1; }
    \endverbatim

SourceFiles
    adiabaticPerfectGas.C

\*---------------------------------------------------------------------------*/

#ifndef mppic1D_gasStateModels_adiabaticPerfectGas_H
#define mppic1D_gasStateModels_adiabaticPerfectGas_H

#include "gasStateModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace mppic1D
{
namespace gasStateModels
{

/*---------------------------------------------------------------------------*\
                     Class adiabaticPerfectGas Declaration
\*---------------------------------------------------------------------------*/

class adiabaticPerfectGas
:
    public gasStateModel
{
    // Private Data

        const scalar pRef_;
        const scalar rhoRef_;
        const scalar gamma_;


public:

    //- Runtime type information
    TypeName("adiabaticPerfectGas");


    // Constructors

        explicit adiabaticPerfectGas(const dictionary& dict);


    // Member Functions

        virtual scalar rhoRef() const
        {
            return rhoRef_;
        }

        virtual void correct
        (
            const scalarField& a,
            const scalarField& theta,
            scalarField& p,
            scalarField& dpda,
            scalarField& dpdtheta
        ) const;

        //- The largest of c = sqrt(gamma p eps/a): the square root of the
        //  largest c^2 (the square root is monotonic and correctly
        //  rounded, so the same bits as the largest c), in a loop the
        //  compiler vectorises
        virtual scalar maxSoundSpeed
        (
            const scalarField& a,
            const scalarField& theta,
            const scalarField& p
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace gasStateModels
} // End namespace mppic1D
} // End namespace Foam

#endif

// ************************************************************************* //
