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

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::mppic1D::parcelArrays::setSize(const label n)
{
    x_.setSize(n);
    v_.setSize(n);
    nParticle_.setSize(n);
    radius_.setSize(n);
    typeId_.setSize(n);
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
            std::swap(nParticle_[p], nParticle_[q]);
            std::swap(radius_[p], radius_[q]);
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
    return sum(nParticle_);
}


// ************************************************************************* //
