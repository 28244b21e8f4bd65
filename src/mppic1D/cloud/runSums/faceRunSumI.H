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

#include "simdLanes.H"
#include <cstring>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

inline void Foam::mppic1D::faceRunSum::start(const label key)
{
    scalar* f = &sums_[4*key_];
    for (label i = 0; i < 4; ++i)
    {
        f[i] += run_[i];
    }
    // (zeroed in one store: addLanes reads the sums whole, vectorised)
    std::memset(run_, 0, sizeof(run_));
    key_ = key;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

inline void Foam::mppic1D::faceRunSum::addLanes
(
    const label key,
    const scalar n,
    const scalar vol,
    const scalar* nUp,
    const scalar* vUp,
    const scalar* vDn
)
{
    const scalar u = laneTotal(nUp);
    if (key != key_) start(key);
    run_[0] += vol*u;
    run_[1] += vol*(n - u);
    run_[2] += vol*laneTotal(vUp);
    run_[3] += vol*laneTotal(vDn);
}


// ************************************************************************* //
