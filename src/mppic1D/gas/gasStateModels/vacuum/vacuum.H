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
    Foam::mppic1D::gasStateModels::vacuum

Description
    No gas: p = 0 and no gas equations (the stress wave of Gidaspow's
    analysis propagates in a vacuum). Drag needs a gas, so the cloud
    accepts only drag "none" with it.

Usage
    \verbatim
    equationOfState { type none; }
    \endverbatim

SourceFiles
    vacuum.C

\*---------------------------------------------------------------------------*/

#ifndef mppic1D_gasStateModels_vacuum_H
#define mppic1D_gasStateModels_vacuum_H

#include "gasStateModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace mppic1D
{
namespace gasStateModels
{

/*---------------------------------------------------------------------------*\
                           Class vacuum Declaration
\*---------------------------------------------------------------------------*/

class vacuum
:
    public gasStateModel
{
public:

    //- Runtime type information
    TypeName("none");


    // Constructors

        explicit vacuum(const dictionary& dict);


    // Member Functions

        virtual bool active() const
        {
            return false;
        }

        virtual scalar rhoRef() const
        {
            return 0;
        }

        virtual void correct
        (
            const scalarField& a,
            const scalarField& theta,
            scalarField& p,
            scalarField& dpda,
            scalarField& dpdtheta
        ) const;

        virtual scalar maxSoundSpeed
        (
            const scalarField& a,
            const scalarField& theta,
            const scalarField& p
        ) const
        {
            return 0;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace gasStateModels
} // End namespace mppic1D
} // End namespace Foam

#endif

// ************************************************************************* //
