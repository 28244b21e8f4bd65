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
    Foam::mppic1D::dragModel

Description
    Base class of the drag function \f$ D_p \f$ [1/s] of the parcel
    acceleration [5], \f$ A = D(u_G - v) + \dots \f$.  A model evaluates a
    whole chunk of parcels per call (no virtual call per parcel).

Usage
    In constant/cloudProperties:
    \verbatim
    drag
    {
        type    ORourke;    // ORourke | Stokes | constant | none
        ...                 // the model's coefficients
    }
    \endverbatim

SourceFiles
    dragModel.C
    dragModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef mppic1D_dragModel_H
#define mppic1D_dragModel_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "UList.H"
#include "scalarField.H"
#include "dragLaw.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace mppic1D
{

/*---------------------------------------------------------------------------*\
                          Class dragModel Declaration
\*---------------------------------------------------------------------------*/

class dragModel
{
protected:

    // Protected Data

        //- Particle material density [kg/m3]
        const scalar rhoS_;


public:

    //- Runtime type information
    TypeName("dragModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        dragModel,
        dictionary,
        (
            const dictionary& dict,
            const dictionary& gasDict,
            const scalar rhoS
        ),
        (dict, gasDict, rhoS)
    );


    // Constructors

        //- Construct from the model's dictionary, which may hold "type"
        //  and the model's keywords only
        dragModel
        (
            const dictionary& dict,
            const scalar rhoS,
            const wordList& keywords
        );

        dragModel(const dragModel&) = delete;


    //- Selector: reads "type" of dict
    static autoPtr<dragModel> New
    (
        const dictionary& dict,
        const dictionary& gasDict,
        const scalar rhoS
    );


    //- Destructor
    virtual ~dragModel() = default;


    // Member Functions

        //- False for "none": the cloud then skips all drag work
        virtual bool active() const
        {
            return true;
        }

        //- True when D depends on the slip |u_G - v| (the cloud then
        //  interpolates the gas velocity to the parcels)
        virtual bool needsSlip() const
        {
            return false;
        }

        //- True when D depends on the radius and the cell's void fraction
        //  only (not on the slip or the gas density at the parcel): the
        //  cloud may then evaluate it once per species and cell
        virtual bool cellwise() const
        {
            return !needsSlip();
        }

        //- Per-cell work of a step, given the void fraction of each cell
        //  (the parcel evaluation then indexes this list): transcendental
        //  functions of eps are evaluated per cell, not per parcel
        virtual void correct(const scalarField& eps)
        {}

        //- D in the form of dragLaw, which the vector kernels of the
        //  parcel pass evaluate per parcel (valid after correct); a model
        //  without that form returns available false
        virtual dragLaw law() const
        {
            return {false, 0, false, nullptr, nullptr, 0};
        }

        //- Drag function of n parcels: radius r, slip |u_G - v|, gas density
        //  rhoG at the parcel, and the cell whose void fraction applies
        //  ([33]: an index into the list given to correct); with epsWeight
        //  (not null) the factors of the cells epsCell and epsCell + 1 at
        //  that weight (dragLaw::interpolated)
        virtual void D
        (
            const label n,
            const float* r,
            const scalar* slip,
            const scalar* rhoG,
            const label* epsCell,
            const scalar* epsWeight,
            scalar* D
        ) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace mppic1D
} // End namespace Foam

#endif

// ************************************************************************* //
