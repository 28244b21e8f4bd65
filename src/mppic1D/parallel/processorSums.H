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
    Sums over the processors of a parallel run. Every processor holds the
    whole (small) column grid and a share of the parcels: a per-cell or
    per-face sum over parcels is each processor's share added up.

\*---------------------------------------------------------------------------*/

#ifndef mppic1D_processorSums_H
#define mppic1D_processorSums_H

#include "scalarField.H"
#include "Pstream.H"
#include "SubList.H"
#include <initializer_list>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace mppic1D
{

//- Sum a field over the processors, entry by entry (no-op in serial)
inline void sumOverProcessors(scalarField& f)
{
    if (Pstream::parRun())
    {
        Pstream::listCombineGather(f, plusEqOp<scalar>());
        Pstream::listCombineScatter(f);
    }
}


//- Sum several fields over the processors in one message, entry by entry
//  (the same sums as each on its own; no-op in serial)
inline void sumOverProcessors(std::initializer_list<scalarField*> fields)
{
    if (!Pstream::parRun())
    {
        return;
    }
    label n = 0;
    for (const scalarField* f : fields)
    {
        n += f->size();
    }
    scalarField all(n);
    label o = 0;
    for (const scalarField* f : fields)
    {
        SubList<scalar>(all, f->size(), o) = *f;
        o += f->size();
    }
    sumOverProcessors(all);
    o = 0;
    for (scalarField* f : fields)
    {
        *f = SubList<scalar>(all, f->size(), o);
        o += f->size();
    }
}

} // End namespace mppic1D
} // End namespace Foam

#endif

// ************************************************************************* //
