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

#include "fusedParcelKernel.H"
#include "segmentSpan.H"
#include "simdKernels.H"
#include "parcelMotion.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::mppic1D::fusedParcelKernel::fusedParcelKernel(const columnMesh& column)
:
    column_(column),
    uniform_
    {
        column.nCells(), column.xMin(), column.xMax(), column.xc()[0],
        column.uniform() ? column.rdx() : 0
    }
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::mppic1D::fusedParcelKernel::moveGraded
(
    const label p0,
    const label m,
    scalar* __restrict__ x,
    scalar* __restrict__ v,
    const inputs& in,
    outputs& out
) const
{
    const label N = uniform_.N;
    for (label j = 0; j < m; ++j)
    {
        const label p = p0 + j;
        const label s = in.typeId ? in.typeId[p] : 0;
        scalar xp = x[p];
        scalar vp = v[p];

        const scalar xt =
            column_.reflected(parcelMotion::advanced(xp, vp, in.dt));
        const label k = column_.segment(xt);
        const label c = 2*(s*(N + 1) + k) + (vp > 0 ? 1 : 0);
        if (in.accLo)
        {
            const scalar w = column_.upperWeight(k, xt);
            vp += in.dt*(w < 0.5 ? (0.5 - w)*in.accLo[k] : (w - 0.5)*in.accHi[k]);
        }
        vp = parcelMotion::velocity(in.B[c], in.A[c], vp);

        xp = parcelMotion::advanced(xp, vp, in.dt);
        column_.reflect(xp, vp, in.e);
        x[p] = xp;
        v[p] = vp;
        out.vMax[0] = max(out.vMax[0], mag(vp));

        const label kn = column_.segment(xp);
        out.kNew[j] = kn;
        out.wNew[j] = column_.upperWeight(kn, xp);

        const scalar xt2 =
            column_.reflected(parcelMotion::advanced(xp, vp, in.dt));
        const label k2 = column_.segment(xt2);
        out.kNext[j] = k2;
        out.wNext[j] = column_.upperWeight(k2, xt2);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::mppic1D::fusedParcelKernel::move
(
    const label p0,
    const label m,
    scalar* x,
    scalar* v,
    const inputs& in,
    outputs& out
) const
{
    if (column_.uniform())
    {
        simdKernels::active().moveUniform(uniform_, p0, m, x, v, in, out);
    }
    else
    {
        moveGraded(p0, m, x, v, in, out);
    }
    out.nextCode =
        chunkCode
        (
            m, out.kNext, in.typeId ? in.typeId + p0 : nullptr, uniform_.N
        );
}


void Foam::mppic1D::fusedParcelKernel::moveInLanes
(
    const label p0,
    const label m,
    scalar* x,
    scalar* v,
    const inputs& in,
    outputs& out,
    laneSums& sums
) const
{
    simdKernels::active().moveInLanes(uniform_, p0, m, x, v, in, out, sums);
}


Foam::label Foam::mppic1D::fusedParcelKernel::chunkCode
(
    const label m,
    const label* kNext,
    const speciesIndex* typeId,
    const label N
)
{
    // (the scan of the segments stops at the first block past two)
    label kMin, kMax, differ = 0;
    if (!neighbourSegments(m, kNext, kMin, kMax))
    {
        return -1;
    }
    if (typeId)
    {
        for (label j = 0; j < m; ++j)
        {
            differ |= typeId[j] ^ typeId[0];
        }
    }
    if (differ)
    {
        return -1;
    }
    return 2*((typeId ? typeId[0] : 0)*(N + 1) + kMin) + (kMax - kMin);
}


void Foam::mppic1D::fusedParcelKernel::locateNext
(
    const label p0,
    const label m,
    const scalar* x,
    const scalar* v,
    const speciesIndex* typeId,
    const scalar dt,
    outputs& out
) const
{
    for (label j = 0; j < m; ++j)
    {
        const label p = p0 + j;
        const scalar xt =
            column_.reflected(parcelMotion::advanced(x[p], v[p], dt));
        const label k = column_.segment(xt);
        out.kNext[j] = k;
        out.wNext[j] = column_.upperWeight(k, xt);
    }
    out.nextCode =
        chunkCode(m, out.kNext, typeId ? typeId + p0 : nullptr, uniform_.N);
}


// ************************************************************************* //
