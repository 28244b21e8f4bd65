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
    Foam::mppic1D::dragModels::noDrag

Description
    No drag: particles and gas are coupled through the pressure only. The
    cloud skips every drag term (interpolation, coefficients A, B, D).

Usage
    \verbatim
    drag { type none; }
    \endverbatim

SourceFiles
    noDrag.C

\*---------------------------------------------------------------------------*/

#ifndef mppic1D_dragModels_noDrag_H
#define mppic1D_dragModels_noDrag_H

#include "dragModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace mppic1D
{
namespace dragModels
{

/*---------------------------------------------------------------------------*\
                           Class noDrag Declaration
\*---------------------------------------------------------------------------*/

class noDrag
:
    public dragModel
{
public:

    //- Runtime type information
    TypeName("none");


    // Constructors

        noDrag
        (
            const dictionary& dict,
            const dictionary& gasDict,
            const scalar rhoS
        );


    // Member Functions

        virtual bool active() const
        {
            return false;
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
