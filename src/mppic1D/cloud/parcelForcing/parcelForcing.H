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
    Foam::mppic1D::parcelForcing

Description
    What the grid solve gives the parcel update [35], per segment k (the
    segment of face k, the wall half cells 0 and N included): the gas
    velocity u~_G [30] that the drag pulls towards, and the acceleration by
    everything but the drag, gx - (grad p~ + grad tau~/theta_f)/rho_s, with
    the gradients across face k (doc/scheme.md section 3.6). With
    stressInterpolation sparse or linear the stress part also varies
    within a segment (section 5.2): a parcel at hat weight w < 1/2 adds
    (1/2 - w) accLo[k], at w > 1/2 (w - 1/2) accHi[k].

\*---------------------------------------------------------------------------*/

#ifndef mppic1D_parcelForcing_H
#define mppic1D_parcelForcing_H

#include "scalarField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace mppic1D
{

/*---------------------------------------------------------------------------*\
                        Class parcelForcing Declaration
\*---------------------------------------------------------------------------*/

struct parcelForcing
{
    //- u~_G [30] per segment (0 in the wall half cells)
    scalarField uGas;

    //- Non-drag acceleration of [35] per segment [m/s2]
    scalarField acc;

    //- Change of the stress acceleration towards the lower and the upper
    //  neighbouring segment (empty unless the stress is interpolated)
    scalarField accLo, accHi;

    //- Whether accLo and accHi apply
    bool interpolated = false;

    //- accLo and accHi of n segments, zero
    void zeroInterpolation(const label n)
    {
        accLo.setSize(n);
        accHi.setSize(n);
        accLo = 0;
        accHi = 0;
    }
};


} // End namespace mppic1D
} // End namespace Foam

#endif

// ************************************************************************* //
