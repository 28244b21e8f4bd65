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
    Foam::mppic1D::parcelSums

Description
    What the parcels at their provisional positions x~ [24] give the grid
    system (doc/scheme.md section 3.4): theta(x~) [40] per cell and, per
    face, the T-weighted sums over the parcels of its segment from which
    the coefficients [A1]-[A6] and theta_{i+1/2} [27b] follow. With
    b_p = 1/(1 + dt D_p) and D_p the drag function [6] of parcel p:

        volume       sum vol_p                      [27b], [A4], [A5]
        volumeB      sum vol_p b_p                  [A3], [A5]
        volumeDB     sum vol_p D_p b_p              [A1]
        momentumDB   sum vol_p D_p b_p (v_p + dt gx)  [A2]
        forceDB      sum vol_p (D_p b_p v_p - gx b_p) [A6]

    With stressInterpolation conservative (section 5.2.2) also, with lo_p and
    hi_p the parcel's weights on the lower and the upper neighbouring face
    (parcelForcing::faceWeights):

        volumeLo, volumeHi     sum vol_p lo_p, sum vol_p hi_p
        volumeBLo, volumeBHi   sum vol_p b_p lo_p, sum vol_p b_p hi_p

    (gx: signed axial gravity, so the paper's v - dt g is v + dt gx.) The
    wall faces 0 and N hold zero: the half cells' parcels are left out of
    [A1]-[A6] (section 4.2). The sums are over all processors.

\*---------------------------------------------------------------------------*/

#ifndef mppic1D_parcelSums_H
#define mppic1D_parcelSums_H

#include "scalarField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace mppic1D
{

/*---------------------------------------------------------------------------*\
                         Class parcelSums Declaration
\*---------------------------------------------------------------------------*/

struct parcelSums
{
    //- theta at the provisional positions [40], per cell
    scalarField thetaTilde;

    //- Per face (N + 1): the sums of the class description
    scalarField volume, volumeB, volumeDB, momentumDB, forceDB;

    //- Per face: the conservative coupling's position-weighted sums
    //  (empty unless stressInterpolation conservative)
    scalarField volumeLo, volumeHi, volumeBLo, volumeBHi;

    //- Size for a column of N cells
    void setSize(const label N)
    {
        thetaTilde.setSize(N, Zero);
        for (scalarField* f : {&volume, &volumeB, &volumeDB, &momentumDB,
            &forceDB})
        {
            f->setSize(N + 1, Zero);
        }
    }
};


} // End namespace mppic1D
} // End namespace Foam

#endif

// ************************************************************************* //
