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

inline void Foam::mppic1D::thetaRunSum::start(const label k)
{
    pad_[k_] += run_[0];
    pad_[k_ + 1] += run_[1];
    k_ = k;
    std::memset(run_, 0, sizeof(run_));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

inline void Foam::mppic1D::thetaRunSum::addLanes
(
    const label k,
    const scalar n,
    const scalar vol,
    const scalar* w
)
{
    const scalar W = laneTotal(w);
    if (k != k_) start(k);
    run_[0] += vol*(n - W);
    run_[1] += vol*W;
}


inline void Foam::mppic1D::thetaRunSum::addSegmentLanes
(
    const label m,
    const label kMin,
    const label kMax,
    const scalar vol,
    const scalar lanes[3][8]
)
{
    const scalar n = laneTotal(lanes[2]);
    addLanes(kMin, m - n, vol, lanes[0]);
    if (kMax > kMin)
    {
        addLanes(kMax, n, vol, lanes[1]);
    }
}


inline void Foam::mppic1D::thetaRunSum::addVolumeLanes
(
    const label k,
    const scalar lanes[2][8]
)
{
    if (k != k_) start(k);
    run_[0] += laneTotal(lanes[0]);
    run_[1] += laneTotal(lanes[1]);
}


// ************************************************************************* //
