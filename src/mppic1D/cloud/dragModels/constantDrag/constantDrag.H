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
    Foam::mppic1D::dragModels::constantDrag

Description
    A drag function D [1/s] that is the same for every parcel. D = 1e20
    makes the particles follow the gas (paper problem 5); the scheme's
    factors D/(1+dt D), dt D/(1+dt D), 1/(1+dt D) stay finite for it.

Usage
    \table
        Property | Description      | Required | Default
        type     | constant         | yes |
        D        | drag function [1/s], >= 0 | yes |
    \endtable
    \verbatim
    drag { type constant; D 1e20; }
    \endverbatim

SourceFiles
    constantDrag.C

\*---------------------------------------------------------------------------*/

#ifndef mppic1D_dragModels_constantDrag_H
#define mppic1D_dragModels_constantDrag_H

#include "dragModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace mppic1D
{
namespace dragModels
{

/*---------------------------------------------------------------------------*\
                        Class constantDrag Declaration
\*---------------------------------------------------------------------------*/

class constantDrag
:
    public dragModel
{
    //- The drag function [1/s]
    const scalar D_;


public:

    //- Runtime type information
    TypeName("constant");


    // Constructors

        constantDrag
        (
            const dictionary& dict,
            const dictionary& gasDict,
            const scalar rhoS
        );


    // Member Functions

        virtual dragLaw law() const
        {
            return {true, D_, false, nullptr, nullptr, 0};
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
