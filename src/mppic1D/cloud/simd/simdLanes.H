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
    Eight lanes of scalars, lanes<W>: eight parcels of a chunk at once, held
    as 8/W registers of W scalars (GCC vector types; W = 1: plain scalars).
    W follows the instruction set of the translation unit that uses them
    (simdKernels.H): 8 for AVX-512, 4 for AVX2, 2 for SSE2 and NEON, 1 for
    the scalar path. Lane l always holds parcel j = l mod 8 of a chunk, so
    sums kept in lanes and added by laneTotal give the same bits on every
    path.

    The operations are the elementwise IEEE ones (add, subtract, multiply,
    compare, select), exact whatever W; nothing here reorders a sum.
    Every function is always inlined, so that it takes the instruction
    set of the function it is inlined into and no vector crosses a call
    (lanes cross calls as scalar[8]).

\*---------------------------------------------------------------------------*/

#ifndef mppic1D_simdLanes_H
#define mppic1D_simdLanes_H

#include "scalar.H"
#include "label.H"
#include <cstdint>
#include <cstring>
#if defined(__x86_64__)
#include <immintrin.h>
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#define mppic1D_lane __attribute__((always_inline)) inline

namespace Foam
{
namespace mppic1D
{
namespace simd
{

//- W scalars in one register, W labels, and a mask of W lanes
template<int W>
struct registerOf
{
    typedef scalar value __attribute__((vector_size(W*sizeof(scalar))));
    typedef int64_t bits __attribute__((vector_size(W*sizeof(int64_t))));
    typedef label labels __attribute__((vector_size(W*sizeof(label))));
    typedef bits mask;

    //- The register's scalars and labels at any address of a scalar
    //  (unaligned loads and stores without a copy through memory)
    typedef scalar valueAt
        __attribute__((vector_size(W*sizeof(scalar)), aligned(sizeof(scalar))));
    typedef label labelsAt
        __attribute__((vector_size(W*sizeof(label)), aligned(sizeof(label))));
};

template<>
struct registerOf<1>
{
    typedef scalar value;
    typedef int64_t bits;
    typedef label labels;
    typedef bool mask;
    typedef scalar valueAt;
    typedef label labelsAt;
};


//- P registers of W lanes (P W = 8 in use): two halves of P/2, down to one
//  register, so that every lane lives in a register and no loop indexes one
template<int W, int P>
struct lanesOf
{
    lanesOf<W, P/2> a, b;
};

template<int W>
struct lanesOf<W, 1>
{
    typename registerOf<W>::value a;
};

template<int W, int P>
struct masksOf
{
    masksOf<W, P/2> a, b;
};

template<int W>
struct masksOf<W, 1>
{
    typename registerOf<W>::mask a;
};


//- Eight lanes as 8/W registers of W, and their masks
template<int W>
using lanes = lanesOf<W, 8/W>;

template<int W>
using masks = masksOf<W, 8/W>;


// Elementwise operations and comparisons, halves first: Result is lanesOf
// (arithmetic) or masksOf (comparisons)
#define mppic1D_laneBinary(op, Result)                                        \
    template<int W, int P>                                                    \
    mppic1D_lane Result<W, P> operator op                                     \
    (const lanesOf<W, P>& x, const lanesOf<W, P>& y)                          \
    {                                                                         \
        return {x.a op y.a, x.b op y.b};                                      \
    }                                                                         \
    template<int W>                                                           \
    mppic1D_lane Result<W, 1> operator op                                     \
    (const lanesOf<W, 1>& x, const lanesOf<W, 1>& y)                          \
    {                                                                         \
        return {x.a op y.a};                                                  \
    }

mppic1D_laneBinary(+, lanesOf)
mppic1D_laneBinary(-, lanesOf)
mppic1D_laneBinary(*, lanesOf)
mppic1D_laneBinary(/, lanesOf)
mppic1D_laneBinary(<, masksOf)
mppic1D_laneBinary(>, masksOf)
mppic1D_laneBinary(>=, masksOf)
#undef mppic1D_laneBinary


//- c ? x : y, lane by lane
template<int W, int P>
mppic1D_lane lanesOf<W, P> select
(
    const masksOf<W, P>& c,
    const lanesOf<W, P>& x,
    const lanesOf<W, P>& y
)
{
    return {select(c.a, x.a, y.a), select(c.b, x.b, y.b)};
}

template<int W>
mppic1D_lane lanesOf<W, 1> select
(
    const masksOf<W, 1>& c,
    const lanesOf<W, 1>& x,
    const lanesOf<W, 1>& y
)
{
    return {c.a ? x.a : y.a};
}


//- x in every lane
template<int W, int P>
struct broadcastOf
{
    mppic1D_lane static lanesOf<W, P> value(const scalar x)
    {
        return {broadcastOf<W, P/2>::value(x), broadcastOf<W, P/2>::value(x)};
    }
};

template<int W>
struct broadcastOf<W, 1>
{
    mppic1D_lane static lanesOf<W, 1> value(const scalar x)
    {
        return {typename registerOf<W>::value{} + x};
    }
};

template<int W>
mppic1D_lane lanes<W> broadcast(const scalar x)
{
    return broadcastOf<W, 8/W>::value(x);
}


//- x in lane 0, +0 in the others
template<int W, int P>
struct firstLaneOf
{
    mppic1D_lane static lanesOf<W, P> value(const scalar x)
    {
        return {firstLaneOf<W, P/2>::value(x), broadcastOf<W, P/2>::value(0)};
    }
};

template<int W>
struct firstLaneOf<W, 1>
{
    mppic1D_lane static lanesOf<W, 1> value(const scalar x)
    {
        typename registerOf<W>::value r{};
        r[0] = x;
        return {r};
    }
};

template<>
struct firstLaneOf<1, 1>
{
    mppic1D_lane static lanesOf<1, 1> value(const scalar x)
    {
        return {x};
    }
};

template<int W>
mppic1D_lane lanes<W> firstLane(const scalar x)
{
    return firstLaneOf<W, 8/W>::value(x);
}


//- Lanes from and to memory (lane l at p[l]), register by register
template<int W, int P>
struct memoryOf
{
    mppic1D_lane static lanesOf<W, P> load(const scalar* __restrict__ p)
    {
        return {memoryOf<W, P/2>::load(p), memoryOf<W, P/2>::load(p + P/2*W)};
    }

    mppic1D_lane static void store
    (
        scalar* __restrict__ p,
        const lanesOf<W, P>& x
    )
    {
        memoryOf<W, P/2>::store(p, x.a);
        memoryOf<W, P/2>::store(p + P/2*W, x.b);
    }
};

template<int W>
struct memoryOf<W, 1>
{
    mppic1D_lane static lanesOf<W, 1> load(const scalar* __restrict__ p)
    {
        return {*reinterpret_cast<const typename registerOf<W>::valueAt*>(p)};
    }

    mppic1D_lane static void store
    (
        scalar* __restrict__ p,
        const lanesOf<W, 1>& x
    )
    {
        *reinterpret_cast<typename registerOf<W>::valueAt*>(p) = x.a;
    }
};

template<int W>
mppic1D_lane lanes<W> load(const scalar* __restrict__ p)
{
    return memoryOf<W, 8/W>::load(p);
}

template<int W, int P>
mppic1D_lane void store(scalar* __restrict__ p, const lanesOf<W, P>& x)
{
    memoryOf<W, P>::store(p, x);
}


//- W radii (floats) from memory as scalars (exact)
template<int W>
mppic1D_lane lanesOf<W, 1> loadFloats(const float* __restrict__ p)
{
    typedef float floats
        __attribute__((vector_size(W*sizeof(float)), aligned(sizeof(float))));
    return
    {
        __builtin_convertvector
        (
            *reinterpret_cast<const floats*>(p),
            typename registerOf<W>::value
        )
    };
}

template<>
mppic1D_lane lanesOf<1, 1> loadFloats<1>(const float* __restrict__ p)
{
    return {scalar(p[0])};
}


//- x rounded to single precision (as scalars): of the exact product of
//  two floats, the float product
template<int W>
mppic1D_lane lanesOf<W, 1> roundedToFloat(const lanesOf<W, 1>& x)
{
    typedef float floats __attribute__((vector_size(W*sizeof(float))));
    return
    {
        __builtin_convertvector
        (
            __builtin_convertvector(x.a, floats),
            typename registerOf<W>::value
        )
    };
}

template<>
mppic1D_lane lanesOf<1, 1> roundedToFloat<1>(const lanesOf<1, 1>& x)
{
    return {scalar(float(x.a))};
}


#if defined(__x86_64__)
// Four and eight floats to scalars on avx2 and avx512 (the only paths of
// registers of four and eight scalars) in one instruction, vcvtps2pd:
// GCC 12 lowers __builtin_convertvector of these floats into the two
// halves' and their insertion, four or five instructions on the chain of
// D_s = c/r^2 (the same bits: the widening is exact). The masked forms
// of all lanes on avx512: GCC 12's unmasked ones warn of their undefined
// source
#define mppic1D_laneTarget(isa) \
    __attribute__((always_inline, target(isa))) inline

template<>
mppic1D_laneTarget("avx2") lanesOf<4, 1> loadFloats<4>
(
    const float* __restrict__ p
)
{
    return {_mm256_cvtps_pd(_mm_loadu_ps(p))};
}

template<>
mppic1D_laneTarget("avx2") lanesOf<4, 1> roundedToFloat<4>
(
    const lanesOf<4, 1>& x
)
{
    return {_mm256_cvtps_pd(_mm256_cvtpd_ps(x.a))};
}

template<>
mppic1D_laneTarget("avx512f") lanesOf<8, 1> loadFloats<8>
(
    const float* __restrict__ p
)
{
    return {_mm512_maskz_cvtps_pd(0xFF, _mm256_loadu_ps(p))};
}

template<>
mppic1D_laneTarget("avx512f") lanesOf<8, 1> roundedToFloat<8>
(
    const lanesOf<8, 1>& x
)
{
    return
    {
        _mm512_maskz_cvtps_pd
        (
            0xFF, _mm512_mask_cvtpd_ps(_mm256_setzero_ps(), 0xFF, x.a)
        )
    };
}

#undef mppic1D_laneTarget
#endif


//- Eight labels (segments) as scalars
template<int W, int P>
struct labelsOf
{
    mppic1D_lane static lanesOf<W, P> value(const label* __restrict__ k)
    {
        return {labelsOf<W, P/2>::value(k), labelsOf<W, P/2>::value(k + P/2*W)};
    }
};

template<int W>
struct labelsOf<W, 1>
{
    mppic1D_lane static lanesOf<W, 1> value(const label* __restrict__ k)
    {
        const typename registerOf<W>::labels kl =
            *reinterpret_cast<const typename registerOf<W>::labelsAt*>(k);
        return {__builtin_convertvector(kl, typename registerOf<W>::value)};
    }
};

template<>
struct labelsOf<1, 1>
{
    mppic1D_lane static lanesOf<1, 1> value(const label* __restrict__ k)
    {
        return {scalar(k[0])};
    }
};

template<int W>
mppic1D_lane lanes<W> segmentLanes(const label* __restrict__ k)
{
    return labelsOf<W, 8/W>::value(k);
}


//- |x| in lanes: the sign bit cleared (-0 becomes +0, which the largest
//  speed cannot tell from -0)
template<int W, int P>
mppic1D_lane lanesOf<W, P> magLanes(const lanesOf<W, P>& x)
{
    return {magLanes(x.a), magLanes(x.b)};
}

template<int W>
mppic1D_lane lanesOf<W, 1> magLanes(const lanesOf<W, 1>& x)
{
    typename registerOf<W>::bits b;
    std::memcpy(&b, &x.a, sizeof(b));
    b &= INT64_MAX;
    lanesOf<W, 1> r;
    std::memcpy(&r.a, &b, sizeof(b));
    return r;
}


//- Elementwise smallest and largest (y < x ? y : x: exact)
template<int W, int P>
mppic1D_lane lanesOf<W, P> minLanes
(
    const lanesOf<W, P>& x,
    const lanesOf<W, P>& y
)
{
    return select(y < x, y, x);
}

template<int W, int P>
mppic1D_lane lanesOf<W, P> maxLanes
(
    const lanesOf<W, P>& x,
    const lanesOf<W, P>& y
)
{
    return select(y > x, y, x);
}


//- The halves folded into one register by smallest or largest (exact)
template<int W, int P>
struct foldOf
{
    mppic1D_lane static lanesOf<W, 1> min(const lanesOf<W, P>& x)
    {
        return minLanes(foldOf<W, P/2>::min(x.a), foldOf<W, P/2>::min(x.b));
    }

    mppic1D_lane static lanesOf<W, 1> max(const lanesOf<W, P>& x)
    {
        return maxLanes(foldOf<W, P/2>::max(x.a), foldOf<W, P/2>::max(x.b));
    }
};

template<int W>
struct foldOf<W, 1>
{
    mppic1D_lane static lanesOf<W, 1> min(const lanesOf<W, 1>& x)
    {
        return x;
    }

    mppic1D_lane static lanesOf<W, 1> max(const lanesOf<W, 1>& x)
    {
        return x;
    }
};


template<int W>
mppic1D_lane lanesOf<W, 1> foldMin(const lanes<W>& x)
{
    return foldOf<W, 8/W>::min(x);
}

template<int W>
mppic1D_lane lanesOf<W, 1> foldMax(const lanes<W>& x)
{
    return foldOf<W, 8/W>::max(x);
}

//- W counters of lanes in which masks hold (integers: exact in any order)
template<int W>
struct countsOf
{
    typename registerOf<W>::bits a;
};

//- The counters n plus the lanes of c that hold, P registers of c folded
//  into one of counters (a lane of a vector mask that holds is -1)
template<int W, int P>
struct countOf
{
    mppic1D_lane static countsOf<W> add
    (
        const countsOf<W>& n,
        const masksOf<W, P>& c
    )
    {
        return countOf<W, P/2>::add(countOf<W, P/2>::add(n, c.a), c.b);
    }
};

template<int W>
struct countOf<W, 1>
{
    mppic1D_lane static countsOf<W> add
    (
        const countsOf<W>& n,
        const masksOf<W, 1>& c
    )
    {
        return {n.a - c.a};
    }
};

template<>
struct countOf<1, 1>
{
    mppic1D_lane static countsOf<1> add
    (
        const countsOf<1>& n,
        const masksOf<1, 1>& c
    )
    {
        return {n.a + (c.a ? 1 : 0)};
    }
};

//- Lanes in which both masks hold
template<int W, int P>
mppic1D_lane masksOf<W, P> both(const masksOf<W, P>& c, const masksOf<W, P>& d)
{
    return {both(c.a, d.a), both(c.b, d.b)};
}

template<int W>
mppic1D_lane masksOf<W, 1> both(const masksOf<W, 1>& c, const masksOf<W, 1>& d)
{
    return {c.a & d.a};
}

template<>
mppic1D_lane masksOf<1, 1> both(const masksOf<1, 1>& c, const masksOf<1, 1>& d)
{
    return {c.a && d.a};
}

//- The counters of one register added
template<int W>
mppic1D_lane scalar countTotal(const countsOf<W>& n)
{
    int64_t l[W];
    std::memcpy(l, &n.a, sizeof(l));
    int64_t r = 0;
    for (int i = 0; i < W; ++i)
    {
        r += l[i];
    }
    return scalar(r);
}


//- Smallest and largest of a register's lanes (exact: any order)
template<int W>
mppic1D_lane scalar registerMin(const lanesOf<W, 1>& x)
{
    scalar l[W];
    std::memcpy(l, &x, sizeof(l));
    scalar r = l[0];
    for (int i = 1; i < W; ++i)
    {
        r = l[i] < r ? l[i] : r;
    }
    return r;
}

template<int W>
mppic1D_lane scalar registerMax(const lanesOf<W, 1>& x)
{
    scalar l[W];
    std::memcpy(l, &x, sizeof(l));
    scalar r = l[0];
    for (int i = 1; i < W; ++i)
    {
        r = l[i] > r ? l[i] : r;
    }
    return r;
}

} // End namespace simd


//- The lanes' total, added pairwise in a fixed order
inline scalar laneTotal(const scalar* l)
{
    return ((l[0] + l[1]) + (l[2] + l[3])) + ((l[4] + l[5]) + (l[6] + l[7]));
}


//- Whether the m values a are one (equal bits, U the unsigned integers of
//  their size; integer or-reductions of eight at a time, which stop at
//  the first eight that differ)
template<class T, class U>
inline bool sameBits(const label m, const T* __restrict__ a)
{
    U a0, differ = 0;
    std::memcpy(&a0, a, sizeof(a0));
    label j = 0;
    for (; j + 8 <= m && differ == 0; j += 8)
    {
        for (label l = 0; l < 8; ++l)
        {
            U aj;
            std::memcpy(&aj, a + j + l, sizeof(aj));
            differ |= aj ^ a0;
        }
    }
    for (; j < m && differ == 0; ++j)
    {
        U aj;
        std::memcpy(&aj, a + j, sizeof(aj));
        differ |= aj ^ a0;
    }
    return differ == 0;
}


//- Whether the m volumes are one (sameBits: volumes per parcel differ
//  from the second parcel on)
inline bool sameVolume(const label m, const scalar* __restrict__ vol)
{
    return sameBits<scalar, uint64_t>(m, vol);
}


//- Whether the m radii are one: then so are the volumes of one nParticle
//  (volumeOf is strictly increasing in r, and radii that differ, by a
//  float's 6e-8 at least, give volumes apart by far more than a double's
//  round-off)
inline bool sameRadius(const label m, const float* __restrict__ r)
{
    return sameBits<float, uint32_t>(m, r);
}

} // End namespace mppic1D
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
