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
    blockPentadiagonal2::solve, with the rows formed as the elimination
    reaches them (blockPentadiagonal2.H)

\*---------------------------------------------------------------------------*/

#include "block2.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class FormRow>
inline void Foam::mppic1D::blockPentadiagonal2::solve
(
    Field<vector2D>& x,
    const FormRow& formRow
)
{
    const label n = source_.size();
    x.setSize(n);
    if (!n) return;

    // Elimination row by row, without pivoting: row i, final once the
    // rows above it have removed its blocks left of the diagonal, is
    // scaled by its diagonal's inverse (inv) to U1_i, U2_i, y_i,
    // and removes its column from rows i + 1, i + 2. Of the band, the
    // elimination changes the diagonal and the first blocks either side of
    // it in the two rows below the one being scaled: those rows' blocks
    // are kept in registers (D1, s1 of row i + 1, E0 once row i has
    // removed its column; L1, D1, s1 of row i + 2 after), the band read
    // once. The blocks in pairs of doubles (block2)
    using namespace block2;
    // (the band and source not __restrict__: formRow writes them)
    const tensor2D* Am2 = band_[0].cdata();
    const tensor2D* Am1 = band_[1].cdata();
    const tensor2D* A0 = band_[2].cdata();
    const tensor2D* Ap1 = band_[3].cdata();
    const tensor2D* Ap2 = band_[4].cdata();
    const vector2D* R = source_.cdata();
    tensor2D* __restrict__ U1 = work_[0].data();
    tensor2D* __restrict__ U2 = work_[1].data();
    vector2D* __restrict__ y = y_.data();

    // Rows 0 .. 2 before the first elimination, which reads row 2; row
    // i + 3 after elimination i
    for (label i = 0; i < min(n, label(3)); ++i)
    {
        formRow(i);
    }

    // Row i: D0 (diagonal), E0 (first block right of it), s0 (source);
    // row i + 1: L1 (block in column i), D1, s1
    const rows zero{splat(0), splat(0)};
    rows D0 = load(A0[0]), E0 = n > 1 ? load(Ap1[0]) : zero;
    lanes s0 = load(R[0]);
    rows L1 = zero, D1 = zero;
    lanes s1 = splat(0);
    if (n > 1)
    {
        L1 = load(Am1[1]);
        D1 = load(A0[1]);
        s1 = load(R[1]);
    }

    // Rows with two rows below them
    label i = 0;
    for (; i < n - 2; ++i)
    {
        const rows Dinv = inv(D0);
        const rows u1 = dot(Dinv, E0);
        const rows u2 = dot(Dinv, load(Ap2[i]));
        const lanes yi = dot(Dinv, s0);
        store(u1, U1[i]);
        store(u2, U2[i]);
        store(yi, y[i]);

        // Row i + 1 loses L1, row i + 2 its block in column i
        const rows L2 = load(Am2[i + 2]);
        D0 = D1 - dot(L1, u1);
        E0 = load(Ap1[i + 1]) - dot(L1, u2);
        s0 = s1 - dot(L1, yi);
        L1 = load(Am1[i + 2]) - dot(L2, u1);
        D1 = load(A0[i + 2]) - dot(L2, u2);
        s1 = load(R[i + 2]) - dot(L2, yi);

        if (i + 3 < n)
        {
            formRow(i + 3);
        }
    }

    // The last two rows: U2 of neither, U1 of the first
    if (i == n - 2)
    {
        const rows Dinv = inv(D0);
        const rows u1 = dot(Dinv, E0);
        const lanes yi = dot(Dinv, s0);
        store(u1, U1[i]);
        store(yi, y[i]);
        D0 = D1 - dot(L1, u1);
        s0 = s1 - dot(L1, yi);
        ++i;
    }
    lanes x1 = dot(inv(D0), s0);
    store(x1, y[i]);

    // Back substitution
    lanes x2 = splat(0);
    store(x1, x[n - 1]);
    if (n > 1)
    {
        x2 = x1;
        x1 = load(y[n - 2]) - dot(load(U1[n - 2]), x2);
        store(x1, x[n - 2]);
    }
    // Row j + 2's residual once x_j is known (its last unknown)
    const vector2D* X = x.cdata();
    vector2D* __restrict__ r = rowResidual_.data();
    for (label j = n - 3; j >= 0; --j)
    {
        const lanes xj =
            load(y[j]) - dot(load(U1[j]), x1) - dot(load(U2[j]), x2);
        store(xj, x[j]);
        x2 = x1;
        x1 = xj;
        r[j + 2] = rowResidual(j + 2, X);
    }
    for (label i = min(n, label(2)) - 1; i >= 0; --i)
    {
        r[i] = rowResidual(i, X);
    }
}


inline Foam::vector2D Foam::mppic1D::blockPentadiagonal2::rowResidual
(
    const label i,
    const vector2D* X
) const
{
    // (the rows away from the ends without the tests of the column; the
    // blocks in pairs of doubles, block2)
    using namespace block2;
    const label n = source_.size();
    const label bw = bandwidth;
    lanes Ax = splat(0);
    if (i >= bw && i < n - bw)
    {
        for (label o = -bw; o <= bw; ++o)
        {
            Ax = Ax + dot(load(band_[o + bw][i]), load(X[i + o]));
        }
    }
    else
    {
        for (label o = -bw; o <= bw; ++o)
        {
            if (i + o >= 0 && i + o < n)
            {
                Ax = Ax + dot(load(band_[o + bw][i]), load(X[i + o]));
            }
        }
    }
    vector2D res;
    store(load(source_[i]) - Ax, res);
    return res;
}


// ************************************************************************* //
