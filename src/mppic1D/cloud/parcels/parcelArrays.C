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

\*---------------------------------------------------------------------------*/

#include "parcelArrays.H"
#include <algorithm>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::mppic1D::parcelArrays::parcelArrays(const label nSpecies)
:
    numberPerParcel_(false),
    radiusPerParcel_(false),
    speciesNumber_(nSpecies, Zero),
    speciesRadius_(nSpecies, 0.0f)
{}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{

// A quantity held per species (perSpecies) until its parcels differ, then
// per parcel (perParcel, while stored): from now on per parcel
template<class PerParcel, class PerSpecies>
void storePerParcel
(
    PerParcel& perParcel,
    const PerSpecies& perSpecies,
    const Foam::UList<Foam::mppic1D::speciesIndex>& typeId,
    bool& stored
)
{
    if (stored) return;
    perParcel.setSize(typeId.size());
    forAll(perParcel, p)
    {
        perParcel[p] = perSpecies[typeId[p]];
    }
    stored = true;
}

// Set parcel p of species s to value: the species' value, the first of
// its parcels to be set (0: none yet), or else from now on per parcel
template<class PerParcel, class PerSpecies, class Type>
void setValue
(
    PerParcel& perParcel,
    PerSpecies& perSpecies,
    const Foam::UList<Foam::mppic1D::speciesIndex>& typeId,
    bool& stored,
    const Foam::label p,
    const Type value
)
{
    Type& speciesValue = perSpecies[typeId[p]];
    if (!stored && speciesValue != value)
    {
        if (speciesValue == 0) speciesValue = value;
        else storePerParcel(perParcel, perSpecies, typeId, stored);
    }
    if (stored) perParcel[p] = value;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::mppic1D::parcelArrays::storeNumberPerParcel()
{
    storePerParcel(nParticle_, speciesNumber_, typeId_, numberPerParcel_);
}


const float* Foam::mppic1D::parcelArrays::radii
(
    const label p0,
    const label m,
    float* buf
) const
{
    if (radiusPerParcel_) return radius_.cdata() + p0;
    if (speciesRadius_.size() == 1)
    {
        // One species: its radius, without reading the parcels' species
        std::fill(buf, buf + m, speciesRadius_[0]);
        return buf;
    }
    for (label j = 0; j < m; ++j)
    {
        buf[j] = speciesRadius_[typeId_[p0 + j]];
    }
    return buf;
}


void Foam::mppic1D::parcelArrays::volumes
(
    const label p0,
    const label m,
    scalar* vol
) const
{
    // nParticle per parcel, or one species: no species read per parcel
    if (numberPerParcel_ || speciesNumber_.size() == 1)
    {
        const scalar* nP = numberPerParcel_ ? nParticle_.cdata() : nullptr;
        const scalar n0 = numberPerParcel_ ? 0 : speciesNumber_[0];
        const label block = 256;
        float buf[block];
        for (label j0 = 0; j0 < m; j0 += block)
        {
            const label mb = min(block, m - j0);
            const float* r = radii(p0 + j0, mb, buf);
            for (label j = 0; j < mb; ++j)
            {
                vol[j0 + j] = volumeOf(nP ? nP[p0 + j0 + j] : n0, r[j]);
            }
        }
        return;
    }
    for (label j = 0; j < m; ++j)
    {
        vol[j] = volume(p0 + j);
    }
}


void Foam::mppic1D::parcelArrays::set
(
    const label p,
    const scalar x,
    const scalar v,
    const scalar nParticle,
    const float radius,
    const label typeId
)
{
    x_[p] = x;
    v_[p] = v;
    typeId_[p] = typeId;

    setValue
    (
        nParticle_, speciesNumber_, typeId_, numberPerParcel_, p, nParticle
    );
    setValue(radius_, speciesRadius_, typeId_, radiusPerParcel_, p, radius);
}


void Foam::mppic1D::parcelArrays::copy(const label from, const label to)
{
    x_[to] = x_[from];
    v_[to] = v_[from];
    typeId_[to] = typeId_[from];
    if (numberPerParcel_) nParticle_[to] = nParticle_[from];
    if (radiusPerParcel_) radius_[to] = radius_[from];
}


void Foam::mppic1D::parcelArrays::setSize(const label n)
{
    const label n0 = size();
    x_.setSize(n);
    v_.setSize(n);
    typeId_.setSize(n);
    for (label p = n0; p < n; ++p)
    {
        typeId_[p] = 0;
    }
    if (numberPerParcel_) nParticle_.setSize(n);
    if (radiusPerParcel_) radius_.setSize(n);
}


void Foam::mppic1D::parcelArrays::sort(labelList& key, const label nKeys)
{
    // Already in order: nothing to do
    bool sorted = true;
    for (label p = 1; p < key.size(); ++p)
    {
        sorted = sorted & (key[p - 1] <= key[p]);
    }
    if (sorted) return;

    // Destination of each parcel, in place of its key: counting sort,
    // stable
    labelList start(nKeys + 1, Zero);
    forAll(key, p) ++start[key[p] + 1];
    for (label k = 0; k < nKeys; ++k) start[k + 1] += start[k];
    labelList& dest = key;
    forAll(dest, p)
    {
        dest[p] = start[dest[p]]++;
    }

    // Permute in place by following the cycles: no copy of the arrays (the
    // memory a sort needs is the key list only), and for nearly sorted
    // parcels the cycles are short and local
    forAll(dest, p)
    {
        while (dest[p] != p)
        {
            const label q = dest[p];
            std::swap(x_[p], x_[q]);
            std::swap(v_[p], v_[q]);
            if (numberPerParcel_) std::swap(nParticle_[p], nParticle_[q]);
            if (radiusPerParcel_) std::swap(radius_[p], radius_[q]);
            std::swap(typeId_[p], typeId_[q]);
            std::swap(dest[p], dest[q]);
        }
    }
}


Foam::scalar Foam::mppic1D::parcelArrays::totalVolume() const
{
    scalar s = 0;
    for (label p = 0; p < size(); ++p) s += volume(p);
    return s;
}


Foam::scalar Foam::mppic1D::parcelArrays::totalParticles() const
{
    scalar s = 0;
    for (label p = 0; p < size(); ++p) s += nParticle(p);
    return s;
}


// ************************************************************************* //
