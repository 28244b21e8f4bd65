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
    Foam::mppic1D::blockTridiagonal2

Description
    A block-tridiagonal system with 2x2 blocks,
    \f$ L_i X_{i-1} + D_i X_i + U_i X_{i+1} = R_i \f$, solved directly by
    block Thomas elimination in O(N): the MP-PIC grid system of
    \f$ X_i = ((\epsilon\rho_G)^{n+1}_i, \tilde\theta_i) \f$ after [36] and
    [42] are substituted into [14] and [39].  The paper iterates
    alternating scalar tridiagonal solves instead; the direct solve is exact
    and needs no pivoting since the diagonal blocks dominate (they are the
    identity plus dt/dx times the flux derivatives).

SourceFiles
    blockTridiagonal2.C

\*---------------------------------------------------------------------------*/

#ifndef mppic1D_blockTridiagonal2_H
#define mppic1D_blockTridiagonal2_H

#include "tensor2D.H"
#include "vector2D.H"
#include "Field.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace mppic1D
{

/*---------------------------------------------------------------------------*\
                      Class blockTridiagonal2 Declaration
\*---------------------------------------------------------------------------*/

class blockTridiagonal2
{
    // Private Data

        //- Sub-diagonal blocks (L_0 unused)
        Field<tensor2D> lower_;

        //- Diagonal blocks
        Field<tensor2D> diag_;

        //- Super-diagonal blocks (U_{N-1} unused)
        Field<tensor2D> upper_;

        //- Right-hand side
        Field<vector2D> source_;

        //- Work space of the elimination
        Field<tensor2D> work_;
        Field<vector2D> y_;


    // Private Member Functions

        //- R_i - (A x)_i of block row i
        inline vector2D rowResidual
        (
            const Field<vector2D>& x,
            const label i
        ) const
        {
            vector2D Ax = diag_[i] & x[i];
            if (i > 0) Ax += lower_[i] & x[i - 1];
            if (i < diag_.size() - 1) Ax += upper_[i] & x[i + 1];
            return source_[i] - Ax;
        }


public:

    // Constructors

        //- Construct for n block rows
        explicit blockTridiagonal2(const label n = 0);


    // Member Functions

        label size() const { return diag_.size(); }
        void resize(const label n);

        Field<tensor2D>& lower() { return lower_; }
        Field<tensor2D>& diag() { return diag_; }
        Field<tensor2D>& upper() { return upper_; }
        Field<vector2D>& source() { return source_; }

        //- Solve; the system's blocks and source are left intact
        void solve(Field<vector2D>& x);

        //- Residual R - A x, per block row
        void residual(const Field<vector2D>& x, Field<vector2D>& r) const;

        //- Relative residual: each component's max |R - A x| over the
        //  max |R| of that component (the two unknowns differ in units)
        scalar relativeResidual(const Field<vector2D>& x) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace mppic1D
} // End namespace Foam

#endif

// ************************************************************************* //
