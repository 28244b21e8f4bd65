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
    Foam::mppic1D::block2

Description
    The 2x2 block operations of the block eliminations (blockTridiagonal2,
    blockPentadiagonal2) on pairs of doubles: a block as its two rows, a
    vector as one pair. Each lane does the operations of OpenFOAM's
    tensor2D and vector2D in their order (the same bits), with half the
    instructions: the eliminations are bound by their number (a block row
    of the pentadiagonal solve is about 150 of them as scalars).

    inv: the inverse of a block as OpenFOAM forms it (the cofactors over
    the determinant). inverse: the inverse of a pivot block P applied to
    blocks and vectors as adj(P) B / det P, one division a pivot (the
    block Thomas solve's form).

\*---------------------------------------------------------------------------*/

#ifndef mppic1D_block2_H
#define mppic1D_block2_H

#include "tensor2D.H"
#include "vector2D.H"
#include <cstring>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace mppic1D
{
namespace block2
{

//- Two doubles: a vector2D, or a row of a tensor2D
typedef double lanes __attribute__((vector_size(16)));

//- A tensor2D by rows, (xx, xy) and (yx, yy)
struct rows
{
    lanes r0, r1;
};


inline lanes splat(const scalar s)
{
    return lanes{s, s};
}

inline rows load(const tensor2D& t)
{
    rows m;
    std::memcpy(&m.r0, &t.xx(), sizeof(lanes));
    std::memcpy(&m.r1, &t.yx(), sizeof(lanes));
    return m;
}

inline lanes load(const vector2D& v)
{
    lanes l;
    std::memcpy(&l, &v.x(), sizeof(lanes));
    return l;
}

inline void store(const rows& m, tensor2D& t)
{
    std::memcpy(&t.xx(), &m.r0, sizeof(lanes));
    std::memcpy(&t.yx(), &m.r1, sizeof(lanes));
}

inline void store(const lanes l, vector2D& v)
{
    std::memcpy(&v.x(), &l, sizeof(lanes));
}

inline rows operator-(const rows& A, const rows& B)
{
    return rows{A.r0 - B.r0, A.r1 - B.r1};
}

//- T & U: row i is T_i0 U_0 + T_i1 U_1
inline rows dot(const rows& T, const rows& U)
{
    return rows
    {
        splat(T.r0[0])*U.r0 + splat(T.r0[1])*U.r1,
        splat(T.r1[0])*U.r0 + splat(T.r1[1])*U.r1
    };
}

//- T & v: each row's products, then their sums
inline lanes dot(const rows& T, const lanes v)
{
    const lanes a = T.r0*v, b = T.r1*v;
    return lanes{a[0], b[0]} + lanes{a[1], b[1]};
}

//- det P
inline scalar det(const rows& P)
{
    return P.r0[0]*P.r1[1] - P.r0[1]*P.r1[0];
}

//- adj(P), the transposed cofactors
inline rows adj(const rows& P)
{
    return rows{lanes{P.r1[1], -P.r0[1]}, lanes{-P.r1[0], P.r0[0]}};
}

//- inv(P) as OpenFOAM's inv(tensor2D): the cofactors over det P (two
//  divisions of pairs)
inline rows inv(const rows& P)
{
    const lanes d = splat(det(P));
    const rows a = adj(P);
    return rows{a.r0/d, a.r1/d};
}


/*---------------------------------------------------------------------------*\
                           Class inverse Declaration
\*---------------------------------------------------------------------------*/

class inverse
{
    // Private Data

        //- adj(P) and 1/det P
        rows adj_;
        lanes rDet_;


public:

    // Constructors

        explicit inverse(const rows& P)
        :
            adj_(adj(P)),
            rDet_(splat(1/det(P)))
        {}


    // Member Operators

        //- P^-1 B
        rows operator&(const rows& B) const
        {
            const rows m = dot(adj_, B);
            return rows{m.r0*rDet_, m.r1*rDet_};
        }

        //- P^-1 r
        lanes operator&(const lanes r) const
        {
            return dot(adj_, r)*rDet_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace block2
} // End namespace mppic1D
} // End namespace Foam

#endif

// ************************************************************************* //
