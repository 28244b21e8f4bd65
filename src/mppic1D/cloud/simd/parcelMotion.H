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

Namespace
    Foam::mppic1D::parcelMotion

Description
    The one source of a parcel's update: the velocity [35] as B v + A, the
    position [19] (and the provisional x~ [24]), the reflection at the
    walls, and the segment and hat weight [23] of a position on a uniform
    column. Each is written once over a type T that is a scalar (one
    parcel: columnMesh, the graded kernel, the two-pass move) or eight
    lanes of parcels (simdLanes.H: the fused kernel on every instruction
    set), so that every path performs the same IEEE operations in the same
    order and gives the same bits (the library is built without
    floating-point contraction).

\*---------------------------------------------------------------------------*/

#ifndef mppic1D_parcelMotion_H
#define mppic1D_parcelMotion_H

#include "scalar.H"
#include "label.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#define mppic1D_motion __attribute__((always_inline)) inline

namespace Foam
{
namespace mppic1D
{
namespace parcelMotion
{

//- c ? x : y for one parcel (lanes select in simdLanes.H)
mppic1D_motion scalar select(const bool c, const scalar x, const scalar y)
{
    return c ? x : y;
}


//- [35] as v^{n+1} = B v^n + A
template<class T>
mppic1D_motion T velocity(const T& B, const T& A, const T& v)
{
    return B*v + A;
}


//- [35] with drag D: v^{n+1} = b (v^n + dt a) + dt D b u~_G, coded with
//  b = 1/(1 + dt D) and dt D b so that D = 1e20 stays finite (one: 1 as
//  a T)
template<class T>
mppic1D_motion T draggedVelocity
(
    const T& one,
    const T& dt,
    const T& D,
    const T& v,
    const T& a,
    const T& uG
)
{
    const T dtD = dt*D;
    const T b = one/(one + dtD);
    return b*(v + dt*a) + dtD*b*uG;
}


//- [19] x^{n+1} = x^n + v^{n+1} dt, and x~ [24] = x + v dt
template<class T>
mppic1D_motion T advanced(const T& x, const T& v, const T& dt)
{
    return x + v*dt;
}


//- A position reflected at the walls lo and hi (x~); a step longer than
//  the column parks on the wall rather than outside
template<class T>
mppic1D_motion T reflected(T y, const T& lo, const T& hi)
{
    y = select(y < lo, (lo + lo) - y, y);
    y = select(y > hi, (hi + hi) - y, y);
    return select(y < lo, lo, y);
}


//- A moved parcel (x, v) reflected at the walls, its velocity times -e
//  at each reflection (me = -e)
template<class T>
mppic1D_motion void reflectMoved
(
    const T& me,
    const T& lo,
    const T& hi,
    T& x,
    T& v
)
{
    const auto below = x < lo;
    x = select(below, (lo + lo) - x, x);
    v = select(below, me*v, v);
    const auto above = x > hi;
    x = select(above, (hi + hi) - x, x);
    v = select(above, me*v, v);
    x = select(x < lo, lo, x);
}


//- Position on a uniform column in cell widths from the first centre,
//  s = (x - xc_0)/dx
template<class T>
mppic1D_motion T uniformCoordinate(const T& x, const T& xc0, const T& rdx)
{
    return (x - xc0)*rdx;
}


//- Segment of s on a uniform column of N cells: k = floor(s) + 1, 0 below
//  the first centre, N above the last. Segment k > k0 (k0 >= 0) holds
//  exactly the s >= k0 (aboveSegment)
mppic1D_motion label uniformSegment(const scalar s, const label N)
{
    label k = label(s) + 1;
    k = k < N ? k : N;
    return s < 0 ? 0 : k;
}


//- Whether s lies above segment k0 (k0 >= 0), as uniformSegment(s) > k0
template<class T>
mppic1D_motion auto aboveSegment(const T& s, const T& k0) -> decltype(s >= k0)
{
    return s >= k0;
}


//- Upper hat weight [23] of s in interior segment k (kLower = k - 1)
template<class T>
mppic1D_motion T interiorWeight(const T& s, const T& kLower)
{
    return s - kLower;
}


//- Upper hat weight of s in segment k of a uniform column of N cells: 1 on
//  segment 0 (all to cell 0), 0 on segment N (all to cell N - 1)
mppic1D_motion scalar uniformWeight(const scalar s, const label k, const label N)
{
    const scalar w = interiorWeight(s, scalar(k - 1));
    return k == 0 ? 1 : (k == N ? 0 : w);
}

} // End namespace parcelMotion
} // End namespace mppic1D
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
