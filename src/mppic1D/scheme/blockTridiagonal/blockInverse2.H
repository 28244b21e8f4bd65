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
    Foam::mppic1D::blockInverse2

Description
    The inverse of a 2x2 pivot block P applied to blocks and vectors, as
    adj(P) B / det P: one division a pivot, whose latency the products
    with adj(P) overlap (the chain from row to row is the latency of a
    block elimination). blockTridiagonal2 and blockPentadiagonal2.

\*---------------------------------------------------------------------------*/

#ifndef mppic1D_blockInverse2_H
#define mppic1D_blockInverse2_H

#include "tensor2D.H"
#include "vector2D.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace mppic1D
{

/*---------------------------------------------------------------------------*\
                        Class blockInverse2 Declaration
\*---------------------------------------------------------------------------*/

class blockInverse2
{
    // Private Data

        //- adj(P) and 1/det P
        const tensor2D adj_;
        const scalar rDet_;


public:

    // Constructors

        explicit blockInverse2(const tensor2D& P)
        :
            adj_(P.yy(), -P.xy(), -P.yx(), P.xx()),
            rDet_(1/det(P))
        {}


    // Member Operators

        //- P^-1 B
        tensor2D operator&(const tensor2D& B) const
        {
            return (adj_ & B)*rDet_;
        }

        //- P^-1 r
        vector2D operator&(const vector2D& r) const
        {
            return (adj_ & r)*rDet_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace mppic1D
} // End namespace Foam

#endif

// ************************************************************************* //
