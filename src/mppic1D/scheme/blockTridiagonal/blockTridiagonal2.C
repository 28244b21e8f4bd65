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

#include "blockTridiagonal2.H"
#include "blockRelativeResidual.H"
#include "block2.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::mppic1D::blockTridiagonal2::blockTridiagonal2(const label n)
{
    resize(n);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::mppic1D::blockTridiagonal2::resize(const label n)
{
    lower_.setSize(n, Zero);
    diag_.setSize(n, Zero);
    upper_.setSize(n, Zero);
    source_.setSize(n, Zero);
    work_.setSize(n);
    y_.setSize(n);
}


void Foam::mppic1D::blockTridiagonal2::solve(Field<vector2D>& x)
{
    const label n = diag_.size();
    x.setSize(n);
    if (!n) return;

    // Forward elimination: with P_i = D_i - L_i work_{i-1},
    // work_i = P_i^-1 U_i and y_i = P_i^-1 (R_i - L_i y_{i-1}) (one
    // division a row); the last row's work and y stay in registers for
    // the next. The blocks in pairs of doubles (block2)
    using namespace block2;
    rows w;
    lanes y;
    {
        const inverse Pinv(load(diag_[0]));
        w = Pinv & load(upper_[0]);
        y = Pinv & load(source_[0]);
    }
    store(w, work_[0]);
    store(y, y_[0]);

    for (label i = 1; i < n; ++i)
    {
        const rows Li = load(lower_[i]);
        const inverse Pinv(load(diag_[i]) - dot(Li, w));
        const lanes r = load(source_[i]) - dot(Li, y);
        w = Pinv & load(upper_[i]);
        y = Pinv & r;
        store(w, work_[i]);
        store(y, y_[i]);
    }

    // Back substitution
    lanes xi = y;
    store(xi, x[n - 1]);
    for (label i = n - 2; i >= 0; --i)
    {
        xi = load(y_[i]) - dot(load(work_[i]), xi);
        store(xi, x[i]);
    }
}


void Foam::mppic1D::blockTridiagonal2::residual
(
    const Field<vector2D>& x,
    Field<vector2D>& r
) const
{
    const label n = diag_.size();
    r.setSize(n);
    for (label i = 0; i < n; ++i)
    {
        r[i] = rowResidual(x, i);
    }
}


Foam::scalar Foam::mppic1D::blockTridiagonal2::relativeResidual
(
    const Field<vector2D>& x
) const
{
    return blockRelativeResidual
    (
        source_, [&](const label i) { return rowResidual(x, i); }
    );
}


// ************************************************************************* //
