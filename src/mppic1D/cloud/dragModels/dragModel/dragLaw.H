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
    Foam::mppic1D::dragLaw

Description
    The drag function [6] of a parcel in the one form that the drag models
    (dragModel::D) and the vector kernels of the parcel pass
    (simdKernels::provisional, dragSums) both evaluate:
    \f[
        D = D_s (f_{1,e} + f_{2,e} Re^{2/3}), \quad
        D_s = c/r^2 \textrm{ (or } c\textrm{)}, \quad
        Re = c_{Re} \rho_G |u_G - v| r
    \f]
    with per padded cell factors f1, f2 of the upwind cell e [33] (the
    void-fraction terms eps^-n1 and eps^-n2/6 of ORourke) and r the radius
    as stored (single precision; r^2 in single precision too, as the
    models have always formed it).

    Re^(2/3): the models take std::cbrt(Re^2); the kernels twoThirdsPower
    (twoThirdsPowerOf of a scalar or of a vector of them), a cubic
    correction and one Newton step without a library call or a division,
    which vectorises on every instruction set and gives the same bits on
    each (elementwise IEEE operations only), within 8.1e-12 relative of
    std::cbrt(Re^2) (from below, but for round-off).

\*---------------------------------------------------------------------------*/

#ifndef mppic1D_dragLaw_H
#define mppic1D_dragLaw_H

#include "scalar.H"
#include "label.H"
#include <cstdint>
#include <cstring>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#define mppic1D_dragInline __attribute__((always_inline)) inline

namespace Foam
{
namespace mppic1D
{

/*---------------------------------------------------------------------------*\
                           Struct dragLaw Declaration
\*---------------------------------------------------------------------------*/

struct dragLaw
{
    //- False when the model has no such form (the cloud then evaluates
    //  dragModel::D in the two passes)
    bool available;

    //- D_s = c/r^2 (perRadius) or c
    scalar c;
    bool perRadius;

    //- Per padded cell: factor of D_s (null: 1) and of D_s Re^(2/3)
    //  (null: no Re term); valid after dragModel::correct
    const scalar* f1;
    const scalar* f2;

    //- Re = cRe rho_G |u_G - v| r
    scalar cRe;


    // Member Functions

        //- D_s = c/r^2, r^2 in single precision as the radius is stored
        mppic1D_dragInline static scalar stokesRate
        (
            const scalar c,
            const float r
        )
        {
            return c/(r*r);
        }

        //- D = D_s (f1 + Re^(2/3) f2)
        mppic1D_dragInline static scalar rate
        (
            const scalar Ds,
            const scalar f1,
            const scalar f2,
            const scalar Re23
        )
        {
            return Ds*(f1 + Re23*f2);
        }

        // The formulas below are templates over V, a scalar (the drag
        // models, the scalar loops) or a vector of scalars (GCC's vector
        // extensions: the vector kernels), inlined: no ABI of a vector
        // argument or result applies
        #pragma GCC diagnostic push
        #pragma GCC diagnostic ignored "-Wpsabi"

        //- A per-cell factor (f1, f2) at weight w between the cells k
        //  (lo) and k + 1 (hi) of a parcel's segment, for
        //  dragVoidFraction interpolated (in place of the upwind cell's)
        template<class V>
        mppic1D_dragInline static V interpolated
        (
            const V& lo,
            const V& hi,
            const V& w
        )
        {
            return (scalar(1) - w)*lo + w*hi;
        }

        //- The face-sum terms [A1]-[A6] of a parcel of volume vol,
        //  velocity v and drag D: vol b, vol D b and vol D b v, with
        //  b = 1/(1 + dt D) of [35] (D = 1e20 stays finite)
        template<class V>
        mppic1D_dragInline static void faceTerms
        (
            const V& dt,
            const V& D,
            const V& vol,
            const V& v,
            V& volB,
            V& volDB,
            V& volDBV
        )
        {
            const V b = scalar(1)/(scalar(1) + dt*D);
            const V Db = D*b;
            volB = vol*b;
            volDB = vol*Db;
            volDBV = volDB*v;
        }

        //- Re^(2/3) of Re >= +0 (finite) as Re z, z = Re^(-1/3) from the
        //  bits of Re (bits(z) = K - bits(Re)/3, in doubles: exact
        //  integers below 2^52), within 3.5%: t = Re z^3 lies in
        //  0.9008 .. 1.1063, on which the cubic p(t) (a near-minimax fit
        //  of t^(-1/3), relative error 2.0e-6) corrects z to z p(t); one
        //  Newton step z (4 - Re z^3)/3 then takes the error d to
        //  -2 d^2: Re^(2/3) within 8.1e-12 relative, from below (Re 1e-280
        //  to 1e290; four Newton steps from the guess, 24 operations
        //  against these 16, gave round-off). Below, z is that of
        //  Re + 1e-300 (its term is below 1e-180 of D_s).
        //  U: the unsigned 64-bit integers of V (uint64_t, or their
        //  vector), for the bits
        template<class V, class U>
        mppic1D_dragInline static V twoThirdsPowerOf(const V& Re)
        {
            const scalar two52 = 4503599627370496.0;
            // R = Re + 1e-300, normal for Re = 0 or subnormal (the cubes
            // below stay finite) and Re itself from 2^-943 = 1.3e-284 up (1e-300
            // below half its ulp): one addition in place of a selection
            const V R = Re + 1e-300;
            U i;
            std::memcpy(&i, &R, sizeof(i));
            const U nb = (i >> 12) | 0x4330000000000000ULL;
            V n;
            std::memcpy(&n, &nb, sizeof(n));
            n = n - two52;
            const V q = (scalar(0x553ef0ff289ddULL) - n*(1.0/3.0)) + two52;
            U zb;
            std::memcpy(&zb, &q, sizeof(zb));
            zb = (zb & 0xFFFFFFFFFFFFFULL) << 12;
            V z;
            std::memcpy(&z, &zb, sizeof(z));
            const V t = R*(z*z*z);
            z = z
               *(
                    1.7295986972490438
                  + t
                   *(
                        -1.2983822002285228
                      + t
                       *(0.7413014704511112 + t*-0.1725199702837047)
                    )
                );
            z = z*((4 - R*(z*z*z))*(1.0/3.0));
            return Re*z;
        }

        #pragma GCC diagnostic pop

        //- twoThirdsPowerOf of a scalar
        mppic1D_dragInline static scalar twoThirdsPower(const scalar Re)
        {
            return twoThirdsPowerOf<scalar, uint64_t>(Re);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace mppic1D
} // End namespace Foam

#endif

// ************************************************************************* //
