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
#include "block2.H"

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
    }
    for (label b = 0; b < bandwidth; ++b)
    {
        work_[b].setSize(n, Zero);
    }
    source_.setSize(n, Zero);
    y_.setSize(n);
    rowResidual_.setSize(n, Zero);
}


Foam::scalar Foam::mppic1D::blockPentadiagonal2::relativeResidual
(
    const Field<vector2D>& x
) const
{
    const vector2D* X = x.cdata();
    return blockRelativeResidual
    (
        source_,
        [&](const label i) { return rowResidual(i, X); }
    );
}


Foam::scalar Foam::mppic1D::blockPentadiagonal2::residual() const
{
    return blockRelativeResidual
    (
        source_,
        [&](const label i) { return rowResidual_[i]; }
    );
}


// ************************************************************************* //
