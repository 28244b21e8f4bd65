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
#include "blockInverse2.H"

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
    // division a row, blockInverse2); the last row's work and y stay in
    // registers for the next
    tensor2D w;
    vector2D y;
    {
        const blockInverse2 Pinv(diag_[0]);
        w = Pinv & upper_[0];
        y = Pinv & source_[0];
    }
    work_[0] = w;
    y_[0] = y;

    for (label i = 1; i < n; ++i)
    {
        const tensor2D& Li = lower_[i];
        const blockInverse2 Pinv(diag_[i] - (Li & w));
        const vector2D r(source_[i] - (Li & y));
        w = Pinv & upper_[i];
        y = Pinv & r;
        work_[i] = w;
        y_[i] = y;
    }

    // Back substitution
    vector2D xi = y;
    x[n - 1] = xi;
    for (label i = n - 2; i >= 0; --i)
    {
        xi = y_[i] - (work_[i] & xi);
        x[i] = xi;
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
