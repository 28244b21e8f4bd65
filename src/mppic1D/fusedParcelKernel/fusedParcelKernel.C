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

#include "fusedParcelKernel.H"
#include "scalarLanes.H"
#include <cstring>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using Foam::label;
using Foam::scalar;
using Foam::mppic1D::columnMesh;

// columnMesh::reflected, as selects
inline scalar reflected(scalar y, const scalar lo, const scalar hi)
{
    y = y < lo ? 2*lo - y : y;
    y = y > hi ? 2*hi - y : y;
    return y < lo ? lo : y;
}


// A moved parcel (xp, vp) reflected as columnMesh::reflect, as selects
inline void reflectMoved
(
    const scalar e,
    const scalar lo,
    const scalar hi,
    scalar& xp,
    scalar& vp
)
{
    const bool below = xp < lo;
    xp = below ? 2*lo - xp : xp;
    vp = below ? -e*vp : vp;
    const bool above = xp > hi;
    xp = above ? 2*hi - xp : xp;
    vp = above ? -e*vp : vp;
    xp = xp < lo ? lo : xp;
}


// [19] with the new velocity vp, reflected
inline void moveReflect
(
    scalar vp,
    const scalar dt,
    const scalar e,
    const scalar lo,
    const scalar hi,
    scalar& x,
    scalar& v
)
{
    scalar xp = x + vp*dt;
    reflectMoved(e, lo, hi, xp, vp);
    x = xp;
    v = vp;
}


// Segment and weight of x (x^{n+1}, or the next x~ with Next) of moved
// parcels, from the stored x and v
template<bool Next>
__attribute__((always_inline)) inline void locateUniform
(
    const label m,
    const scalar* __restrict__ x,
    const scalar* __restrict__ v,
    const label N,
    const scalar lo,
    const scalar hi,
    const scalar xc0,
    const scalar rdx,
    const scalar dt,
    label* __restrict__ k,
    scalar* __restrict__ w
)
{
    #pragma GCC ivdep
    for (label j = 0; j < m; ++j)
    {
        const scalar y = Next ? reflected(x[j] + v[j]*dt, lo, hi) : x[j];
        const scalar s = (y - xc0)*rdx;
        k[j] = columnMesh::uniformSegment(s, N);
        w[j] = columnMesh::uniformWeight(s, k[j], N);
    }
}


using Foam::mppic1D::scalarLanes;

typedef int64_t int64Lanes __attribute__((vector_size(8*sizeof(int64_t))));

// |y| in lanes: the sign bit cleared (one instruction; -0 becomes +0, which
// the largest speed cannot tell from -0)
__attribute__((always_inline)) inline scalarLanes magLanes(const scalarLanes y)
{
    int64Lanes b;
    std::memcpy(&b, &y, sizeof(b));
    b &= INT64_MAX;
    scalarLanes r;
    std::memcpy(&r, &b, sizeof(r));
    return r;
}


// The loop of moveUniform, for one species or several (without the
// branch on the species inside the loop, which would stop vectorisation)
template<bool MultiSpecies, bool Interpolate>
__attribute__((always_inline)) inline void moveUniformLoop
(
    const label m,
    scalar* __restrict__ x,
    scalar* __restrict__ v,
    const label* __restrict__ id,
    const label N,
    const scalar lo,
    const scalar hi,
    const scalar xc0,
    const scalar rdx,
    const scalar dt,
    const scalar e,
    const scalar* __restrict__ B,
    const scalar* __restrict__ A,
    const scalar* __restrict__ accLo,
    const scalar* __restrict__ accHi,
    const label key,
    label* __restrict__ kNew,
    scalar* __restrict__ wNew,
    label* __restrict__ kNext,
    scalar* __restrict__ wNext,
    scalar* __restrict__ vMax
)
{
    // Short loops rather than one long one: each iteration's chain
    // of dependent operations is short, so the processor overlaps many
    // (one long loop runs about 1.5x slower). The tables are read only and
    // the arrays distinct.
    label c[Foam::mppic1D::fusedParcelKernel::maxChunk];
    scalar ex[Foam::mppic1D::fusedParcelKernel::maxChunk];

    // [35] with the D of x~ [24] and its upwind cell [33]. Where the last
    // step found the chunk's x~ in one segment (and species), only the
    // sign of v selects; otherwise the segments are found and, unless they
    // coincide, the table entries gathered
    label differ = 1;
    label c0 = 2*key;
    if (key < 0 || Interpolate)
    {
        #pragma GCC ivdep
        for (label j = 0; j < m; ++j)
        {
            const label s = MultiSpecies ? id[j] : 0;
            const scalar st = (reflected(x[j] + v[j]*dt, lo, hi) - xc0)*rdx;
            const label k = columnMesh::uniformSegment(st, N);
            c[j] = 2*(s*(N + 1) + k) + (v[j] > 0 ? 1 : 0);
            if (Interpolate)
            {
                const scalar w = columnMesh::uniformWeight(st, k, N);
                ex[j] = w < 0.5 ? (0.5 - w)*accLo[k] : (w - 0.5)*accHi[k];
            }
        }
        differ = 0;
        for (label j = 0; j < m; ++j)
        {
            differ |= (c[j] >> 1) ^ (c[0] >> 1);
        }
        c0 = 2*(c[0] >> 1);
    }
    else
    {
        differ = 0;
    }

    // [19], reflected as columnMesh::reflect
    const scalar Bd = B[c0], Bu = B[c0 + 1], Ad = A[c0], Au = A[c0 + 1];
    if (differ)
    {
        #pragma GCC ivdep
        for (label j = 0; j < m; ++j)
        {
            const scalar vs = Interpolate ? v[j] + dt*ex[j] : v[j];
            moveReflect(B[c[j]]*vs + A[c[j]], dt, e, lo, hi, x[j], v[j]);
        }
    }
    else
    {
        #pragma GCC ivdep
        for (label j = 0; j < m; ++j)
        {
            const scalar vs = Interpolate ? v[j] + dt*ex[j] : v[j];
            const bool up = v[j] > 0;
            moveReflect
            (
                (up ? Bu : Bd)*vs + (up ? Au : Ad), dt, e, lo, hi, x[j], v[j]
            );
        }
    }

    // Segment and weight of x^{n+1}, the largest speed in eight lanes
    // (GCC vector type: no reduction order), the next x~
    locateUniform<false>(m, x, v, N, lo, hi, xc0, rdx, dt, kNew, wNew);
    scalarLanes vm;
    std::memcpy(&vm, vMax, sizeof(scalarLanes));
    label j8 = 0;
    for (; j8 + 8 <= m; j8 += 8)
    {
        scalarLanes vl;
        std::memcpy(&vl, v + j8, sizeof(scalarLanes));
        vm = magLanes(vl) > vm ? magLanes(vl) : vm;
    }
    for (; j8 < m; ++j8)
    {
        const scalar av = v[j8] < 0 ? -v[j8] : v[j8];
        vm[0] = av > vm[0] ? av : vm[0];
    }
    std::memcpy(vMax, &vm, sizeof(scalarLanes));
    locateUniform<true>(m, x, v, N, lo, hi, xc0, rdx, dt, kNext, wNext);
}


// Smallest and largest of eight lanes, by halves (exact: no rounding)
__attribute__((always_inline)) inline scalar laneMin(scalarLanes a)
{
    const int64Lanes h4 = {4, 5, 6, 7, 0, 1, 2, 3}, h2 = {2, 3, 0, 1, 6, 7, 4, 5};
    const int64Lanes h1 = {1, 0, 3, 2, 5, 4, 7, 6};
    scalarLanes b = __builtin_shuffle(a, h4);
    a = b < a ? b : a;
    b = __builtin_shuffle(a, h2);
    a = b < a ? b : a;
    b = __builtin_shuffle(a, h1);
    return b[0] < a[0] ? b[0] : a[0];
}

__attribute__((always_inline)) inline scalar laneMax(const scalarLanes a)
{
    return -laneMin(-a);
}


// reflected in lanes (lo2 = 2 lo, hi2 = 2 hi)
__attribute__((always_inline)) inline scalarLanes reflectedLanes
(
    scalarLanes y,
    const scalarLanes lo,
    const scalarLanes hi,
    const scalarLanes lo2,
    const scalarLanes hi2
)
{
    y = y < lo ? lo2 - y : y;
    y = y > hi ? hi2 - y : y;
    return y < lo ? lo : y;
}


// A chunk whose x~ lie in segment k0 (Span: in k0 and k0 + 1) in one
// loop of lanes: [35] with the table entries selected by the sign of v
// (and the segment of x~), [19] reflected, and per segment the lane sums
// at x^{n+1} and at the next x~, on the guess that these lie in the same
// segments. Segment k0 + 1 holds s >= k0 and its weight is s - k0, that
// of segment k0 is s - (k0 - 1) (columnMesh::uniformSegment and
// uniformWeight); the range of s tells whether the guess held. Each
// operation is one that moveUniformLoop, columnMesh and the run sums
// perform, so the results are theirs to the last bit. Without Walls (a
// chunk of segments away from the walls, and for two segments no parcel
// faster than a quarter cell a step, so that no x~ in them was
// reflected) nothing is reflected: where x^{n+1} lies in the segments,
// nothing had to be, and the next x~ lies in them only if it needed no
// reflection either; otherwise the caller reflects the chunk and sums it
// again
template<bool Span, bool Walls>
__attribute__((always_inline)) inline void moveInLanesLoop
(
    const label m,
    scalar* __restrict__ x,
    scalar* __restrict__ v,
    const scalar lo,
    const scalar hi,
    const scalar xc0,
    const scalar rdx,
    const scalar dt,
    const scalar e,
    const scalar* __restrict__ B,
    const scalar* __restrict__ A,
    const label k0,
    scalar* __restrict__ vMax,
    scalar sRange[2][2],
    Foam::mppic1D::fusedParcelKernel::laneSums& sums
)
{
    const scalarLanes zero = {0, 0, 0, 0, 0, 0, 0, 0};
    const scalarLanes lo8 = zero + lo, hi8 = zero + hi;
    const scalarLanes lo2 = zero + 2*lo, hi2 = zero + 2*hi;
    const scalarLanes xc8 = zero + xc0, rdx8 = zero + rdx, dt8 = zero + dt;
    const scalarLanes me8 = zero + (-e), one = zero + 1;
    const scalarLanes Bd8 = zero + B[0], Bu8 = zero + B[1];
    const scalarLanes Ad8 = zero + A[0], Au8 = zero + A[1];
    const scalarLanes Bd1 = zero + B[Span ? 2 : 0], Bu1 = zero + B[Span ? 3 : 1];
    const scalarLanes Ad1 = zero + A[Span ? 2 : 0], Au1 = zero + A[Span ? 3 : 1];
    const scalarLanes km1 = zero + scalar(k0 - 1), k08 = zero + scalar(k0);

    scalarLanes vm;
    std::memcpy(&vm, vMax, sizeof(vm));
    // Per segment (lower, upper): weights at x^{n+1}, at the next x~, and
    // at the next x~ the number with v > 0 and the sums of v; the number
    // in the upper segment at x^{n+1} and at the next x~
    scalarLanes wNew[2] = {zero, zero}, wNext[2] = {zero, zero};
    scalarLanes nUp[2] = {zero, zero}, vUp[2] = {zero, zero};
    scalarLanes vDn[2] = {zero, zero}, nHi[2] = {zero, zero};
    scalarLanes sMin = zero + Foam::GREAT, sMax = zero - Foam::GREAT;
    scalarLanes s2Min = sMin, s2Max = sMax;

    for (label j = 0; j < m; j += 8)
    {
        scalarLanes xv, vv;
        std::memcpy(&xv, x + j, sizeof(xv));
        std::memcpy(&vv, v + j, sizeof(vv));

        // [35], [19] and the reflection (moveReflect)
        const auto up = vv > 0;
        scalarLanes b = up ? Bu8 : Bd8, a = up ? Au8 : Ad8;
        if (Span)
        {
            // Segment of x~
            const scalarLanes y =
                Walls
              ? reflectedLanes(xv + vv*dt8, lo8, hi8, lo2, hi2)
              : xv + vv*dt8;
            const auto upper = (y - xc8)*rdx8 >= k08;
            b = upper ? (up ? Bu1 : Bd1) : b;
            a = upper ? (up ? Au1 : Ad1) : a;
        }
        scalarLanes vp = b*vv + a;
        scalarLanes xp = xv + vp*dt8;
        if (Walls)
        {
            const auto below = xp < lo8;
            xp = below ? lo2 - xp : xp;
            vp = below ? me8*vp : vp;
            const auto above = xp > hi8;
            xp = above ? hi2 - xp : xp;
            vp = above ? me8*vp : vp;
            xp = xp < lo8 ? lo8 : xp;
        }
        std::memcpy(x + j, &xp, sizeof(xp));
        std::memcpy(v + j, &vp, sizeof(vp));
        vm = magLanes(vp) > vm ? magLanes(vp) : vm;

        // Weight at x^{n+1}
        const scalarLanes s = (xp - xc8)*rdx8;
        sMin = s < sMin ? s : sMin;
        sMax = s > sMax ? s : sMax;
        if (Span)
        {
            // Masks select the additions (one masked add each): the same
            // bits as adding 0, as the sums start at +0 and never are -0
            const auto upper = s >= k08, lower = s < k08;
            wNew[0] = lower ? wNew[0] + (s - km1) : wNew[0];
            wNew[1] = upper ? wNew[1] + (s - k08) : wNew[1];
            nHi[0] = upper ? nHi[0] + one : nHi[0];
        }
        else
        {
            wNew[0] += s - km1;
        }

        // Weight, sign and velocity at the next x~ (reflected)
        scalarLanes y = xp + vp*dt8;
        if (Walls)
        {
            y = reflectedLanes(y, lo8, hi8, lo2, hi2);
        }
        const scalarLanes s2 = (y - xc8)*rdx8;
        s2Min = s2 < s2Min ? s2 : s2Min;
        s2Max = s2 > s2Max ? s2 : s2Max;
        const auto up2 = vp > 0;
        if (Span)
        {
            const auto upper = s2 >= k08, lower = s2 < k08;
            const scalarLanes n = up2 ? one : zero;
            const scalarLanes vu = up2 ? vp : zero;
            const scalarLanes vd = up2 ? zero : vp;
            wNext[0] = lower ? wNext[0] + (s2 - km1) : wNext[0];
            wNext[1] = upper ? wNext[1] + (s2 - k08) : wNext[1];
            nHi[1] = upper ? nHi[1] + one : nHi[1];
            nUp[0] = lower ? nUp[0] + n : nUp[0];
            vUp[0] = lower ? vUp[0] + vu : vUp[0];
            vDn[0] = lower ? vDn[0] + vd : vDn[0];
            nUp[1] = upper ? nUp[1] + n : nUp[1];
            vUp[1] = upper ? vUp[1] + vu : vUp[1];
            vDn[1] = upper ? vDn[1] + vd : vDn[1];
        }
        else
        {
            wNext[0] += s2 - km1;
            nUp[0] = up2 ? nUp[0] + one : nUp[0];
            vUp[0] = up2 ? vUp[0] + vp : vUp[0];
            vDn[0] = up2 ? vDn[0] : vDn[0] + vp;
        }
    }

    std::memcpy(vMax, &vm, sizeof(vm));
    sRange[0][0] = laneMin(sMin);
    sRange[0][1] = laneMax(sMax);
    sRange[1][0] = laneMin(s2Min);
    sRange[1][1] = laneMax(s2Max);
    std::memcpy(sums.wNew[0], &wNew[0], sizeof(scalarLanes));
    std::memcpy(sums.wNew[1], &wNew[1], sizeof(scalarLanes));
    std::memcpy(sums.nHiNew, &nHi[0], sizeof(scalarLanes));
    std::memcpy(sums.wNext[0], &wNext[0], sizeof(scalarLanes));
    std::memcpy(sums.wNext[1], &wNext[1], sizeof(scalarLanes));
    std::memcpy(sums.nHiNext, &nHi[1], sizeof(scalarLanes));
    for (int r = 0; r < 2; ++r)
    {
        std::memcpy(sums.nUp[r], &nUp[r], sizeof(scalarLanes));
        std::memcpy(sums.vUp[r], &vUp[r], sizeof(scalarLanes));
        std::memcpy(sums.vDn[r], &vDn[r], sizeof(scalarLanes));
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::mppic1D::fusedParcelKernel::fusedParcelKernel(const columnMesh& column)
:
    column_(column),
    N_(column.nCells()),
    lo_(column.xMin()),
    hi_(column.xMax()),
    xc0_(column.xc()[0]),
    rdx_(column.uniform() ? column.rdx() : 0)
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

__attribute__((target_clones("avx512f", "default")))
void Foam::mppic1D::fusedParcelKernel::moveUniform
(
    const label p0,
    const label m,
    scalar* __restrict__ x,
    scalar* __restrict__ v,
    const inputs& in,
    outputs& out
) const
{
    #define callMoveUniformLoop(Multi, Interp)                               \
        moveUniformLoop<Multi, Interp>                                       \
        (                                                                    \
            m, x + p0, v + p0, Multi ? in.typeId + p0 : nullptr, N_, lo_,    \
            hi_, xc0_, rdx_, in.dt, in.e, in.B, in.A, in.accLo, in.accHi,    \
            in.code >= 0 && !(in.code & 1) ? in.code >> 1 : -1, out.kNew,   \
            out.wNew, out.kNext, out.wNext, out.vMax                         \
        )

    if (in.typeId && in.accLo) callMoveUniformLoop(true, true);
    else if (in.typeId) callMoveUniformLoop(true, false);
    else if (in.accLo) callMoveUniformLoop(false, true);
    else callMoveUniformLoop(false, false);

    #undef callMoveUniformLoop
}


__attribute__((target_clones("avx512f", "default")))
void Foam::mppic1D::fusedParcelKernel::moveInLanes
(
    const label p0,
    const label m,
    scalar* __restrict__ x,
    scalar* __restrict__ v,
    const inputs& in,
    outputs& out,
    laneSums& sums
) const
{
    const label N = N_;
    const label key = in.code >> 1, span = in.code & 1;
    const label k0 = key % (N + 1);
    const label c0 = 2*key;
    scalar sRange[2][2];
    scalar vMax0[8];
    std::memcpy(vMax0, out.vMax, sizeof(vMax0));
    // Segments next to a wall, or x~ that may have been reflected (a
    // parcel that moved more than a quarter cell in the last step)
    const bool walls =
        k0 == 0 || k0 + span >= N
     || (span && in.speedBound*in.dt >= 0.25/rdx_);

    #define callMoveInLanesLoop(Span, Walls)                                 \
        moveInLanesLoop<Span, Walls>                                         \
        (                                                                    \
            m, x + p0, v + p0, lo_, hi_, xc0_, rdx_, in.dt, in.e,            \
            in.B + c0, in.A + c0, k0, out.vMax, sRange, sums                 \
        )

    if (span && walls) callMoveInLanesLoop(true, true);
    else if (span) callMoveInLanesLoop(true, false);
    else if (walls) callMoveInLanesLoop(false, true);
    else callMoveInLanesLoop(false, false);

    #undef callMoveInLanesLoop

    // Segments k0 .. k0 + span hold s in [k0 - 1, k0 + span), where
    // segment 0 holds all s < 0 and segment N all s >= N - 1
    // (columnMesh::uniformSegment); in those two the weight is the
    // constant 1 or 0
    const label kHi = k0 + span;
    auto fits = [k0, kHi, N](const scalar* r)
    {
        return (k0 == 0 || r[0] >= scalar(k0 - 1)) && (kHi == N || r[1] < kHi);
    };

    // Away from the walls, x^{n+1} outside the segment may have needed a
    // reflection: reflect now (as moveReflect), and the sums follow per
    // parcel. (In the segment it lies at least half a cell from a wall.)
    sums.newFits = fits(sRange[0]);
    const bool reflect = !walls && !sums.newFits;
    if (reflect)
    {
        std::memcpy(out.vMax, vMax0, sizeof(vMax0));
        for (label j = 0; j < m; ++j)
        {
            scalar& vp = v[p0 + j];
            reflectMoved(in.e, lo_, hi_, x[p0 + j], vp);
            const scalar av = vp < 0 ? -vp : vp;
            out.vMax[0] = av > out.vMax[0] ? av : out.vMax[0];
        }
    }

    // The constant weights of the wall segments
    auto weights = [&](const scalar nHi[8], scalar w[2][8])
    {
        for (label l = 0; l < 8; ++l)
        {
            w[0][l] = k0 == 0 ? m/8 - nHi[l] : (k0 == N ? 0 : w[0][l]);
            w[1][l] = kHi == N ? 0 : w[1][l];
        }
    };
    if (k0 == 0 || kHi == N)
    {
        weights(sums.nHiNew, sums.wNew);
        weights(sums.nHiNext, sums.wNext);
    }

    sums.k = k0;
    sums.span = span;
    sums.nextFits = !reflect && fits(sRange[1]);
    sums.nHiNewTotal = Foam::mppic1D::laneTotal(sums.nHiNew);
    sums.nHiNextTotal = Foam::mppic1D::laneTotal(sums.nHiNext);

    if (!sums.newFits)
    {
        locateUniform<false>
        (
            m, x + p0, v + p0, N, lo_, hi_, xc0_, rdx_, in.dt,
            out.kNew, out.wNew
        );
    }
    if (sums.nextFits)
    {
        // Two segments narrow to one when either is left empty
        const scalar nHi = sums.nHiNextTotal;
        out.nextCode =
            !span ? in.code
          : nHi == 0 ? 2*key
          : nHi == m ? 2*(key + 1)
          : in.code;
    }
    else
    {
        locateUniform<true>
        (
            m, x + p0, v + p0, N, lo_, hi_, xc0_, rdx_, in.dt,
            out.kNext, out.wNext
        );
        out.nextCode = chunkCode(m, out.kNext, nullptr, N);
        if (out.nextCode >= 0)
        {
            out.nextCode += 2*(key - k0);
        }
    }
}


void Foam::mppic1D::fusedParcelKernel::moveGraded
(
    const label p0,
    const label m,
    scalar* __restrict__ x,
    scalar* __restrict__ v,
    const inputs& in,
    outputs& out
) const
{
    const label N = N_;
    for (label j = 0; j < m; ++j)
    {
        const label p = p0 + j;
        const label s = in.typeId ? in.typeId[p] : 0;
        scalar xp = x[p];
        scalar vp = v[p];

        const scalar xt = column_.reflected(xp + vp*in.dt);
        const label k = column_.segment(xt);
        const label c = 2*(s*(N + 1) + k) + (vp > 0 ? 1 : 0);
        if (in.accLo)
        {
            const scalar w = column_.upperWeight(k, xt);
            vp += in.dt*(w < 0.5 ? (0.5 - w)*in.accLo[k] : (w - 0.5)*in.accHi[k]);
        }
        vp = in.B[c]*vp + in.A[c];

        xp = xp + vp*in.dt;
        column_.reflect(xp, vp, in.e);
        x[p] = xp;
        v[p] = vp;
        out.vMax[0] = max(out.vMax[0], mag(vp));

        const label kn = column_.segment(xp);
        out.kNew[j] = kn;
        out.wNew[j] = column_.upperWeight(kn, xp);

        const scalar xt2 = column_.reflected(xp + vp*in.dt);
        const label k2 = column_.segment(xt2);
        out.kNext[j] = k2;
        out.wNext[j] = column_.upperWeight(k2, xt2);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::mppic1D::fusedParcelKernel::move
(
    const label p0,
    const label m,
    scalar* x,
    scalar* v,
    const inputs& in,
    outputs& out
) const
{
    if (column_.uniform())
    {
        moveUniform(p0, m, x, v, in, out);
    }
    else
    {
        moveGraded(p0, m, x, v, in, out);
    }
    out.nextCode =
        chunkCode(m, out.kNext, in.typeId ? in.typeId + p0 : nullptr, N_);
}


Foam::label Foam::mppic1D::fusedParcelKernel::chunkCode
(
    const label m,
    const label* kNext,
    const label* typeId,
    const label N
)
{
    label kMin = kNext[0], kMax = kNext[0], differ = 0;
    for (label j = 0; j < m; ++j)
    {
        kMin = kNext[j] < kMin ? kNext[j] : kMin;
        kMax = kNext[j] > kMax ? kNext[j] : kMax;
    }
    if (typeId)
    {
        for (label j = 0; j < m; ++j)
        {
            differ |= typeId[j] ^ typeId[0];
        }
    }
    if (differ || kMax - kMin > 1)
    {
        return -1;
    }
    return 2*((typeId ? typeId[0] : 0)*(N + 1) + kMin) + (kMax - kMin);
}


void Foam::mppic1D::fusedParcelKernel::locateNext
(
    const label p0,
    const label m,
    const scalar* x,
    const scalar* v,
    const label* typeId,
    const scalar dt,
    outputs& out
) const
{
    for (label j = 0; j < m; ++j)
    {
        const label p = p0 + j;
        const scalar xt = column_.reflected(x[p] + v[p]*dt);
        const label k = column_.segment(xt);
        out.kNext[j] = k;
        out.wNext[j] = column_.upperWeight(k, xt);
    }
    out.nextCode = chunkCode(m, out.kNext, typeId ? typeId + p0 : nullptr, N_);
}


// ************************************************************************* //
