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

Description
    The one source of the parcel loops of simdKernels, over eight lanes of
    simdLanes.H in registers of mppic1D_simdWidth scalars. Included by one
    translation unit per instruction set (simdKernels*.C) after that
    unit's target pragma, which defines mppic1D_simdWidth and
    mppic1D_simdTable (the name of its table) and includes
    simdKernels.H, simdLanes.H and parcelMotion.H first. Everything here
    has internal linkage, so no function compiled for one instruction set
    can stand in for another's.

    The fused kernel (fusedParcelKernel.H): the parcels are kept sorted,
    so nearly every chunk's x~ lie in one segment or two neighbouring ones
    (inputs::code, found by the last step). Such a chunk takes
    moveInLanes: one loop over the chunk eight parcels at a time that
    selects the table entries of [35] by the sign of v and the segment
    (and adds the stress acceleration interpolated at the weight of x~
    where asked), moves, reflects, and sums the chunk per segment at
    x^{n+1} and at the
    next x~ on the guess that these lie in the same segments. Other chunks
    take moveUniform, whose loops (vectorised by the compiler, one parcel
    an element) give per-parcel segments and weights for the caller to
    sum. Every operation is one of parcelMotion.H, and the sums are those
    of thetaRunSum and faceRunSum lane by lane, so that theta summed is
    what a restart recomputes.

    The drag per parcel (the Re^(2/3) term, or radii that vary within a
    species: parcelCloud's perParcelDrag_): dragSums finds the range of
    the segments of a chunk's x~ and, for a chunk in one or two segments
    (nearly all of sorted parcels), locates x~, evaluates D of the drag
    law (dragLaw.H) and adds the terms of the sums (with
    stressInterpolation conservative those of its weights,
    parcelForcing::faceWeights, too) to their lanes in one loop of
    registers (laneSumsLoop, D kept; with the Re term Re^(2/3) of the
    chunk first, in loops of its own); for other chunks provisional
    locates x~ and evaluates D per parcel, and dragSums forms the terms
    and their lanes (x~ located once: provisionalRange keeps each s).
    moveDragged moves the chunk with the kept D, or without the Re term,
    with the void fraction interpolated and radii per species forms D
    again (interpolatedLawLoop: lawLoop's operations, none kept); a chunk
    in one interior segment with D kept moves in one loop of lanes that
    sums theta^{n+1} too, where x^{n+1} stays in the segment
    (moveOneSegment). With radii per parcel and one nParticle, laneSumsLoop
    and moveOneSegment form the parcel volumes of the radii themselves
    (radiusVolume; dragInputs::volumeNumber). Those are
    loops that the compiler vectorises: the table entries of a chunk in one or two segments are
    selected from registers, the others read one by one. The operations are those of parcelCloud's two passes in their
    order, but for Re^(2/3) (dragLaw::twoThirdsPower); elementwise, so
    every path gives the same bits.

\*---------------------------------------------------------------------------*/

// The formulas of dragLaw.H over this unit's vector registers are inlined:
// no ABI of a vector argument or result applies (GCC warns at the end of
// the unit, where the instruction set is popped)
#pragma GCC diagnostic ignored "-Wpsabi"

namespace
{

using namespace Foam;
using namespace Foam::mppic1D;
using namespace Foam::mppic1D::parcelMotion;
using Foam::mppic1D::simd::select;

const int W = mppic1D_simdWidth;
typedef simd::lanes<W> L;

mppic1D_lane L bc(const scalar x)
{
    return simd::broadcast<W>(x);
}


// Segment and weight of x (x^{n+1}, or the next x~ with Next) of moved
// parcels, from the stored x and v
template<bool Next>
mppic1D_lane void locateUniform
(
    const label m,
    const scalar* __restrict__ x,
    const scalar* __restrict__ v,
    const simdKernels::column& col,
    const scalar dt,
    label* __restrict__ k,
    scalar* __restrict__ w
)
{
    const label N = col.N;
    const scalar lo = col.lo, hi = col.hi, xc0 = col.xc0, rdx = col.rdx;
    #pragma GCC ivdep
    for (label j = 0; j < m; ++j)
    {
        const scalar y = Next ? reflected(advanced(x[j], v[j], dt), lo, hi) : x[j];
        const scalar s = uniformCoordinate(y, xc0, rdx);
        k[j] = uniformSegment(s, N);
        w[j] = uniformWeight(s, k[j], N);
    }
}


// The largest |v| of m parcels into the eight lanes vMax
mppic1D_lane void largestSpeed
(
    const label m,
    const scalar* __restrict__ v,
    scalar* __restrict__ vMax
)
{
    L vm = simd::load<W>(vMax);
    label j8 = 0;
    for (; j8 + 8 <= m; j8 += 8)
    {
        vm = simd::maxLanes(vm, simd::magLanes(simd::load<W>(v + j8)));
    }
    simd::store(vMax, vm);
    for (; j8 < m; ++j8)
    {
        const scalar av = v[j8] < 0 ? -v[j8] : v[j8];
        vMax[0] = av > vMax[0] ? av : vMax[0];
    }
}


// The loop of moveUniform, for one species or several (without the
// branch on the species inside the loop, which would stop vectorisation)
template<bool MultiSpecies, bool Interpolate>
mppic1D_lane void moveUniformLoop
(
    const label m,
    scalar* __restrict__ x,
    scalar* __restrict__ v,
    const speciesIndex* __restrict__ id,
    const simdKernels::column& col,
    const simdKernels::inputs& in,
    const label key,
    simdKernels::outputs& out
)
{
    const label N = col.N;
    const scalar lo = col.lo, hi = col.hi, xc0 = col.xc0, rdx = col.rdx;
    const scalar dt = in.dt, me = -in.e;
    const scalar* __restrict__ B = in.B;
    const scalar* __restrict__ A = in.A;
    const scalar* __restrict__ accLo = in.accLo;
    const scalar* __restrict__ accHi = in.accHi;

    // Short loops rather than one long one: each iteration's chain
    // of dependent operations is short, so the processor overlaps many
    // (one long loop measured 1.5x slower). The tables are read only and
    // the arrays distinct.
    label c[fusedParcelKernel::maxChunk];
    scalar ex[fusedParcelKernel::maxChunk];
    c[0] = 0;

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
            const scalar st =
                uniformCoordinate
                (
                    reflected(advanced(x[j], v[j], dt), lo, hi), xc0, rdx
                );
            const label k = uniformSegment(st, N);
            c[j] = 2*(s*(N + 1) + k) + (v[j] > 0 ? 1 : 0);
            if (Interpolate)
            {
                const scalar w = uniformWeight(st, k, N);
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

    // [19], reflected
    const scalar Bd = B[c0], Bu = B[c0 + 1], Ad = A[c0], Au = A[c0 + 1];
    if (differ)
    {
        #pragma GCC ivdep
        for (label j = 0; j < m; ++j)
        {
            const scalar vs = Interpolate ? v[j] + dt*ex[j] : v[j];
            scalar vp = velocity(B[c[j]], A[c[j]], vs);
            scalar xp = advanced(x[j], vp, dt);
            reflectMoved(me, lo, hi, xp, vp);
            x[j] = xp;
            v[j] = vp;
        }
    }
    else
    {
        #pragma GCC ivdep
        for (label j = 0; j < m; ++j)
        {
            const scalar vs = Interpolate ? v[j] + dt*ex[j] : v[j];
            const bool up = v[j] > 0;
            scalar vp = velocity(up ? Bu : Bd, up ? Au : Ad, vs);
            scalar xp = advanced(x[j], vp, dt);
            reflectMoved(me, lo, hi, xp, vp);
            x[j] = xp;
            v[j] = vp;
        }
    }

    // Segment and weight of x^{n+1}, the largest speed, the next x~
    locateUniform<false>(m, x, v, col, dt, out.kNew, out.wNew);
    largestSpeed(m, v, out.vMax);
    locateUniform<true>(m, x, v, col, dt, out.kNext, out.wNext);
}


void moveUniform
(
    const simdKernels::column& col,
    const label p0,
    const label m,
    scalar* __restrict__ x,
    scalar* __restrict__ v,
    const simdKernels::inputs& in,
    simdKernels::outputs& out
)
{
    const label key = in.code >= 0 && !(in.code & 1) ? in.code >> 1 : -1;
    #define callMoveUniformLoop(Multi, Interp)                               \
        moveUniformLoop<Multi, Interp>                                       \
        (                                                                    \
            m, x + p0, v + p0, Multi ? in.typeId + p0 : nullptr, col, in,    \
            key, out                                                         \
        )

    if (in.typeId && in.accLo) callMoveUniformLoop(true, true);
    else if (in.typeId) callMoveUniformLoop(true, false);
    else if (in.accLo) callMoveUniformLoop(false, true);
    else callMoveUniformLoop(false, false);

    #undef callMoveUniformLoop
}


// A chunk whose x~ lie in segment k0 (Span: in k0 and k0 + 1) in one
// loop of lanes: [35] with the table entries selected by the sign of v
// (and the segment of x~), [19] reflected, and per segment the lane sums
// at x^{n+1} and at the next x~, on the guess that these lie in the same
// segments. Segment k0 + 1 holds s >= k0 and its weight is s - k0, that
// of segment k0 is s - (k0 - 1) (uniformSegment and uniformWeight); the
// guess held where every s lies in [sLo, sHi) (outside[0] false for
// x^{n+1}, outside[1] for the next x~). Without Walls (a chunk of segments away
// from the walls, and for two segments no parcel faster than a quarter
// cell a step, so that no x~ in them was reflected) nothing is
// reflected: where x^{n+1} lies in the segments, nothing had to be, and
// the next x~ lies in them only if it needed no reflection either;
// otherwise the caller reflects the chunk and sums it again. So without
// Walls the guess at the next x~ counts only where it held at x^{n+1},
// and the loop keeps only the range of s at x^{n+1}: the next x~ lie
// within the chunk's largest |v| dt of them, and where that bound leaves
// [sLo, sHi), their range is found from the moved x and v.
//
// The weights and velocities are summed lane by lane (lane l: parcels
// j = l mod 8). What is exact in any order is kept in one register: the
// largest speed, the range of s, and the numbers of parcels (integer
// counters), which go to lane 0 of their sums, the other lanes 0, so
// that every path stores the same lanes
// Registers of W lanes in one pass of moveInLanesLoop: on AVX2 the eight
// lanes go in two passes over the chunk of one register each, so that a
// pass's sums and constants fit the sixteen registers (lanes are summed
// apart, so the passes give the bits of one); otherwise one pass
const int passRegisters = W == 4 ? 1 : 8/W;
typedef simd::lanesOf<W, passRegisters> H;

mppic1D_lane H bcPass(const scalar x)
{
    return simd::broadcastOf<W, passRegisters>::value(x);
}

mppic1D_lane simd::lanesOf<W, 1> foldMaxPass(const H& x)
{
    return simd::foldOf<W, passRegisters>::max(x);
}

mppic1D_lane simd::lanesOf<W, 1> foldMinPass(const H& x)
{
    return simd::foldOf<W, passRegisters>::min(x);
}

typedef simd::countsOf<W> C;

mppic1D_lane C countPass(const C& n, const simd::masksOf<W, passRegisters>& c)
{
    return simd::countOf<W, passRegisters>::add(n, c);
}


// The stress acceleration's change within the segments k0, k0 + 1 of x~
// that moveInLanesLoop adds with Interp (as moveUniformLoop): accLo and
// accHi of the two, and the constant weights of the wall segments (the
// lower one's fixed at wLo in segment 0 or N, the upper's at 0 in N)
struct laneInterpolation
{
    scalar lo0, lo1, hi0, hi1;
    bool loFixed, hiFixed;
    scalar wLo;
};


template<bool Span, bool Walls, bool Interp>
mppic1D_lane void moveInLanesLoop
(
    const label m,
    scalar* __restrict__ x,
    scalar* __restrict__ v,
    const simdKernels::column& col,
    const scalar dt,
    const scalar e,
    const scalar* __restrict__ B,
    const scalar* __restrict__ A,
    const label k0,
    const scalar sLo,
    const scalar sHi,
    const laneInterpolation& ip,
    scalar* __restrict__ vMax,
    bool outside[2],
    simdKernels::laneSums& sums
)
{
    typedef simd::lanesOf<W, 1> R;
    const int hW = W*passRegisters;

    // In lane registers: the largest speed of the chunk, the numbers of
    // parcels with v > 0 at the next x~ and in the upper segment (integer
    // counters), the range of s at x^{n+1} and (with Walls) that at the
    // next x~
    R vm = simd::broadcastOf<W, 1>::value(0);
    const C zeroC = C();
    C nUp[2] = {zeroC, zeroC}, nHi[2] = {zeroC, zeroC};
    R sMin = simd::broadcastOf<W, 1>::value(GREAT);
    R sMax = simd::broadcastOf<W, 1>::value(-GREAT);
    R s2Min = sMin, s2Max = sMax;

    for (int h = 0; h < 8; h += hW)
    {
        const H zero = bcPass(0);
        const H lo = bcPass(col.lo), hi = bcPass(col.hi);
        const H xc0 = bcPass(col.xc0), rdx = bcPass(col.rdx);
        const H dtL = bcPass(dt);
        const H me = bcPass(-e);
        const H Bd = bcPass(B[0]), Bu = bcPass(B[1]);
        const H Ad = bcPass(A[0]), Au = bcPass(A[1]);
        const H Bd1 = bcPass(B[Span ? 2 : 0]), Bu1 = bcPass(B[Span ? 3 : 1]);
        const H Ad1 = bcPass(A[Span ? 2 : 0]), Au1 = bcPass(A[Span ? 3 : 1]);
        const H km1 = bcPass(scalar(k0 - 1));
        const H kk0 = bcPass(scalar(k0));

        // Per segment (lower, upper), lanes h .. h + hW - 1: weights at
        // x^{n+1}, at the next x~, and at the next x~ the sums of v for
        // v > 0 and v <= 0
        H wNew[2] = {zero, zero}, wNext[2] = {zero, zero};
        H vUp[2] = {zero, zero}, vDn[2] = {zero, zero};

        for (label j = h; j < m; j += 8)
        {
            // The parcels of the next chunk asked for from memory (for
            // writing) while this one is moved
            __builtin_prefetch(x + j + fusedParcelKernel::maxChunk, 1);
            __builtin_prefetch(v + j + fusedParcelKernel::maxChunk, 1);
            const H xv = simd::memoryOf<W, passRegisters>::load(x + j);
            const H vv = simd::memoryOf<W, passRegisters>::load(v + j);

            // [35], [19] and the reflection
            const auto up = vv > zero;
            H b = select(up, Bu, Bd), a = select(up, Au, Ad);
            H vs = vv;
            if (Span || Interp)
            {
                // Segment of x~ (reflected: with Interp its weight too)
                const H y =
                    Walls || Interp
                  ? reflected(advanced(xv, vv, dtL), lo, hi)
                  : advanced(xv, vv, dtL);
                const H sy = uniformCoordinate(y, xc0, rdx);
                const auto upper = aboveSegment(sy, Span ? kk0 : bcPass(GREAT));
                if (Span)
                {
                    b = select(upper, select(up, Bu1, Bd1), b);
                    a = select(upper, select(up, Au1, Ad1), a);
                }
                if (Interp)
                {
                    // The weight of x~ (uniformWeight) and the stress
                    // acceleration's change there, v + dt ex for [35]
                    H w = sy - (Span ? select(upper, kk0, km1) : km1);
                    if (ip.loFixed)
                    {
                        w = select(upper, w, bcPass(ip.wLo));
                    }
                    if (Span && ip.hiFixed)
                    {
                        w = select(upper, zero, w);
                    }
                    const H half = bcPass(0.5);
                    const H aLo =
                        Span
                      ? select(upper, bcPass(ip.lo1), bcPass(ip.lo0))
                      : bcPass(ip.lo0);
                    const H aHi =
                        Span
                      ? select(upper, bcPass(ip.hi1), bcPass(ip.hi0))
                      : bcPass(ip.hi0);
                    const H ex =
                        select(w < half, (half - w)*aLo, (w - half)*aHi);
                    vs = vv + dtL*ex;
                }
            }
            H vp = velocity(b, a, vs);
            H xp = advanced(xv, vp, dtL);
            if (Walls)
            {
                reflectMoved(me, lo, hi, xp, vp);
            }
            simd::store(x + j, xp);
            simd::store(v + j, vp);
            vm = simd::maxLanes(vm, foldMaxPass(simd::magLanes(vp)));

            // Weight at x^{n+1}
            const H s = uniformCoordinate(xp, xc0, rdx);
            sMin = simd::minLanes(sMin, foldMinPass(s));
            sMax = simd::maxLanes(sMax, foldMaxPass(s));
            if (Span)
            {
                // Masks select the additions (one masked add each): the same
                // bits as adding 0, as the sums start at +0 and never are -0
                const auto upper = aboveSegment(s, kk0), lower = s < kk0;
                wNew[0] =
                    select(lower, wNew[0] + interiorWeight(s, km1), wNew[0]);
                wNew[1] =
                    select(upper, wNew[1] + interiorWeight(s, kk0), wNew[1]);
                nHi[0] = countPass(nHi[0], upper);
            }
            else
            {
                wNew[0] = wNew[0] + interiorWeight(s, km1);
            }

            // Weight, sign and velocity at the next x~ (reflected)
            H y = advanced(xp, vp, dtL);
            if (Walls)
            {
                y = reflected(y, lo, hi);
            }
            const H s2 = uniformCoordinate(y, xc0, rdx);
            if (Walls)
            {
                s2Min = simd::minLanes(s2Min, foldMinPass(s2));
                s2Max = simd::maxLanes(s2Max, foldMaxPass(s2));
            }
            const auto up2 = vp > zero;
            if (Span)
            {
                const auto upper = aboveSegment(s2, kk0), lower = s2 < kk0;
                const H vu = select(up2, vp, zero);
                const H vd = select(up2, zero, vp);
                wNext[0] =
                    select(lower, wNext[0] + interiorWeight(s2, km1), wNext[0]);
                wNext[1] =
                    select(upper, wNext[1] + interiorWeight(s2, kk0), wNext[1]);
                nHi[1] = countPass(nHi[1], upper);
                nUp[0] = countPass(nUp[0], simd::both(lower, up2));
                nUp[1] = countPass(nUp[1], simd::both(upper, up2));
                vUp[0] = select(lower, vUp[0] + vu, vUp[0]);
                vDn[0] = select(lower, vDn[0] + vd, vDn[0]);
                vUp[1] = select(upper, vUp[1] + vu, vUp[1]);
                vDn[1] = select(upper, vDn[1] + vd, vDn[1]);
            }
            else
            {
                wNext[0] = wNext[0] + interiorWeight(s2, km1);
                nUp[0] = countPass(nUp[0], up2);
                vUp[0] = select(up2, vUp[0] + vp, vUp[0]);
                vDn[0] = select(up2, vDn[0], vDn[0] + vp);
            }
        }

        for (int r = 0; r < 2; ++r)
        {
            simd::store(sums.wNew[r] + h, wNew[r]);
            simd::store(sums.wNext[r] + h, wNext[r]);
            simd::store(sums.vUp[r] + h, vUp[r]);
            simd::store(sums.vDn[r] + h, vDn[r]);
        }
    }

    const scalar vChunk = simd::registerMax<W>(vm);
    simd::store(vMax, simd::maxLanes(simd::foldMax(simd::load<W>(vMax)), vm));
    auto inRange = [&](const scalar lo, const scalar hi)
    {
        return lo >= sLo && hi < sHi;
    };
    const scalar s0 = simd::registerMin<W>(sMin);
    const scalar s1 = simd::registerMax<W>(sMax);
    outside[0] = !inRange(s0, s1);
    if (Walls)
    {
        outside[1] =
            !inRange(simd::registerMin<W>(s2Min), simd::registerMax<W>(s2Max));
    }
    else if (outside[0])
    {
        // The next x~ count only where x^{n+1} lie in the segments
        outside[1] = true;
    }
    else
    {
        // The next x~ (not reflected) lie within margin of the x^{n+1} in
        // s: |v| dt/dx with the rounding of x + v dt and of s (a few
        // ulps of the positions, in cells), here bounded far above. Closer
        // to the ends of the segments, the s of the next x~ are compared
        const scalar margin =
            (1 + 1e-9)*vChunk*dt*col.rdx
          + 1e-9*col.rdx*(mag(col.lo) + mag(col.hi) + mag(col.xc0));
        outside[1] = !inRange(s0 - margin, s1 + margin);
        if (outside[1])
        {
            scalar lo = GREAT, hi = -GREAT;
            for (label j = 0; j < m; ++j)
            {
                const scalar s2 =
                    uniformCoordinate(advanced(x[j], v[j], dt), col.xc0, col.rdx);
                lo = s2 < lo ? s2 : lo;
                hi = s2 > hi ? s2 : hi;
            }
            outside[1] = !inRange(lo, hi);
        }
    }
    // The numbers in lane 0 (their lane total), each stored whole
    for (int r = 0; r < 2; ++r)
    {
        simd::store(sums.nUp[r], simd::firstLane<W>(simd::countTotal(nUp[r])));
    }
    sums.nHiNewTotal = simd::countTotal(nHi[0]);
    sums.nHiNextTotal = simd::countTotal(nHi[1]);
    simd::store(sums.nHiNew, simd::firstLane<W>(sums.nHiNewTotal));
    simd::store(sums.nHiNext, simd::firstLane<W>(sums.nHiNextTotal));
}


void moveInLanes
(
    const simdKernels::column& col,
    const label p0,
    const label m,
    scalar* __restrict__ x,
    scalar* __restrict__ v,
    const simdKernels::inputs& in,
    simdKernels::outputs& out,
    simdKernels::laneSums& sums
)
{
    const label N = col.N;
    const label key = in.code >> 1, span = in.code & 1;
    const label k0 = key % (N + 1);
    const label c0 = 2*key;
    bool outside[2];
    scalar vMax0[8];
    std::memcpy(vMax0, out.vMax, sizeof(vMax0));
    // Segments next to a wall, or x~ that may have been reflected (a
    // parcel that moved more than a quarter cell in the last step)
    const bool walls =
        k0 == 0 || k0 + span >= N
     || (span && in.speedBound*in.dt >= 0.25/col.rdx);

    // Segments k0 .. k0 + span hold s in [k0 - 1, k0 + span), where
    // segment 0 holds all s < 0 and segment N all s >= N - 1
    // (uniformSegment); in those two the weight is the constant 1 or 0
    const label kHi = k0 + span;
    const scalar sLo = k0 == 0 ? -GREAT : scalar(k0 - 1);
    const scalar sHi = kHi == N ? GREAT : scalar(kHi);

    // The interpolated stress acceleration of segments k0, kHi. Where it
    // does not change within either (accLo = accHi = 0: the conservative
    // coupling's dense segments) the loop without it gives the same bits,
    // v + dt (+-0) = v, provided the table's A of the chunk is not 0 (then
    // b v + A does not depend on the sign of a zero v)
    bool interp = in.accLo;
    laneInterpolation ip{0, 0, 0, 0, k0 == 0 || k0 == N, kHi == N, 0};
    ip.wLo = k0 == 0 ? 1 : 0;
    if (interp)
    {
        ip.lo0 = in.accLo[k0];
        ip.lo1 = in.accLo[kHi];
        ip.hi0 = in.accHi[k0];
        ip.hi1 = in.accHi[kHi];
        const scalar* A = in.A + c0;
        interp =
            ip.lo0 != 0 || ip.lo1 != 0 || ip.hi0 != 0 || ip.hi1 != 0
         || A[0] == 0 || A[1] == 0 || A[span ? 2 : 0] == 0
         || A[span ? 3 : 1] == 0;
    }

    #define callMoveInLanesLoop(Span, Walls, Interp)                         \
        moveInLanesLoop<Span, Walls, Interp>                                 \
        (                                                                    \
            m, x + p0, v + p0, col, in.dt, in.e, in.B + c0, in.A + c0, k0,   \
            sLo, sHi, ip, out.vMax, outside, sums                            \
        )
    #define callMoveInLanesInterp(Span, Walls)                               \
        if (interp) callMoveInLanesLoop(Span, Walls, true);                  \
        else callMoveInLanesLoop(Span, Walls, false);

    if (span && walls) { callMoveInLanesInterp(true, true) }
    else if (span) { callMoveInLanesInterp(true, false) }
    else if (walls) { callMoveInLanesInterp(false, true) }
    else { callMoveInLanesInterp(false, false) }

    #undef callMoveInLanesInterp
    #undef callMoveInLanesLoop

    // Away from the walls, x^{n+1} outside the segment may have needed a
    // reflection: reflect now, and the sums follow per parcel. (In the
    // segment it lies at least half a cell from a wall.)
    sums.newFits = !outside[0];
    const bool reflect = !walls && !sums.newFits;
    if (reflect)
    {
        std::memcpy(out.vMax, vMax0, sizeof(vMax0));
        for (label j = 0; j < m; ++j)
        {
            scalar& vp = v[p0 + j];
            reflectMoved(-in.e, col.lo, col.hi, x[p0 + j], vp);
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
    sums.nextFits = !reflect && !outside[1];

    if (!sums.newFits)
    {
        locateUniform<false>
        (
            m, x + p0, v + p0, col, in.dt, out.kNew, out.wNew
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
            m, x + p0, v + p0, col, in.dt, out.kNext, out.wNext
        );
        out.nextCode = fusedParcelKernel::chunkCode(m, out.kNext, nullptr, N);
        if (out.nextCode >= 0)
        {
            out.nextCode += 2*(key - k0);
        }
    }
}


// The range kMin .. kMax of m segments
mppic1D_lane void segmentRange
(
    const label m,
    const label* __restrict__ k,
    label& kMin,
    label& kMax
)
{
    label lo = k[0], hi = k[0];
    for (label j = 0; j < m; ++j)
    {
        lo = k[j] < lo ? k[j] : lo;
        hi = k[j] > hi ? k[j] : hi;
    }
    kMin = lo;
    kMax = hi;
}


// parcelArrays::volumeOf(N, r) = N (4/3 pi) r r r of radii r (V: a
// scalar or a register of them), the first product nK = N (4/3 pi)
// formed once (volumeFactor): the same operations in their order
mppic1D_lane scalar volumeFactor(const scalar N)
{
    return N*(4.0/3.0*M_PI);
}

template<class V>
mppic1D_lane V radiusVolume(const V& nK, const V& r)
{
    return nK*r*r*r;
}


// The table entry t[k] of a parcel in segment k, k in kMin .. kMin + 2: in
// a chunk of a few segments (the parcels are sorted) selected from the
// entries t0, t1, t2 of kMin, kMin + 1, kMin + 2 (vectorised, no gather);
// otherwise read (Few false)
template<bool Few>
mppic1D_lane scalar entry
(
    const scalar* __restrict__ t,
    const label k,
    const label kMin,
    const scalar t0,
    const scalar t1,
    const scalar t2
)
{
    return Few ? (k == kMin ? t0 : (k == kMin + 1 ? t1 : t2)) : t[k];
}


// D [6] of a parcel of the drag law: D_s of its radius (PerRadius), or
// Ds0 (of the radius all share, or c), the factors of its upwind cell e
// [33], and for the Re term [31] the S-weighted rho_G of its segment's
// cells (lower, upper; weight w) and [32] u_G of the segment (the order of
// the drag models' operations; Re^(2/3) from dragLaw::twoThirdsPower)
template<bool PerRadius, bool Reynolds>
mppic1D_lane scalar lawD
(
    const dragLaw& law,
    const scalar Ds0,
    const float r,
    const scalar v,
    const scalar w,
    const scalar f1,
    const scalar f2,
    const scalar rhoLo,
    const scalar rhoHi,
    const scalar uG
)
{
    const scalar Ds = PerRadius ? dragLaw::stokesRate(law.c, r) : Ds0;
    if (!Reynolds)
    {
        return Ds*f1;
    }
    const scalar rhoG = (1 - w)*rhoLo + w*rhoHi;
    const scalar du = uG - v;
    const scalar Re = law.cRe*rhoG*std::fabs(du)*r;
    return dragLaw::rate(Ds, f1, f2, dragLaw::twoThirdsPower(Re));
}


// A factor (f1, f2) of dragVoidFraction interpolated: the entries of the
// segment's cells k, k + 1 at weight w (entry: selected from those of
// cells kMin .. kMin + 2, t0 .. t2, with Few)
template<bool Few>
mppic1D_lane scalar interpolatedFactor
(
    const scalar* __restrict__ t,
    const label k,
    const scalar w,
    const label kMin,
    const scalar t0,
    const scalar t1,
    const scalar t2
)
{
    return
        dragLaw::interpolated
        (
            entry<Few>(t, k, kMin, t0, t1, t2),
            entry<Few>(t, k + 1, kMin, t0, t1, t2), w
        );
}


// D of m parcels of segments k, weights w (x~) whose segments lie in
// kMin .. kMin + 1 (Few) or anywhere; the void-fraction factors of the
// upwind cell [33], or interpolated between the segment's cells (InterpEps)
template<bool Few, bool PerRadius, bool Reynolds, bool InterpEps>
mppic1D_lane void lawLoop
(
    const label m,
    const scalar* __restrict__ v,
    const float* __restrict__ r,
    const label* __restrict__ k,
    const scalar* __restrict__ w,
    const label kMin,
    const label N,
    const simdKernels::dragInputs& in,
    scalar* __restrict__ D
)
{
    const dragLaw law = in.law;
    const scalar Ds0 =
        law.perRadius ? dragLaw::stokesRate(law.c, r[0]) : law.c;
    const scalar* __restrict__ f1 = law.f1;
    const scalar* __restrict__ f2 = Reynolds ? law.f2 : law.f1;
    const scalar* __restrict__ rhoG = in.rhoG;
    const scalar* __restrict__ uFace = in.uFace;

    // The entries of cells kMin .. kMin + 2 (padded: N + 2 of them) and
    // of faces kMin, kMin + 1 (N + 1)
    const label c1 = kMin + 1 < N + 1 ? kMin + 1 : N + 1;
    const label c2 = kMin + 2 < N + 1 ? kMin + 2 : N + 1;
    const label u1 = kMin + 1 < N ? kMin + 1 : N;
    const scalar f10 = f1 ? f1[kMin] : 1, f11 = f1 ? f1[c1] : 1;
    const scalar f12 = f1 ? f1[c2] : 1;
    const scalar f20 = Reynolds ? f2[kMin] : 0, f21 = Reynolds ? f2[c1] : 0;
    const scalar f22 = Reynolds ? f2[c2] : 0;
    const scalar r0 = Reynolds ? rhoG[kMin] : 0, r1 = Reynolds ? rhoG[c1] : 0;
    const scalar r2 = Reynolds ? rhoG[c2] : 0;
    const scalar g0 = Reynolds ? uFace[kMin] : 0, g1 = Reynolds ? uFace[u1] : 0;

    // The entries of each parcel, then D (two loops: one would not
    // vectorise)
    const label nMax = fusedParcelKernel::maxChunk;
    scalar F1[nMax], F2[nMax], rLo[nMax], rHi[nMax], uG[nMax];
    #pragma GCC ivdep
    for (label j = 0; j < m; ++j)
    {
        const label kj = k[j];
        const label e = v[j] > 0 ? kj + 1 : kj;
        const bool hi = kj != kMin;
        if (InterpEps)
        {
            const scalar wj = w[j];
            F1[j] =
                f1 ? interpolatedFactor<Few>(f1, kj, wj, kMin, f10, f11, f12)
              : 1;
            F2[j] =
                Reynolds
              ? interpolatedFactor<Few>(f2, kj, wj, kMin, f20, f21, f22)
              : 0;
        }
        else
        {
            F1[j] = f1 ? entry<Few>(f1, e, kMin, f10, f11, f12) : 1;
            F2[j] = Reynolds ? entry<Few>(f2, e, kMin, f20, f21, f22) : 0;
        }
        rLo[j] = !Reynolds ? 0 : Few ? (hi ? r1 : r0) : rhoG[kj];
        rHi[j] = !Reynolds ? 0 : Few ? (hi ? r2 : r1) : rhoG[kj + 1];
        uG[j] = !Reynolds ? 0 : Few ? (hi ? g1 : g0) : uFace[kj];
    }
    #pragma GCC ivdep
    for (label j = 0; j < m; ++j)
    {
        D[j] =
            lawD<PerRadius, Reynolds>
            (
                law, Ds0, r[j], v[j], w[j], F1[j], F2[j], rLo[j], rHi[j],
                uG[j]
            );
    }
}


// The drag per parcel at x~: segment and weight of x~ [24] (reflected at
// the walls, as parcelCloud::provisionalChunk), then D of the drag law
// with the gas state at n
template<bool PerRadius, bool Reynolds>
mppic1D_lane void provisionalLoop
(
    const label m,
    const scalar* __restrict__ v,
    const float* __restrict__ r,
    const simdKernels::column& col,
    const simdKernels::dragInputs& in,
    const label* __restrict__ k,
    const scalar* __restrict__ w,
    scalar* __restrict__ D
)
{
    label kMin, kMax;
    segmentRange(m, k, kMin, kMax);
    #define callLawLoop(Few, Interp)                                         \
        lawLoop<Few, PerRadius, Reynolds, Interp>                            \
        (m, v, r, k, w, kMin, col.N, in, D)
    const bool few = kMax - kMin <= 1;
    if (in.interpolateEps)
    {
        if (few) callLawLoop(true, true);
        else callLawLoop(false, true);
    }
    else
    {
        if (few) callLawLoop(true, false);
        else callLawLoop(false, false);
    }
    #undef callLawLoop
}


// The cache lines of the parcels of the next chunk, those of p0 + j0 ..
// p0 + j0 + n - 1 of its scalars (and floats) asked for from memory (Rw 1:
// for writing): the loops of a chunk then overlap the next one's reads
// with their work (on its own, the processor fetches only while the
// chunk's loads miss)
template<class T, int Rw = 0>
mppic1D_lane void prefetchNext(const T* p, const label j0, const label n)
{
    const label lineItems = 64/sizeof(T);
    const T* q = p + fusedParcelKernel::maxChunk + j0;
    for (label j = 0; j < n; j += lineItems)
    {
        __builtin_prefetch(q + j, Rw, 2);
    }
}


// Segment and weight of x~ [24] of m parcels (reflected at the walls, as
// parcelCloud::provisionalChunk), in blocks, each asking for a block of
// the next chunk's x, v (and radii and D where formed)
mppic1D_lane void locateProvisional
(
    const simdKernels::column& col,
    const label m,
    const scalar* __restrict__ x,
    const scalar* __restrict__ v,
    const float* __restrict__ r,
    const simdKernels::dragInputs& in,
    label* __restrict__ k,
    scalar* __restrict__ w,
    scalar* __restrict__ D
)
{
    const label block = 32;
    for (label j0 = 0; j0 < m; j0 += block)
    {
        const label n = m - j0 < block ? m - j0 : block;
        prefetchNext(x, j0, n);
        prefetchNext(v, j0, n);
        if (in.drag)
        {
            prefetchNext(r, j0, n);
            prefetchNext<scalar, 1>(D, j0, n);
        }
        locateUniform<true>(n, x + j0, v + j0, col, in.dt, k + j0, w + j0);
    }
}


// call(PerRadius, Reynolds) of the drag inputs: D_s per parcel,
// or once where the parcels share a radius; the Re term or not
#define mppic1D_dragForms(in, call)                                          \
    {                                                                        \
        const bool perRadius_ = (in).law.perRadius && !(in).oneRadius;       \
        if ((in).law.f2 && perRadius_) { call(true, true); }                 \
        else if ((in).law.f2) { call(false, true); }                         \
        else if (perRadius_) { call(true, false); }                          \
        else { call(false, false); }                                         \
    }


void provisional
(
    const simdKernels::column& col,
    const label m,
    const scalar* __restrict__ x,
    const scalar* __restrict__ v,
    const float* __restrict__ r,
    const simdKernels::dragInputs& in,
    label* __restrict__ k,
    scalar* __restrict__ w,
    scalar* __restrict__ D
)
{
    locateProvisional(col, m, x, v, r, in, k, w, D);
    if (!in.drag || m == 0)
    {
        return;
    }

    #define callProvisionalLoop(PerRadius, Re)                                \
        provisionalLoop<PerRadius, Re>(m, v, r, col, in, k, w, D)
    mppic1D_dragForms(in, callProvisionalLoop)
    #undef callProvisionalLoop
}


// D of m parcels as lawLoop forms it without the Re term and with the
// void fraction interpolated (the move's D formed again: one loop, no
// entries of the Re term), of the radii r (PerRadius) or the shared D_s
template<bool Few, bool PerRadius>
mppic1D_lane void interpolatedLawLoop
(
    const label m,
    const float* __restrict__ r,
    const label* __restrict__ k,
    const scalar* __restrict__ w,
    const label kMin,
    const label N,
    const dragLaw& law,
    scalar* __restrict__ D
)
{
    const scalar Ds0 =
        law.perRadius ? dragLaw::stokesRate(law.c, r[0]) : law.c;
    const scalar* __restrict__ f1 = law.f1;
    const label c1 = kMin + 1 < N + 1 ? kMin + 1 : N + 1;
    const label c2 = kMin + 2 < N + 1 ? kMin + 2 : N + 1;
    const scalar f10 = f1 ? f1[kMin] : 1, f11 = f1 ? f1[c1] : 1;
    const scalar f12 = f1 ? f1[c2] : 1;
    auto formed = [&](const label j, const scalar F1)
    {
        return
            lawD<PerRadius, false>
            (
                law, Ds0, r[PerRadius ? j : 0], 0, 0, F1, 0, 0, 0, 0
            );
    };
    if (!f1)
    {
        #pragma GCC ivdep
        for (label j = 0; j < m; ++j)
        {
            D[j] = formed(j, 1);
        }
    }
    else if (Few)
    {
        // Segment kMin or kMin + 1: the entries of entry<Few> by one test
        #pragma GCC ivdep
        for (label j = 0; j < m; ++j)
        {
            const bool up = k[j] != kMin;
            D[j] =
                formed
                (
                    j,
                    dragLaw::interpolated(up ? f11 : f10, up ? f12 : f11, w[j])
                );
        }
    }
    else
    {
        #pragma GCC ivdep
        for (label j = 0; j < m; ++j)
        {
            D[j] =
                formed
                (
                    j, interpolatedFactor<false>(f1, k[j], w[j], kMin, 0, 0, 0)
                );
        }
    }
}


// [35] with the D of x~ and [19], as parcelCloud::twoPassMove: the stress
// acceleration interpolated within the segment where asked, [35] coded
// with 1/(1 + dt D) and dt D/(1 + dt D) (D = 1e20 stays finite), and the
// reflection at the walls; the segments k of x~ in kMin .. kMin + 1 (Few)
// or anywhere, or all kMin (One: k not read)
template<bool Few, bool Drag, bool Interpolate, bool One>
mppic1D_lane void moveDraggedLoop
(
    const label m,
    scalar* __restrict__ x,
    scalar* __restrict__ v,
    const label* __restrict__ k,
    const scalar* __restrict__ w,
    const scalar* __restrict__ D,
    const label kMin,
    const simdKernels::column& col,
    const simdKernels::draggedMove& in
)
{
    const scalar lo = col.lo, hi = col.hi;
    const scalar dt = in.dt, me = -in.e;
    const scalar* __restrict__ acc = in.acc;
    const scalar* __restrict__ accLo = Interpolate ? in.accLo : in.acc;
    const scalar* __restrict__ accHi = Interpolate ? in.accHi : in.acc;
    const scalar* __restrict__ uGas = in.uGas;

    // The entries of segments kMin, kMin + 1 (N + 1 of them)
    const label k1 = kMin + 1 < col.N ? kMin + 1 : col.N;
    const scalar a0 = acc[kMin], a1 = acc[k1];
    const scalar l0 = accLo[kMin], l1 = accLo[k1];
    const scalar h0 = accHi[kMin], h1 = accHi[k1];
    const scalar u0 = uGas[kMin], u1 = uGas[k1];

    #pragma GCC ivdep
    for (label j = 0; j < m; ++j)
    {
        const label kj = One ? kMin : k[j];
        scalar ak = entry<Few>(acc, kj, kMin, a0, a1, a1);
        if (Interpolate)
        {
            const scalar wj = w[j];
            ak +=
                wj < 0.5
              ? (0.5 - wj)*entry<Few>(accLo, kj, kMin, l0, l1, l1)
              : (wj - 0.5)*entry<Few>(accHi, kj, kMin, h0, h1, h1);
        }
        scalar vn;
        if (Drag)
        {
            vn =
                draggedVelocity
                (
                    scalar(1), dt, D[j], v[j], ak,
                    entry<Few>(uGas, kj, kMin, u0, u1, u1)
                );
        }
        else
        {
            vn = v[j] + dt*ak;
        }
        scalar xn = advanced(x[j], vn, dt);
        reflectMoved(me, lo, hi, xn, vn);
        x[j] = xn;
        v[j] = vn;
    }
}


// The lane sums of theta^{n+1} [23] of a chunk that moveOneSegment moves,
// and the range of s at x^{n+1}
struct segmentSums
{
    scalar a[8], b[8];
    scalar sMin, sMax;
};


// A chunk whose x~ the sums found in interior segment k0, with D given and
// the stress acceleration not interpolated: [35], [19] and the reflection
// (moveDraggedLoop's operations) in one loop of lanes (lane l: parcels
// j = l mod 8), which sums theta^{n+1} on the guess that every x^{n+1}
// lies in segment k0 too (w = s - (k0 - 1)): in lanes a the weights, as
// thetaSegments (one volume), or (Volumes: volumes vol, or with Radii those
// of the radii r, radiusVolume of nK) in a and b (1 - w) vol and w vol, as
// thetaVolumes; the guess held where the range of s at x^{n+1} lies in the
// segment. The largest |v^{n+1}| too
template<bool Volumes, bool Radii = false>
mppic1D_lane void moveOneSegment
(
    const label m,
    scalar* __restrict__ x,
    scalar* __restrict__ v,
    const scalar* __restrict__ D,
    const scalar* __restrict__ vol,
    const float* __restrict__ r,
    const scalar nK,
    const label k0,
    const simdKernels::column& col,
    const simdKernels::draggedMove& in,
    scalar* __restrict__ vMax,
    segmentSums& ss
)
{
    typedef simd::lanesOf<W, 1> R;
    typedef simd::memoryOf<W, 1> M;
    auto b = [](const scalar y) { return simd::broadcastOf<W, 1>::value(y); };
    const R zero = b(0), one = b(1);
    const R lo = b(col.lo), hi = b(col.hi), xc0 = b(col.xc0), rdx = b(col.rdx);
    const R dt = b(in.dt), me = b(-in.e);
    const R ak = b(in.acc[k0]), uk = b(in.uGas[k0]);
    const R km1 = b(scalar(k0 - 1));
    R vm = zero, sMin = b(GREAT), sMax = b(-GREAT);
    const label m8 = m - m % 8;

    // The next chunk's parcels asked for from memory
    prefetchNext(D, 0, m);
    prefetchNext(x, 0, m);
    prefetchNext(v, 0, m);
    if (Radii)
    {
        prefetchNext(r, 0, m);
    }
    const R nKv = b(nK);
    for (int h = 0; h < 8; h += W)
    {
        R sa = zero, sb = zero;
        for (label j8 = 0; j8 < m8; j8 += 8)
        {
            const label j = j8 + h;
            const R xv = M::load(x + j), vv = M::load(v + j);
            R vn = draggedVelocity(one, dt, M::load(D + j), vv, ak, uk);
            R xn = advanced(xv, vn, dt);
            reflectMoved(me, lo, hi, xn, vn);
            M::store(x + j, xn);
            M::store(v + j, vn);
            vm = simd::maxLanes(vm, simd::magLanes(vn));

            // theta^{n+1} in segment k0
            const R s = uniformCoordinate(xn, xc0, rdx);
            sMin = simd::minLanes(sMin, s);
            sMax = simd::maxLanes(sMax, s);
            const R w = interiorWeight(s, km1);
            if (Volumes)
            {
                const R vl =
                    Radii
                  ? radiusVolume(nKv, simd::loadFloats<W>(r + j))
                  : M::load(vol + j);
                sa = sa + (one - w)*vl;
                sb = sb + w*vl;
            }
            else
            {
                sa = sa + w;
            }
        }
        M::store(ss.a + h, sa);
        M::store(ss.b + h, sb);
    }
    scalar vTop = simd::registerMax<W>(vm);
    scalar s0 = simd::registerMin<W>(sMin), s1 = simd::registerMax<W>(sMax);

    // The last m mod 8 parcels into lanes 0 .. m mod 8 - 1
    const scalar dts = in.dt, mes = -in.e, aks = in.acc[k0];
    const scalar uks = in.uGas[k0];
    for (label j = m8; j < m; ++j)
    {
        const label l = j - m8;
        scalar vn = draggedVelocity(scalar(1), dts, D[j], v[j], aks, uks);
        scalar xn = advanced(x[j], vn, dts);
        reflectMoved(mes, col.lo, col.hi, xn, vn);
        x[j] = xn;
        v[j] = vn;
        const scalar av = vn < 0 ? -vn : vn;
        vTop = av > vTop ? av : vTop;
        const scalar sj = uniformCoordinate(xn, col.xc0, col.rdx);
        s0 = sj < s0 ? sj : s0;
        s1 = sj > s1 ? sj : s1;
        const scalar wj = interiorWeight(sj, scalar(k0 - 1));
        if (Volumes)
        {
            const scalar vl = Radii ? radiusVolume(nK, scalar(r[j])) : vol[j];
            ss.a[l] += (1 - wj)*vl;
            ss.b[l] += wj*vl;
        }
        else
        {
            ss.a[l] += wj;
        }
    }
    vMax[0] = vTop > vMax[0] ? vTop : vMax[0];
    ss.sMin = s0;
    ss.sMax = s1;
}


void moveDragged
(
    const simdKernels::column& col,
    const label m,
    scalar* __restrict__ x,
    scalar* __restrict__ v,
    const label* __restrict__ k,
    const scalar* __restrict__ w,
    const scalar* __restrict__ D,
    const float* __restrict__ r,
    const simdKernels::draggedMove& in,
    const label kOne,
    const scalar* __restrict__ vol,
    label* __restrict__ kNew,
    scalar* __restrict__ wNew,
    label kNewRange[2],
    scalar* __restrict__ vMax,
    scalar theta[3][8],
    label& summed
)
{
    summed = 0;
    if (m == 0)
    {
        return;
    }

    // A chunk in one interior segment: moved and theta^{n+1} summed in one
    // loop of lanes, where x^{n+1} lie in that segment too
    const label N = col.N;
    if (!k && kOne >= 1 && kOne <= N - 1)
    {
        // The volumes of the radii: one where the radii are (sameRadius)
        const bool radii = in.volumeNumber > 0 && !sameRadius(m, r);
        const bool volumes = radii || (in.volumeNumber == 0 && vol);
        const scalar nK = volumeFactor(in.volumeNumber);
        segmentSums ss;
        if (radii)
        {
            moveOneSegment<true, true>
            (
                m, x, v, D, vol, r, nK, kOne, col, in, vMax, ss
            );
        }
        else if (volumes)
        {
            moveOneSegment<true>
            (
                m, x, v, D, vol, r, nK, kOne, col, in, vMax, ss
            );
        }
        else
        {
            moveOneSegment<false>
            (
                m, x, v, D, vol, r, nK, kOne, col, in, vMax, ss
            );
        }
        kNewRange[0] = uniformSegment(ss.sMin, N);
        kNewRange[1] = uniformSegment(ss.sMax, N);
        if (kNewRange[0] == kOne && kNewRange[1] == kOne)
        {
            for (label l = 0; l < 8; ++l)
            {
                theta[0][l] = ss.a[l];
                theta[1][l] = volumes ? ss.b[l] : 0;
                theta[2][l] = 0;
            }
            summed = volumes ? 2 : 1;
        }
        else
        {
            locateUniform<false>(m, x, v, col, in.dt, kNew, wNew);
            segmentRange(m, kNew, kNewRange[0], kNewRange[1]);
        }
        return;
    }
    if (in.drag && !in.law)
    {
        prefetchNext(D, 0, m);
    }
    label kMin = kOne, kMax = kOne;
    if (k)
    {
        segmentRange(m, k, kMin, kMax);
    }
    else
    {
        // The next chunk's x and v asked for, as the locate would have
        prefetchNext(x, 0, m);
        prefetchNext(v, 0, m);
    }
    const bool few = kMax - kMin <= 1;

    // D of the sums formed again, without the Re term and with the void
    // fraction interpolated (interpolatedLawLoop: the bits of lawLoop and
    // laneDragSums), from the segment and weight of x~
    scalar formed[fusedParcelKernel::maxChunk];
    if (in.drag && in.law)
    {
        const simdKernels::dragInputs& law = *in.law;
        const bool perRadius = law.law.perRadius && !law.oneRadius;
        #define callLawLoop(Few, PerRadius)                                  \
            interpolatedLawLoop<Few, PerRadius>                              \
            (m, r, k, w, kMin, col.N, law.law, formed)
        if (few && perRadius) callLawLoop(true, true);
        else if (few) callLawLoop(true, false);
        else if (perRadius) callLawLoop(false, true);
        else callLawLoop(false, false);
        #undef callLawLoop
        D = formed;
    }

    #define callMoveDraggedLoop(Few, Drag, Interp, One)                      \
        moveDraggedLoop<Few, Drag, Interp, One>                              \
        (m, x, v, k, w, D, kMin, col, in)
    #define callMoveDraggedFew(Drag, Interp)                                 \
        if (few) callMoveDraggedLoop(true, Drag, Interp, false);             \
        else callMoveDraggedLoop(false, Drag, Interp, false);

    if (!k) { callMoveDraggedLoop(true, true, false, true); }
    else if (in.drag && in.accLo) { callMoveDraggedFew(true, true) }
    else if (in.drag) { callMoveDraggedFew(true, false) }
    else if (in.accLo) { callMoveDraggedFew(false, true) }
    else { callMoveDraggedFew(false, false) }

    #undef callMoveDraggedFew
    #undef callMoveDraggedLoop

    // Segment and weight of x^{n+1}, their range, the largest speed
    locateUniform<false>(m, x, v, col, in.dt, kNew, wNew);
    segmentRange(m, kNew, kNewRange[0], kNewRange[1]);
    largestSpeed(m, v, vMax);
}


// Lanes of NT terms of the parcels of a chunk in segments kMin,
// kMin + 1 that lie in the lower segment (Upper false) or the upper one
template<bool Upper, int NT>
mppic1D_lane void segmentLaneSums
(
    const label m,
    const label* __restrict__ k,
    const label kMin,
    const scalar* const term[NT],
    scalar lanes[NT][8]
)
{
    const L zero = bc(0), k0 = bc(scalar(kMin));
    L a[NT];
    for (int i = 0; i < NT; ++i)
    {
        a[i] = zero;
    }
    label j = 0;
    for (; j + 8 <= m; j += 8)
    {
        const auto upper = simd::segmentLanes<W>(k + j) > k0;
        for (int i = 0; i < NT; ++i)
        {
            const L ti = simd::load<W>(term[i] + j);
            a[i] =
                a[i]
              + (Upper ? select(upper, ti, zero) : select(upper, zero, ti));
        }
    }
    for (int i = 0; i < NT; ++i)
    {
        simd::store(lanes[i], a[i]);
    }
    for (label l = 0; j + l < m; ++l)
    {
        if ((k[j + l] > kMin) == Upper)
        {
            for (int i = 0; i < NT; ++i)
            {
                lanes[i][l] += term[i][j + l];
            }
        }
    }
}


// The face-sum terms of dragLaw::faceTerms and theta(x~)'s [40] (1 - w)
// vol and w vol of a parcel of D, volume vol, velocity v, weight w (V: a
// scalar, or a register of them)
template<class V>
mppic1D_lane void sumTerms
(
    const V& dt,
    const V& D,
    const V& vol,
    const V& v,
    const V& w,
    V& t0,
    V& t1,
    V& t2,
    V& t3,
    V& t4
)
{
    dragLaw::faceTerms(dt, D, vol, v, t0, t1, t2);
    t3 = (scalar(1) - w)*vol;
    t4 = w*vol;
}


// The terms of the sums of stressInterpolation conservative of a parcel of
// volume vol, vol b volB and weight w (V: a scalar, or a register of
// them): vol lo, vol hi, vol b lo and vol b hi of the weights on the lower
// and upper neighbouring face (parcelForcing::faceWeights)
template<class V>
mppic1D_lane void weightTerms
(
    const scalar beta,
    const V& vol,
    const V& volB,
    const V& w,
    V& t0,
    V& t1,
    V& t2,
    V& t3
)
{
    V lo, hi;
    parcelForcing::faceWeights(beta, w, lo, hi);
    t0 = vol*lo;
    t1 = vol*hi;
    t2 = volB*lo;
    t3 = volB*hi;
}


// What the sums of a chunk in segments kMin, kMin + 1 take in registers:
// the column, the drag law, the factors of its cells (as lawLoop selects
// them), for the Re term those of f2, rho_G of the cells and u_G of the
// faces, and the constant weights of the wall segments
struct laneLaw
{
    scalar lo, hi, xc0, rdx, dt, kk0, km1;
    scalar c, Ds0, vol0;

    // volumeFactor of dragInputs::volumeNumber (the volumes of the radii)
    scalar nK;
    scalar f10, f11, f12;
    bool hasF1;
    scalar cRe, f20, f21, f22, r0, r1, r2, g0, g1;

    // beta of the weights of stressInterpolation conservative
    scalar beta;

    // The lower segment's weight fixed (segment 0: 1, N: 0) or the upper's
    // (segment N: 0)
    bool loFixed, hiFixed;
    scalar wLo, wHi;
};


// A register of parcels j .. j + Wr - 1 of a chunk in segments kMin,
// kMin + 1 (Span: both) up to D: the weight w of x~, whether it lies in
// the upper segment, v, the factor F1 and D_s, and for the Re term the
// factor F2, Re and (set by the caller) Re^(2/3)
template<int Wr>
struct laneParcels
{
    simd::lanesOf<Wr, 1> w, vv, F1, Ds, F2, Re, Re23;
    simd::masksOf<Wr, 1> upper;
};


// Re^(2/3) of the n scalars at a in place (dragLaw::twoThirdsPowerOf) in
// one vector of n: its operations, split into registers by the compiler,
// go a register after another, so that the chains of the correction and
// the Newton step of n/Wr registers overlap in the processor (a
// register's alone is a chain of about seventy cycles)
template<int n>
mppic1D_lane void twoThirdsPowers(scalar* __restrict__ a)
{
    typedef scalar V __attribute__((vector_size(n*sizeof(scalar))));
    typedef uint64_t U __attribute__((vector_size(n*sizeof(uint64_t))));
    V Re;
    std::memcpy(&Re, a, sizeof(Re));
    const V y = dragLaw::twoThirdsPowerOf<V, U>(Re);
    std::memcpy(a, &y, sizeof(y));
}


// The constants of laneLaw that laneFront takes, in registers of Wr
// lanes: formed once a loop (broadcast in the loop, the compiler formed
// them again each register)
template<int Wr>
struct laneConstants
{
    simd::lanesOf<Wr, 1> zero, one, Ds0, c, cRe, f10, f11, f12, f20, f21, f22;
    simd::lanesOf<Wr, 1> g0, g1, kk0, km1, r0, r1, r2, wHi, wLo;

    explicit laneConstants(const laneLaw& law)
    {
        auto b = [](const scalar y)
        {
            return simd::broadcastOf<Wr, 1>::value(y);
        };
        zero = b(0);
        one = b(1);
        Ds0 = b(law.Ds0);
        c = b(law.c);
        cRe = b(law.cRe);
        f10 = b(law.f10);
        f11 = b(law.f11);
        f12 = b(law.f12);
        f20 = b(law.f20);
        f21 = b(law.f21);
        f22 = b(law.f22);
        g0 = b(law.g0);
        g1 = b(law.g1);
        kk0 = b(law.kk0);
        km1 = b(law.km1);
        r0 = b(law.r0);
        r1 = b(law.r1);
        r2 = b(law.r2);
        wHi = b(law.wHi);
        wLo = b(law.wLo);
    }
};


// laneParcels of the register at j, as provisional forms them: the
// operations of locateUniform, lawLoop (Few) and lawD, in their order, from
// the coordinates S of x~ that provisionalRange kept and the constants k
// of c in registers
template<int Wr, bool Span, bool PerRadius, bool Reynolds, bool InterpEps>
mppic1D_lane laneParcels<Wr> laneFront
(
    const laneLaw& c,
    const laneConstants<Wr>& k,
    const label j,
    const scalar* __restrict__ S,
    const scalar* __restrict__ v,
    const float* __restrict__ r
)
{
    typedef simd::lanesOf<Wr, 1> R;
    auto b = [](const scalar y) { return simd::broadcastOf<Wr, 1>::value(y); };
    const R zero = k.zero, one = k.one;
    laneParcels<Wr> p;

    // The segment of x~ [24] (upper: kMin + 1) and its weight [23]
    const R vv = simd::memoryOf<Wr, 1>::load(v + j);
    p.vv = vv;
    const R s = simd::memoryOf<Wr, 1>::load(S + j);
    const auto upper = aboveSegment(s, (Span ? k.kk0 : b(GREAT)));
    p.upper = upper;
    R w = s - (Span ? select(upper, k.kk0, k.km1) : k.km1);
    if (c.loFixed)
    {
        w = select(upper, w, k.wLo);
    }
    if (Span && c.hiFixed)
    {
        w = select(upper, k.wHi, w);
    }
    p.w = w;

    // The factor of the upwind cell e = k + (v > 0) [33], or interpolated
    const auto up = vv > zero;
    const R e1lo = select(upper, k.f11, k.f10);
    const R e1hi = select(upper, k.f12, k.f11);
    if (InterpEps)
    {
        p.F1 = {dragLaw::interpolated(e1lo.a, e1hi.a, w.a)};
        if (!c.hasF1)
        {
            p.F1 = one;
        }
    }
    else
    {
        p.F1 = select(up, e1hi, e1lo);
    }

    // D_s (lawD: dragLaw::stokesRate, r^2 in single precision)
    const R rv = PerRadius || Reynolds ? simd::loadFloats<Wr>(r + j) : one;
    if (PerRadius)
    {
        p.Ds = k.c/simd::roundedToFloat(rv*rv);
    }
    else
    {
        p.Ds = k.Ds0;
    }

    // The Re term: F2 as F1, Re [31], [32] of the S-weighted rho_G of the
    // segment's cells and u_G of its face (lawD), Re^(2/3)
    if (Reynolds)
    {
        const R e2lo = select(upper, k.f21, k.f20);
        const R e2hi = select(upper, k.f22, k.f21);
        if (InterpEps)
        {
            p.F2 = {dragLaw::interpolated(e2lo.a, e2hi.a, w.a)};
        }
        else
        {
            p.F2 = select(up, e2hi, e2lo);
        }
        const R rLo = select(upper, k.r1, k.r0);
        const R rHi = select(upper, k.r2, k.r1);
        const R uG = select(upper, k.g1, k.g0);
        const R rhoG = (one - w)*rLo + w*rHi;
        p.Re = k.cRe*rhoG*simd::magLanes(uG - vv)*rv;
    }
    return p;
}


// D (kept) and the six terms t of the sums of laneParcels p at j (lawD,
// sumTerms), with Weights the four of the weights after them; the volume
// vol[j] (Volumes 0), c.vol0 (1) or that of the radius r[j] (2)
template<int Wr, bool Reynolds, int Volumes, bool Weights>
mppic1D_lane void laneBack
(
    const laneLaw& c,
    const label j,
    const laneParcels<Wr>& p,
    const scalar* __restrict__ vol,
    const float* __restrict__ r,
    scalar* __restrict__ D,
    simd::lanesOf<Wr, 1> t[simdKernels::nWeightedTerms]
)
{
    typedef simd::lanesOf<Wr, 1> R;
    auto b = [](const scalar y) { return simd::broadcastOf<Wr, 1>::value(y); };
    // dragLaw::rate with the Re term
    const R Dv = Reynolds ? p.Ds*(p.F1 + p.Re23*p.F2) : p.Ds*p.F1;
    simd::memoryOf<Wr, 1>::store(D + j, Dv);

    // The terms (sumTerms: dragLaw::faceTerms, theta(x~)'s)
    R vl;
    if (Volumes == 1)
    {
        vl = b(c.vol0);
    }
    else if (Volumes == 2)
    {
        vl = radiusVolume(b(c.nK), simd::loadFloats<Wr>(r + j));
    }
    else
    {
        vl = simd::memoryOf<Wr, 1>::load(vol + j);
    }
    t[0] = vl;
    sumTerms
    (
        b(c.dt).a, Dv.a, vl.a, p.vv.a, p.w.a, t[1].a, t[2].a, t[3].a,
        t[4].a, t[5].a
    );
    if (Weights)
    {
        weightTerms(c.beta, vl.a, t[1].a, p.w.a, t[6].a, t[7].a, t[8].a, t[9].a);
    }
}


// The NT terms t of a register added to the lanes of the lower segment
// (a0) and the upper one (a1), as segmentLaneSums adds them
template<int Wr, bool Span, int NT>
mppic1D_lane void addLaneTerms
(
    const simd::lanesOf<Wr, 1> t[],
    const simd::masksOf<Wr, 1>& upper,
    simd::lanesOf<Wr, 1> a0[NT],
    simd::lanesOf<Wr, 1> a1[NT]
)
{
    const simd::lanesOf<Wr, 1> zero = simd::broadcastOf<Wr, 1>::value(0);
    for (int i = 0; i < NT; ++i)
    {
        if (Span)
        {
            a0[i] = a0[i] + select(upper, zero, t[i]);
            a1[i] = a1[i] + select(upper, t[i], zero);
        }
        else
        {
            a0[i] = a0[i] + t[i];
        }
    }
}


// The sums of a chunk whose x~ lie in segments kMin, kMin + 1 (Span: both)
// in registers: per segment lanes of vol and the five terms of dragSums
// (with Weights nine) (lane l: parcels j = l mod 8), D kept. Eight lanes
// in passes of one register each (the twelve sums of a register, the
// constants and the work of a parcel fit the registers of every path;
// with Weights twenty, beyond the sixteen of avx2 and sse2); the last
// m mod 8 parcels in lanes 0 .. m mod 8 - 1, one a time. With the Re term
// Re^(2/3) of the registers first, in two loops of their own (Re, then
// Re^(2/3) in vectors of several registers, twoThirdsPowers): the
// correction and the Newton step are a long chain, which a loop of little
// else overlaps best
template
<
    bool Span, bool PerRadius, bool Reynolds, bool InterpEps, int Volumes,
    bool Weights
>
mppic1D_lane void laneSumsLoop
(
    const laneLaw& c,
    const label m,
    const scalar* __restrict__ S,
    const scalar* __restrict__ x,
    const scalar* __restrict__ v,
    const float* __restrict__ r,
    const scalar* __restrict__ vol,
    scalar* __restrict__ D,
    scalar lanes[2][simdKernels::nWeightedTerms][8]
)
{
    typedef simd::lanesOf<W, 1> R;
    constexpr int NT =
        Weights ? simdKernels::nWeightedTerms : simdKernels::nTerms;
    const label m8 = m - m % 8;

    // With the Re term the loop of Re keeps the front's w, F1, F2, D_s
    // and the segment (1: upper) of each parcel for the loop of the sums
    constexpr label nRe = Reynolds ? fusedParcelKernel::maxChunk : 1;
    const laneConstants<W> kW(c);
    scalar Re23[nRe], wK[nRe], F1K[nRe], F2K[nRe], DsK[nRe], upK[nRe];
    auto front = [&](const label j) __attribute__((always_inline))
    {
        if (!Reynolds)
        {
            return
                laneFront<W, Span, PerRadius, Reynolds, InterpEps>
                (
                    c, kW, j, S, v, r
                );
        }
        typedef simd::memoryOf<W, 1> M;
        laneParcels<W> p;
        p.vv = M::load(v + j);
        p.w = M::load(wK + j);
        p.F1 = M::load(F1K + j);
        p.F2 = M::load(F2K + j);
        p.Ds =
            PerRadius ? M::load(DsK + j) : simd::broadcastOf<W, 1>::value(c.Ds0);
        p.Re23 = M::load(Re23 + j);
        if (Span)
        {
            p.upper = M::load(upK + j) > simd::broadcastOf<W, 1>::value(0);
        }
        return p;
    };
    if (Reynolds)
    {
        typedef simd::lanesOf<W, 1> R;
        typedef simd::memoryOf<W, 1> M;
        const R zero = simd::broadcastOf<W, 1>::value(0);
        const R one = simd::broadcastOf<W, 1>::value(1);
        for (label j = 0; j < m8; j += W)
        {
            const laneParcels<W> p =
                laneFront<W, Span, PerRadius, Reynolds, InterpEps>
                (
                    c, kW, j, S, v, r
                );
            M::store(Re23 + j, p.Re);
            M::store(wK + j, p.w);
            M::store(F1K + j, p.F1);
            M::store(F2K + j, p.F2);
            if (PerRadius)
            {
                M::store(DsK + j, p.Ds);
            }
            if (Span)
            {
                M::store(upK + j, select(p.upper, one, zero));
            }
        }
        constexpr int n = 64;
        label j = 0;
        for (; j + n <= m8; j += n)
        {
            twoThirdsPowers<n>(Re23 + j);
        }
        for (; j < m8; j += 8)
        {
            twoThirdsPowers<8>(Re23 + j);
        }
    }
    for (int h = 0; h < 8; h += W)
    {
        const R zero = simd::broadcastOf<W, 1>::value(0);
        R a0[NT], a1[NT];
        for (int i = 0; i < NT; ++i)
        {
            a0[i] = zero;
            a1[i] = zero;
        }

        // In two stages a register: the front of the next register issued
        // before the back (D, the terms) of this one, so that their chains
        // of dependent operations (the division) overlap in the processor
        if (m8 == 0)
        {
            break;
        }
        laneParcels<W> p = front(h);
        for (label j8 = 0; j8 < m8; j8 += 8)
        {
            if (h == 0)
            {
                // The next chunk's parcels asked for from memory (D for
                // writing), a cache line of each a step
                const label n = j8 + fusedParcelKernel::maxChunk;
                __builtin_prefetch(x + n);
                __builtin_prefetch(v + n);
                __builtin_prefetch(D + n, 1);
                if ((PerRadius || Reynolds) && j8 % 16 == 0)
                {
                    __builtin_prefetch(r + n);
                }
            }
            const laneParcels<W> pNext =
                j8 + 8 < m8 ? front(j8 + 8 + h) : p;
            R t[simdKernels::nWeightedTerms];
            laneBack<W, Reynolds, Volumes, Weights>
            (
                c, j8 + h, p, vol, r, D, t
            );
            addLaneTerms<W, Span, NT>(t, p.upper, a0, a1);
            p = pNext;
        }
        for (int i = 0; i < NT; ++i)
        {
            simd::memoryOf<W, 1>::store(lanes[0][i] + h, a0[i]);
            simd::memoryOf<W, 1>::store(lanes[1][i] + h, a1[i]);
        }
    }
    if (m8 == 0)
    {
        for (int i = 0; i < NT; ++i)
        {
            for (int l = 0; l < 8; ++l)
            {
                lanes[0][i][l] = 0;
                lanes[1][i][l] = 0;
            }
        }
    }
    for (label j = m8; j < m; ++j)
    {
        typedef simd::lanesOf<1, 1> S1;
        const laneConstants<1> k1(c);
        S1 a0[NT], a1[NT];
        for (int i = 0; i < NT; ++i)
        {
            a0[i].a = lanes[0][i][j - m8];
            a1[i].a = lanes[1][i][j - m8];
        }
        laneParcels<1> p =
            laneFront<1, Span, PerRadius, Reynolds, InterpEps>
            (
                c, k1, j, S, v, r
            );
        if (Reynolds)
        {
            p.Re23.a = dragLaw::twoThirdsPower(p.Re.a);
        }
        S1 t[simdKernels::nWeightedTerms];
        laneBack<1, Reynolds, Volumes, Weights>(c, j, p, vol, r, D, t);
        addLaneTerms<1, Span, NT>(t, p.upper, a0, a1);
        for (int i = 0; i < NT; ++i)
        {
            lanes[0][i][j - m8] = a0[i].a;
            lanes[1][i][j - m8] = a1[i].a;
        }
    }
}


// The range kMin .. kMax of the segments of the x~ of m parcels, from the
// range of their coordinates s (uniformSegment is monotonic in s); S
// (Keep): the s of each
template<bool Keep>
mppic1D_lane void provisionalRange
(
    const simdKernels::column& col,
    const label m,
    const scalar* __restrict__ x,
    const scalar* __restrict__ v,
    const scalar dt,
    label& kMin,
    label& kMax,
    scalar* __restrict__ S
)
{
    typedef simd::lanesOf<W, 1> R;
    auto b = [](const scalar y) { return simd::broadcastOf<W, 1>::value(y); };
    const R lo = b(col.lo), hi = b(col.hi), xc0 = b(col.xc0), rdx = b(col.rdx);
    const R dtL = b(dt);
    R sMin = b(GREAT), sMax = b(-GREAT);
    label j = 0;
    for (; j + W <= m; j += W)
    {
        const R xv = simd::memoryOf<W, 1>::load(x + j);
        const R vv = simd::memoryOf<W, 1>::load(v + j);
        const R s =
            uniformCoordinate(reflected(advanced(xv, vv, dtL), lo, hi), xc0, rdx);
        if (Keep)
        {
            simd::memoryOf<W, 1>::store(S + j, s);
        }
        sMin = simd::minLanes(sMin, s);
        sMax = simd::maxLanes(sMax, s);
    }
    scalar s0 = simd::registerMin<W>(sMin), s1 = simd::registerMax<W>(sMax);
    for (; j < m; ++j)
    {
        const scalar s =
            uniformCoordinate
            (
                reflected(advanced(x[j], v[j], dt), col.lo, col.hi), col.xc0,
                col.rdx
            );
        if (Keep)
        {
            S[j] = s;
        }
        s0 = s < s0 ? s : s0;
        s1 = s > s1 ? s : s1;
    }
    kMin = uniformSegment(s0, col.N);
    kMax = uniformSegment(s1, col.N);
}


// The sums of a chunk in segments kMin, kMin + 1 in registers
// (laneSumsLoop)
void laneDragSums
(
    const simdKernels::column& col,
    const label m,
    const scalar* __restrict__ S,
    const scalar* __restrict__ x,
    const scalar* __restrict__ v,
    const float* __restrict__ r,
    const scalar* __restrict__ vol,
    const bool oneVolume,
    const simdKernels::dragInputs& in,
    const simdKernels::weightInputs& weights,
    const label kMin,
    const label kMax,
    scalar* __restrict__ D,
    scalar lanes[2][simdKernels::nWeightedTerms][8]
)
{
    const dragLaw& law = in.law;
    const label N = col.N;
    laneLaw c;
    c.lo = col.lo;
    c.hi = col.hi;
    c.xc0 = col.xc0;
    c.rdx = col.rdx;
    c.dt = in.dt;
    c.kk0 = scalar(kMin);
    c.km1 = scalar(kMin - 1);
    c.c = law.c;
    c.Ds0 = law.perRadius ? dragLaw::stokesRate(law.c, r[0]) : law.c;
    c.vol0 = oneVolume ? vol[0] : 0;
    c.nK = volumeFactor(in.volumeNumber);

    // The factors of cells kMin .. kMin + 2 (padded: N + 2 of them), 1
    // without f1, as lawLoop selects them
    const scalar* f1 = law.f1;
    const label c1 = kMin + 1 < N + 1 ? kMin + 1 : N + 1;
    const label c2 = kMin + 2 < N + 1 ? kMin + 2 : N + 1;
    c.hasF1 = f1;
    c.f10 = f1 ? f1[kMin] : 1;
    c.f11 = f1 ? f1[c1] : 1;
    c.f12 = f1 ? f1[c2] : 1;

    // The Re term's entries of cells kMin .. kMin + 2 and faces kMin,
    // kMin + 1 (N + 1 of them), as lawLoop selects them
    const scalar* f2 = law.f2;
    const label u1 = kMin + 1 < N ? kMin + 1 : N;
    c.cRe = law.cRe;
    c.f20 = f2 ? f2[kMin] : 0;
    c.f21 = f2 ? f2[c1] : 0;
    c.f22 = f2 ? f2[c2] : 0;
    c.r0 = f2 ? in.rhoG[kMin] : 0;
    c.r1 = f2 ? in.rhoG[c1] : 0;
    c.r2 = f2 ? in.rhoG[c2] : 0;
    c.g0 = f2 ? in.uFace[kMin] : 0;
    c.g1 = f2 ? in.uFace[u1] : 0;
    c.loFixed = kMin == 0 || kMin == N;
    c.wLo = kMin == 0 ? 1 : 0;
    c.hiFixed = kMin + 1 == N;
    c.wHi = 0;
    c.beta = weights.beta;

    const bool span = kMax > kMin;
    #define callLaneSumsWeights(Span, PerRadius, Re, Interp, Volumes)        \
        if (weights.sum)                                                     \
        {                                                                    \
            laneSumsLoop<Span, PerRadius, Re, Interp, Volumes, true>         \
            (c, m, S, x, v, r, vol, D, lanes);                               \
        }                                                                    \
        else                                                                 \
        {                                                                    \
            laneSumsLoop<Span, PerRadius, Re, Interp, Volumes, false>        \
            (c, m, S, x, v, r, vol, D, lanes);                               \
        }
    #define callLaneSums(Span, PerRadius, Re, Interp)                        \
        if (oneVolume)                                                       \
        {                                                                    \
            callLaneSumsWeights(Span, PerRadius, Re, Interp, 1)              \
        }                                                                    \
        else if (PerRadius && in.volumeNumber > 0)                           \
        {                                                                    \
            callLaneSumsWeights                                              \
            (                                                                \
                Span, PerRadius, Re, Interp, (PerRadius ? 2 : 0)             \
            )                                                                \
        }                                                                    \
        else                                                                 \
        {                                                                    \
            callLaneSumsWeights(Span, PerRadius, Re, Interp, 0)              \
        }
    #define callLaneSumsSpan(PerRadius, Re)                                  \
        if (span && in.interpolateEps)                                       \
        {                                                                    \
            callLaneSums(true, PerRadius, Re, true)                          \
        }                                                                    \
        else if (span)                                                       \
        {                                                                    \
            callLaneSums(true, PerRadius, Re, false)                         \
        }                                                                    \
        else if (in.interpolateEps)                                          \
        {                                                                    \
            callLaneSums(false, PerRadius, Re, true)                         \
        }                                                                    \
        else                                                                 \
        {                                                                    \
            callLaneSums(false, PerRadius, Re, false)                        \
        }
    mppic1D_dragForms(in, callLaneSumsSpan)
    #undef callLaneSumsSpan
    #undef callLaneSums
    #undef callLaneSumsWeights
}


// parcelArrays::volumes: volumeOf each parcel (a loop of this path's
// registers; nParticle per parcel or one)
void volumes
(
    const label m,
    const scalar* __restrict__ nP,
    const scalar n0,
    const float* __restrict__ r,
    scalar* __restrict__ vol
)
{
    if (nP)
    {
        #pragma GCC ivdep
        for (label j = 0; j < m; ++j)
        {
            vol[j] = parcelArrays::volumeOf(nP[j], r[j]);
        }
    }
    else
    {
        #pragma GCC ivdep
        for (label j = 0; j < m; ++j)
        {
            vol[j] = parcelArrays::volumeOf(n0, r[j]);
        }
    }
}


// The sums of the drag per parcel (parcelCloud::draggedSums): without the
// Re term, for a chunk whose x~ lie in segments kMin, kMin + 1 (nearly
// every chunk of sorted parcels) D of the drag law and the sums in
// registers (laneDragSums; with dragInputs::volumeNumber and D_s per parcel
// the volumes of the radii formed there, where r is read for D_s);
// otherwise x~ located (locateProvisional), D as provisional forms it and
// the terms of the sums per parcel (sumTerms: the face sums [A1]-[A6],
// theta(x~)'s [40]; the volumes of the radii first formed into vol), for a
// chunk in segments kMin, kMin + 1 per segment lanes of vol, of the
// terms, one segment a loop
void dragSums
(
    const simdKernels::column& col,
    const label m,
    const scalar* __restrict__ x,
    const scalar* __restrict__ v,
    const float* __restrict__ r,
    scalar* __restrict__ vol,
    const bool oneVolume,
    const simdKernels::dragInputs& in,
    const simdKernels::weightInputs& weights,
    label* __restrict__ k,
    scalar* __restrict__ w,
    scalar* __restrict__ D,
    label& kMin,
    label& kMax,
    scalar t[simdKernels::nWeightedTerms - 1][fusedParcelKernel::maxChunk],
    scalar lanes[2][simdKernels::nWeightedTerms][8]
)
{
    // Drag and x~ in two neighbouring segments (nearly every chunk of
    // sorted parcels): the sums in registers
    const bool perRadius = in.law.perRadius && !in.oneRadius;
    if (in.drag)
    {
        scalar S[fusedParcelKernel::maxChunk];
        provisionalRange<true>(col, m, x, v, in.dt, kMin, kMax, S);
        if (kMax - kMin <= 1 && (perRadius || in.volumeNumber == 0))
        {
            laneDragSums
            (
                col, m, S, x, v, r, vol, oneVolume, in, weights, kMin, kMax,
                D, lanes
            );
            return;
        }
    }

    if (in.volumeNumber > 0)
    {
        volumes(m, nullptr, in.volumeNumber, r, vol);
    }
    locateProvisional(col, m, x, v, r, in, k, w, D);
    segmentRange(m, k, kMin, kMax);
    const bool few = kMax - kMin <= 1;
    scalar* __restrict__ t0 = t[0];
    scalar* __restrict__ t1 = t[1];
    scalar* __restrict__ t2 = t[2];
    scalar* __restrict__ t3 = t[3];
    scalar* __restrict__ t4 = t[4];
    if (in.drag)
    {
        #define callProvisionalLoop(PerRadius, Re)                            \
            provisionalLoop<PerRadius, Re>(m, v, r, col, in, k, w, D)
        mppic1D_dragForms(in, callProvisionalLoop)
        #undef callProvisionalLoop
    }
    else
    {
        for (label j = 0; j < m; ++j)
        {
            D[j] = 0;
        }
    }
    #pragma GCC ivdep
    for (label j = 0; j < m; ++j)
    {
        sumTerms
        (
            in.dt, D[j], vol[j], v[j], w[j], t0[j], t1[j], t2[j], t3[j], t4[j]
        );
    }
    scalar* __restrict__ t5 = t[5];
    scalar* __restrict__ t6 = t[6];
    scalar* __restrict__ t7 = t[7];
    scalar* __restrict__ t8 = t[8];
    if (weights.sum)
    {
        const scalar beta = weights.beta;
        #pragma GCC ivdep
        for (label j = 0; j < m; ++j)
        {
            weightTerms(beta, vol[j], t0[j], w[j], t5[j], t6[j], t7[j], t8[j]);
        }
    }
    if (!few)
    {
        return;
    }

    // The lanes of the terms, six a loop (the registers of the sums of
    // a segment)
    const scalar* term[simdKernels::nWeightedTerms] =
        {vol, t0, t1, t2, t3, t4, t5, t6, t7, t8};
    constexpr label nT = simdKernels::nTerms;
    for (label h = 0; h <= kMax - kMin; ++h)
    {
        scalar (*segLanes)[8] = lanes[h];
        if (h == 0)
        {
            segmentLaneSums<false, nT>(m, k, kMin, term, segLanes);
        }
        else
        {
            segmentLaneSums<true, nT>(m, k, kMin, term, segLanes);
        }
        if (weights.sum && h == 0)
        {
            segmentLaneSums<false, 4>(m, k, kMin, term + nT, segLanes + nT);
        }
        else if (weights.sum)
        {
            segmentLaneSums<true, 4>(m, k, kMin, term + nT, segLanes + nT);
        }
    }
}


// thetaRunSum: lanes of a chunk in segments kMin, kMin + 1 (one volume)
void thetaSegments
(
    const label m,
    const label* __restrict__ k,
    const scalar* __restrict__ w,
    const label kMin,
    scalar lanes[3][8]
)
{
    const L zero = bc(0), one = bc(1), k0 = bc(scalar(kMin));
    L wLo = zero, wHi = zero, nHi = zero;
    label j = 0;
    for (; j + 8 <= m; j += 8)
    {
        const L wl = simd::load<W>(w + j);
        const auto upper = simd::segmentLanes<W>(k + j) > k0;
        wLo = wLo + select(upper, zero, wl);
        wHi = wHi + select(upper, wl, zero);
        nHi = nHi + select(upper, one, zero);
    }
    simd::store(lanes[0], wLo);
    simd::store(lanes[1], wHi);
    simd::store(lanes[2], nHi);
    for (label l = 0; j + l < m; ++l)
    {
        const bool upper = k[j + l] > kMin;
        lanes[0][l] += upper ? 0 : w[j + l];
        lanes[1][l] += upper ? w[j + l] : 0;
        lanes[2][l] += upper ? 1 : 0;
    }
}


// thetaRunSum: lanes of a chunk in one segment (volumes that differ)
void thetaVolumes
(
    const label m,
    const scalar* __restrict__ w,
    const scalar* __restrict__ vol,
    scalar lanes[2][8]
)
{
    const L one = bc(1);
    L lo = bc(0), hi = lo;
    label j = 0;
    for (; j + 8 <= m; j += 8)
    {
        const L wl = simd::load<W>(w + j), vl = simd::load<W>(vol + j);
        lo = lo + (one - wl)*vl;
        hi = hi + wl*vl;
    }
    simd::store(lanes[0], lo);
    simd::store(lanes[1], hi);
    for (label l = 0; j + l < m; ++l)
    {
        lanes[0][l] += (1 - w[j + l])*vol[j + l];
        lanes[1][l] += w[j + l]*vol[j + l];
    }
}


// faceRunSum: lanes of a chunk of one volume in segments kMin, kMin + 1
void faceSegments
(
    const label m,
    const label* __restrict__ k,
    const scalar* __restrict__ v,
    const label kMin,
    scalar lanes[2][4][8]
)
{
    const L zero = bc(0), one = bc(1), k0 = bc(scalar(kMin));
    L a[2][4] = {{zero, zero, zero, zero}, {zero, zero, zero, zero}};
    label j = 0;
    for (; j + 8 <= m; j += 8)
    {
        const L ul = simd::load<W>(v + j);
        const auto upper = simd::segmentLanes<W>(k + j) > k0;
        const auto up = ul > zero;
        const L n = select(up, one, zero);
        const L vu = select(up, ul, zero);
        const L vd = select(up, zero, ul);
        a[0][0] = a[0][0] + select(upper, zero, n);
        a[0][1] = a[0][1] + select(upper, zero, vu);
        a[0][2] = a[0][2] + select(upper, zero, vd);
        a[1][0] = a[1][0] + select(upper, n, zero);
        a[1][1] = a[1][1] + select(upper, vu, zero);
        a[1][2] = a[1][2] + select(upper, vd, zero);
        a[1][3] = a[1][3] + select(upper, one, zero);
    }
    for (int r = 0; r < 2; ++r)
    {
        for (int i = 0; i < 4; ++i)
        {
            simd::store(lanes[r][i], a[r][i]);
        }
    }
    for (label l = 0; j + l < m; ++l)
    {
        const label r = k[j + l] > kMin;
        const bool up = v[j + l] > 0;
        lanes[r][0][l] += up ? 1 : 0;
        lanes[r][1][l] += up ? v[j + l] : 0;
        lanes[r][2][l] += up ? 0 : v[j + l];
        lanes[1][3][l] += r;
    }
}


// faceRunSum: lanes of a chunk in one segment (volumes that differ)
void faceVolumes
(
    const label m,
    const scalar* __restrict__ vol,
    const scalar* __restrict__ v,
    scalar lanes[4][8]
)
{
    const L zero = bc(0);
    L a[4] = {zero, zero, zero, zero};
    label j = 0;
    for (; j + 8 <= m; j += 8)
    {
        const L vl = simd::load<W>(vol + j), ul = simd::load<W>(v + j);
        const L vv = vl*ul;
        const auto up = ul > zero;
        a[0] = a[0] + select(up, vl, zero);
        a[1] = a[1] + select(up, zero, vl);
        a[2] = a[2] + select(up, vv, zero);
        a[3] = a[3] + select(up, zero, vv);
    }
    for (int i = 0; i < 4; ++i)
    {
        simd::store(lanes[i], a[i]);
    }
    for (label l = 0; j + l < m; ++l)
    {
        const scalar vl = vol[j + l];
        const scalar vv = vl*v[j + l];
        const bool up = v[j + l] > 0;
        lanes[0][l] += up ? vl : 0;
        lanes[1][l] += up ? 0 : vl;
        lanes[2][l] += up ? vv : 0;
        lanes[3][l] += up ? 0 : vv;
    }
}


// provisionalRange of m > 0 parcels, for the weight pass's check of a
// chunk (parcelCloud::kernelSums): the segments the sums would give them
void segmentRange
(
    const simdKernels::column& col,
    const label m,
    const scalar* __restrict__ x,
    const scalar* __restrict__ v,
    const scalar dt,
    label& kMin,
    label& kMax
)
{
    provisionalRange<false>(col, m, x, v, dt, kMin, kMax, nullptr);
}


// mppicColumn::sorted: sort keys chunk by chunk in loops without branches
// (vectorised)
label descents
(
    const label n,
    const scalar* __restrict__ x,
    const speciesIndex* __restrict__ id,
    const label N,
    const label nS,
    const scalar xc0,
    const scalar rdx
)
{
    const label chunk = fusedParcelKernel::maxChunk;
    label key[chunk + 1];
    label count = 0;
    key[0] = 0;
    for (label p0 = 0; p0 < n; p0 += chunk)
    {
        const label m = n - p0 < chunk ? n - p0 : chunk;
        for (label j = 0; j < m; ++j)
        {
            key[j + 1] =
                uniformSegment(uniformCoordinate(x[p0 + j], xc0, rdx), N)*nS
              + (nS > 1 ? id[p0 + j] : 0);
        }
        for (label j = 0; j < m; ++j)
        {
            count += key[j + 1] < key[j];
        }
        key[0] = key[m];
    }
    return count;
}

} // End anonymous namespace


const Foam::mppic1D::simdKernels Foam::mppic1D::mppic1D_simdTable
{
    mppic1D_simdName, mppic1D_simdWidth, moveUniform, moveInLanes,
    thetaSegments, thetaVolumes, faceSegments, faceVolumes, provisional,
    moveDragged, dragSums, segmentRange, volumes, descents
};


// ************************************************************************* //
