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
}


Foam::scalar Foam::mppic1D::blockPentadiagonal2::relativeResidual
(
    const Field<vector2D>& x
) const
{
    const label n = source_.size();
    const label bw = bandwidth;
    const tensor2D* __restrict__ A[2*bandwidth + 1];
    for (label b = 0; b <= 2*bw; ++b)
    {
        A[b] = band_[b].cdata();
    }
    const vector2D* __restrict__ X = x.cdata();
    auto rowResidual = [&](const label i)
    {
        // (the rows away from the ends without the tests of the column;
        // the blocks in pairs of doubles, block2)
        using namespace block2;
        lanes Ax = splat(0);
        if (i >= bw && i < n - bw)
        {
            for (label o = -bw; o <= bw; ++o)
            {
                Ax = Ax + dot(load(A[o + bw][i]), load(X[i + o]));
            }
        }
        else
        {
            for (label o = -bw; o <= bw; ++o)
            {
                if (i + o >= 0 && i + o < n)
                {
                    Ax = Ax + dot(load(A[o + bw][i]), load(X[i + o]));
                }
            }
        }
        vector2D r;
        store(load(source_[i]) - Ax, r);
        return r;
    };
    return blockRelativeResidual(source_, rowResidual);
}


// ************************************************************************* //
