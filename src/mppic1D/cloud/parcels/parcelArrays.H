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
    position x, axial velocity v, species index, and the number of real
    particles N_p per parcel and particle radius r. The per-step loops of
    the cloud run over these contiguous arrays.

    N_p and r are held per species while every parcel of a species has the
    same value, and per parcel (of every species) once a parcel's value
    differs from its species' (set() decides, parcel by parcel: injection,
    restart and transfer take the same path). A cloud of one radius and one
    nParticle per species then takes 18 bytes a parcel (x, v,
    speciesIndex), one of several nParticle per species 26, with
    radiusRange 30.

SourceFiles
    parcelArrays.C

\*---------------------------------------------------------------------------*/

#ifndef mppic1D_parcelArrays_H
#define mppic1D_parcelArrays_H

#include "DynamicField.H"
#include "DynamicList.H"
#include "speciesIndex.H"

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

        //- Species index
        DynamicList<speciesIndex> typeId_;

        //- Real particles per parcel; empty while each species' parcels
        //  share speciesNumber_
        DynamicField<scalar> nParticle_;

        //- Particle radius [m], single precision (7 digits are plenty for a
        //  radius); empty while each species' parcels share speciesRadius_
        DynamicList<float> radius_;

        //- Whether nParticle_ and radius_ are held per parcel
        bool numberPerParcel_;
        bool radiusPerParcel_;

        //- Per species: the value its parcels share (0: none set yet)
        scalarList speciesNumber_;
        List<float> speciesRadius_;


public:

    // Constructors

        //- Construct empty, for nSpecies species
        explicit parcelArrays(const label nSpecies);


    // Member Functions

        label size() const { return x_.size(); }

        scalarField& x() { return x_; }
        scalarField& v() { return v_; }
        const scalarField& x() const { return x_; }
        const scalarField& v() const { return v_; }
        const List<speciesIndex>& typeId() const { return typeId_; }

        //- Real particles in parcel p
        scalar nParticle(const label p) const
        {
            return
                numberPerParcel_ ? nParticle_[p] : speciesNumber_[typeId_[p]];
        }

        //- Particle radius of parcel p [m], as stored
        float radius(const label p) const
        {
            return
                radiusPerParcel_ ? radius_[p] : speciesRadius_[typeId_[p]];
        }

        //- Whether nParticle and the radius are held per parcel
        bool numberPerParcel() const { return numberPerParcel_; }
        bool radiusPerParcel() const { return radiusPerParcel_; }

        //- Bytes of storage a parcel takes
        label bytesPerParcel() const
        {
            return
                2*sizeof(scalar) + sizeof(speciesIndex)
              + (numberPerParcel_ ? sizeof(scalar) : 0)
              + (radiusPerParcel_ ? sizeof(float) : 0);
        }

        //- nParticle per parcel (null unless numberPerParcel)
        const scalar* nParticleData() const
        {
            return numberPerParcel_ ? nParticle_.cdata() : nullptr;
        }

        //- Radii of parcels p0 .. p0 + m - 1: the stored ones, or those
        //  of their species in buf (of at least m)
        const float* radii(const label p0, const label m, float* buf) const;

        //- Set parcel p (p < size())
        void set
        (
            const label p,
            const scalar x,
            const scalar v,
            const scalar nParticle,
            const float radius,
            const label typeId
        );

        //- Copy parcel from to parcel to
        void copy(const label from, const label to);

        //- Hold nParticle per parcel from now on
        void storeNumberPerParcel();

        //- Resize all arrays, keeping the first parcels (new parcels are
        //  of species 0 until set)
        void setSize(const label n);

        //- Stable counting sort of the parcels by key (0 <= key < nKeys),
        //  in place; key is overwritten
        void sort(labelList& key, const label nKeys);

        //- Particle volume N 4/3 pi r^3 of N particles of radius r [m3]
        static scalar volumeOf(const scalar N, const scalar r)
        {
            return N*(4.0/3.0*M_PI)*r*r*r;
        }

        //- Particle volume carried by parcel p, N_p 4/3 pi r^3 [m3]
        inline scalar volume(const label p) const;

        //- volume of parcels p0 .. p0 + m - 1 into vol, in a loop without
        //  branches where the species need not be read
        void volumes(const label p0, const label m, scalar* vol) const;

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
    return volumeOf(nParticle(p), radius(p));
}


#endif

// ************************************************************************* //
