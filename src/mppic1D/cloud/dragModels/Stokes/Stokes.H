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
    Foam::mppic1D::dragModels::Stokes

Description
    Stokes drag of an isolated sphere, \f$ D = 9\mu_G/(2\rho_s r^2) \f$:
    the limit of [6] for \f$ \epsilon \to 1 \f$, \f$ Re \to 0 \f$.

Usage
    \verbatim
    drag { type Stokes; }     // mu from constant/gasProperties
    \endverbatim

SourceFiles
    Stokes.C

\*---------------------------------------------------------------------------*/

#ifndef mppic1D_dragModels_Stokes_H
#define mppic1D_dragModels_Stokes_H

#include "dragModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace mppic1D
{
namespace dragModels
{

/*---------------------------------------------------------------------------*\
                           Class Stokes Declaration
\*---------------------------------------------------------------------------*/

class Stokes
:
    public dragModel
{
    //- Gas viscosity [Pa s]
    const scalar muG_;


public:

    //- Runtime type information
    TypeName("Stokes");


    // Constructors

        Stokes
        (
            const dictionary& dict,
            const dictionary& gasDict,
            const scalar rhoS
        );


    // Member Functions

        virtual dragLaw law() const
        {
            return {true, 4.5*muG_/rhoS_, true, nullptr, nullptr, 0};
        }

        virtual void D
        (
            const label n,
            const float* r,
            const scalar* slip,
            const scalar* rhoG,
            const label* epsCell,
            const scalar* epsWeight,
            scalar* D
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace dragModels
} // End namespace mppic1D
} // End namespace Foam

#endif

// ************************************************************************* //
