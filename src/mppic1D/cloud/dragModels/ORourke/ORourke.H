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
    Foam::mppic1D::dragModels::ORourke

Description
    The drag function [6] of the paper (O'Rourke 1981):
    \f[
        D = C_d \frac{3}{8} \frac{\rho_G}{\rho_s} \frac{|u_G - v|}{r},
        \quad
        C_d = \frac{24}{Re}\left(\epsilon^{-n_1}
            + \frac{Re^{2/3}}{6}\epsilon^{-n_2}\right),
        \quad Re = \frac{2 \rho_G |u_G - v| r}{\mu_G}
    \f]
    written without the 1/Re singularity as
    \f$ D = D_s (\epsilon^{-n_1} + Re^{2/3}\epsilon^{-n_2}/6) \f$,
    \f$ D_s = 9\mu_G/(2\rho_s r^2) \f$ (the Stokes rate).

Usage
    \table
        Property      | Description                      | Required | Default
        type          | ORourke                          | yes |
        ReynoldsTerm  | keep the Re^(2/3) term           | no  | true
        epsExponent   | n1, exponent of eps in the Stokes term | no | 2.65
        epsExponentRe | n2, exponent of eps in the Re term | no  | 1.78
    \endtable
    The gas viscosity is mu of constant/gasProperties.
    \verbatim
    drag { type ORourke; ReynoldsTerm false; }
    \endverbatim

SourceFiles
    ORourke.C

\*---------------------------------------------------------------------------*/

#ifndef mppic1D_dragModels_ORourke_H
#define mppic1D_dragModels_ORourke_H

#include "dragModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace mppic1D
{
namespace dragModels
{

/*---------------------------------------------------------------------------*\
                           Class ORourke Declaration
\*---------------------------------------------------------------------------*/

class ORourke
:
    public dragModel
{
    // Private Data

        //- Gas viscosity [Pa s]
        const scalar muG_;

        //- Keep the Re^(2/3) term
        const bool ReynoldsTerm_;

        //- Exponent n1 of eps in the Stokes term
        const scalar n1_;

        //- Exponent n2 of eps in the Re^(2/3) term
        const scalar n2_;

        //- Per cell: eps^-n1 and eps^-n2/6
        scalarField f1_, f2_;


public:

    //- Runtime type information
    TypeName("ORourke");


    // Constructors

        ORourke
        (
            const dictionary& dict,
            const dictionary& gasDict,
            const scalar rhoS
        );


    // Member Functions

        virtual bool needsSlip() const
        {
            return ReynoldsTerm_;
        }

        virtual void correct(const scalarField& eps);

        virtual dragLaw law() const;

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
