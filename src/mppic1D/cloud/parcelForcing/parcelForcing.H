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

    //- stressInterpolation conservative (doc/scheme.md section 5.2.2):
    //  the weights of a parcel at hat weight w in its segment on the
    //  lower and the upper neighbouring face (its own face takes
    //  1 - lo - hi), beta times the narrow hat plus 1 - beta times the
    //  wide one: beta (1/2 - w)+ + (1 - beta)(1 - w)/2 and
    //  beta (w - 1/2)+ + (1 - beta) w/2. V: a scalar, or a vector of
    //  them (GCC's vector extensions: the sums of the drag per parcel in
    //  the vector kernels, simdKernels::dragSums), elementwise the same
    //  operations; inlined: no ABI of a vector argument applies
    #pragma GCC diagnostic push
    #pragma GCC diagnostic ignored "-Wpsabi"
    template<class V>
    __attribute__((always_inline)) static inline void faceWeights
    (
        const scalar beta,
        const V& w,
        V& lo,
        V& hi
    )
    {
        const scalar wide = 0.5*(1 - beta);
        lo = beta*(w < 0.5 ? 0.5 - w : 0) + wide*(1 - w);
        hi = beta*(w > 0.5 ? w - 0.5 : 0) + wide*w;
    }
    #pragma GCC diagnostic pop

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
