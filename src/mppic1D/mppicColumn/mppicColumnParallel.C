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
    Parallel runs of mppicColumn: each processor holds parcels and the
    whole (small) column grid. Parcel sums are added over the processors
    and every processor solves the same grid system, so a parcel may be
    held by any processor. At each write, parcels that moved into another
    processor's cells are sent to it, and theta and the sums are counted
    again from the parcels as they are then held: the written times are
    decomposed as decomposePar decomposes (reconstructPar, restarts), and a
    restart continues bit for bit. Between writes no parcel moves between
    processors: that saves a scan of the parcels and two passes over them
    at every step (a sedimenting column crosses the processor boundaries
    at nearly every step) and keeps the parcels balanced. The results do
    not depend on the decomposition except through the order of the
    floating-point sums (round-off).

\*---------------------------------------------------------------------------*/

#include "mppicColumn.H"
#include "PstreamBuffers.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::mppic1D::mppicColumn::transferParcels()
{
    if (!Pstream::parRun()) return false;

    const label me = Pstream::myProcNo();
    const label nProcs = Pstream::nProcs();
    const labelList& owner = column_.cellProc();

    const scalarField& x = parcels_.x();
    const scalarField& v = parcels_.v();

    // Who owns each parcel's cell now; most steps nobody moves over
    List<DynamicList<label>> leaving(nProcs);
    label nLeaving = 0;
    forAll(x, p)
    {
        const label proc = owner[column_.cellOf(x[p])];
        if (proc != me)
        {
            leaving[proc].append(p);
            ++nLeaving;
        }
    }
    if (returnReduce(nLeaving, sumOp<label>()) == 0)
    {
        return false;
    }

    // Send first (from the intact arrays), then compact what stays
    PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
    for (label proc = 0; proc < nProcs; ++proc)
    {
        if (proc == me) continue;
        const labelList& list = leaving[proc];
        scalarField np(list.size());
        List<float> r(list.size());
        labelList id(list.size());
        forAll(list, j)
        {
            np[j] = parcels_.nParticle(list[j]);
            r[j] = parcels_.radius(list[j]);
            id[j] = parcels_.typeId()[list[j]];
        }
        UOPstream os(proc, buffers);
        os  << scalarField(UIndirectList<scalar>(x, list))
            << scalarField(UIndirectList<scalar>(v, list))
            << np << r << id;
    }
    buffers.finishedSends();

    label nKeep = 0;
    forAll(x, p)
    {
        if (owner[column_.cellOf(x[p])] != me) continue;
        parcels_.copy(p, nKeep++);
    }
    parcels_.setSize(nKeep);

    for (label proc = 0; proc < nProcs; ++proc)
    {
        if (proc == me) continue;
        UIPstream is(proc, buffers);
        scalarField rx(is), rv(is), rn(is);
        List<float> rr(is);
        labelList rid(is);
        const label n0 = parcels_.size();
        parcels_.setSize(n0 + rx.size());
        forAll(rx, j)
        {
            parcels_.set(n0 + j, rx[j], rv[j], rn[j], rr[j], rid[j]);
        }
    }
    return true;
}


// ************************************************************************* //
