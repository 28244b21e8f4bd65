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
    Foam::mppic1D::parcelArrays

Description
    The computational parcels in structure-of-arrays storage: axial
    position x, axial velocity v, number of real particles N_p per parcel,
    particle radius r and species index. The per-step loops of the cloud
    run over these contiguous arrays.

SourceFiles
    parcelArrays.C

\*---------------------------------------------------------------------------*/

#ifndef mppic1D_parcelArrays_H
#define mppic1D_parcelArrays_H

#include "DynamicField.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace mppic1D
{

/*---------------------------------------------------------------------------*\
                        Class parcelArrays Declaration
\*---------------------------------------------------------------------------*/

class parcelArrays
{
    // Private Data

        // Dynamic: parcels that change processor resize the arrays within
        // their capacity, without a reallocation per step

        //- Axial position [m]
        DynamicField<scalar> x_;

        //- Axial velocity [m/s]
        DynamicField<scalar> v_;

        //- Real particles per parcel
        DynamicField<scalar> nParticle_;

        //- Particle radius [m]; single precision (7 digits are plenty for a
        //  radius) keeps a parcel at 32 bytes
        DynamicList<float> radius_;

        //- Species index
        DynamicList<label> typeId_;


public:

    // Constructors

        parcelArrays() = default;


    // Member Functions

        label size() const { return x_.size(); }

        scalarField& x() { return x_; }
        scalarField& v() { return v_; }
        scalarField& nParticle() { return nParticle_; }
        List<float>& radius() { return radius_; }
        labelList& typeId() { return typeId_; }
        const scalarField& x() const { return x_; }
        const scalarField& v() const { return v_; }
        const scalarField& nParticle() const { return nParticle_; }
        const List<float>& radius() const { return radius_; }
        const labelList& typeId() const { return typeId_; }

        //- Resize all arrays, keeping the first parcels
        void setSize(const label n);

        //- Stable counting sort of the parcels by key (0 <= key < nKeys),
        //  in place; key is overwritten
        void sort(labelList& key, const label nKeys);

        //- Particle volume carried by parcel p, N_p 4/3 pi r^3 [m3]
        inline scalar volume(const label p) const;

        //- Total particle volume [m3]
        scalar totalVolume() const;

        //- Total number of real particles
        scalar totalParticles() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace mppic1D
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

inline Foam::scalar Foam::mppic1D::parcelArrays::volume(const label p) const
{
    const scalar r = radius_[p];
    return nParticle_[p]*(4.0/3.0*M_PI)*r*r*r;
}


#endif

// ************************************************************************* //
