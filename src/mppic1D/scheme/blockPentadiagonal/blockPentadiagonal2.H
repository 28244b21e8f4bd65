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
    Foam::mppic1D::blockPentadiagonal2

Description
    A block-pentadiagonal system with 2x2 blocks,
    \f$ \sum_{o=-2}^{2} A^{(o)}_i X_{i+o} = R_i \f$, solved directly by
    block Gaussian elimination within the band in O(N): the grid system of
    the filtered stress coupling (doc/scheme.md section 5.2.1), whose face
    fluxes reach the cells of three faces. As blockTridiagonal2, no
    pivoting: the diagonal blocks are the identity plus dt/dx times the
    flux derivatives and dominate.

SourceFiles
    blockPentadiagonal2I.H
    blockPentadiagonal2.C

\*---------------------------------------------------------------------------*/

#ifndef mppic1D_blockPentadiagonal2_H
#define mppic1D_blockPentadiagonal2_H

#include "tensor2D.H"
#include "vector2D.H"
#include "Field.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace mppic1D
{

/*---------------------------------------------------------------------------*\
                     Class blockPentadiagonal2 Declaration
\*---------------------------------------------------------------------------*/

class blockPentadiagonal2
{
public:

    //- Half bandwidth in blocks
    static const label bandwidth = 2;


private:

    // Private Data

        //- Band o + 2 holds A^(o)_i, the block of row i at column i + o
        //  (those outside the matrix unused)
        Field<tensor2D> band_[2*bandwidth + 1];

        //- Right-hand side
        Field<vector2D> source_;

        //- Work space of the elimination: the blocks right of the
        //  diagonal and the source, scaled by the diagonal's inverse
        Field<tensor2D> work_[bandwidth];
        Field<vector2D> y_;

        //- R - A x per row of the last solve
        Field<vector2D> rowResidual_;


    // Private Member Functions

        //- R_i - (A x)_i for the solution X
        inline vector2D rowResidual(const label i, const vector2D* X) const;


public:

    // Constructors

        //- Construct for n block rows
        explicit blockPentadiagonal2(const label n = 0);


    // Member Functions

        label size() const { return source_.size(); }
        void resize(const label n);

        //- The band of offset o (-2 .. 2)
        Field<tensor2D>& band(const label o) { return band_[o + bandwidth]; }

        Field<vector2D>& source() { return source_; }

        //- Solve; the system's blocks and source are left intact, and
        //  R - A x of each row is kept (residual)
        void solve(Field<vector2D>& x)
        {
            solve(x, [](const label) {});
        }

        //- Solve with the rows formed as the elimination reaches them:
        //  formRow(i) stores row i's blocks (band) and source, once per
        //  row, in order, a few rows ahead of the elimination. Forming a
        //  row is independent work that fills the elimination's chain
        //  of dependent operations (a 2x2 inverse and two products a
        //  row), as each row's residual fills the back substitution's
        template<class FormRow>
        inline void solve(Field<vector2D>& x, const FormRow& formRow);

        //- Relative residual: each component's max |R - A x| over the
        //  max |R| of that component (the two unknowns differ in units)
        scalar relativeResidual(const Field<vector2D>& x) const;

        //- relativeResidual of the last solve's solution (the same
        //  value, from the rows' residuals the solve kept)
        scalar residual() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace mppic1D
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "blockPentadiagonal2I.H"

#endif

// ************************************************************************* //
