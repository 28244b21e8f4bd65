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
#include "blockPentadiagonal2.H"
#include "blockRelativeResidual.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::mppic1D::blockPentadiagonal2::blockPentadiagonal2(const label n)
{
    resize(n);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::mppic1D::blockPentadiagonal2::resize(const label n)
{
    for (label b = 0; b <= 2*bandwidth; ++b)
    {
        band_[b].setSize(n, Zero);
        work_[b].setSize(n, Zero);
    }
    source_.setSize(n, Zero);
    y_.setSize(n);
}


void Foam::mppic1D::blockPentadiagonal2::solve(Field<vector2D>& x)
{
    const label n = source_.size();
    x.setSize(n);
    if (!n) return;

    // Elimination in a copy of the band: row i's blocks left of the
    // diagonal are removed with the rows above it, which then hold the
    // diagonal block and two to its right
    const label bw = bandwidth;
    for (label b = 0; b <= 2*bw; ++b)
    {
        work_[b] = band_[b];
    }
    y_ = source_;
    Field<tensor2D>* a = work_ + bw;    // a[o][i]: row i, column i + o

    for (label i = 0; i < n; ++i)
    {
        // Row i is final: scale it by its diagonal's inverse
        const tensor2D Dinv = inv(a[0][i]);
        for (label o = 1; o <= bw && i + o < n; ++o)
        {
            a[o][i] = Dinv & a[o][i];
        }
        y_[i] = Dinv & y_[i];

        // Rows i + 1, i + 2 lose their block in column i
        for (label r = 1; r <= bw && i + r < n; ++r)
        {
            const tensor2D f = a[-r][i + r];
            for (label o = 1; o <= bw && i + o < n; ++o)
            {
                // Column i + o of row i + r: offset o - r
                a[o - r][i + r] -= f & a[o][i];
            }
            y_[i + r] -= f & y_[i];
        }
    }

    // Back substitution
    for (label i = n - 1; i >= 0; --i)
    {
        vector2D xi = y_[i];
        for (label o = 1; o <= bw && i + o < n; ++o)
        {
            xi -= a[o][i] & x[i + o];
        }
        x[i] = xi;
    }
}


Foam::scalar Foam::mppic1D::blockPentadiagonal2::relativeResidual
(
    const Field<vector2D>& x
) const
{
    const label n = source_.size();
    const label bw = bandwidth;
    auto rowResidual = [&](const label i)
    {
        vector2D Ax = Zero;
        for (label o = -bw; o <= bw; ++o)
        {
            if (i + o >= 0 && i + o < n)
            {
                Ax += band_[o + bw][i] & x[i + o];
            }
        }
        return source_[i] - Ax;
    };
    return blockRelativeResidual(source_, rowResidual);
}


// ************************************************************************* //
