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

#include "columnMesh.H"
#include "SortableList.H"
#include "volMesh.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::mppic1D::columnMesh::notOneD(const string& why) const
{
    FatalIOError
    (
        "mppic1D::columnMesh::columnMesh(const fvMesh&)",
        __FILE__,
        __LINE__,
        mesh_.time().path()/mesh_.facesInstance()/polyMesh::meshSubDir,
        -1
    )
        << "The mesh is not a 1D column (one cell thick in two directions): "
        << why.c_str() << nl
        << "    Make it with blockMesh as (1 1 N) cells, or with gmsh as a"
        << " single extruded column" << nl
        << exit(FatalIOError);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::mppic1D::columnMesh::columnMesh(const fvMesh& mesh)
:
    mesh_(mesh),
    axis_(0),
    axisDir_(Zero),
    cellOrder_(),
    cellProc_(),
    columnIndex_(),
    faceOrder_(),
    xf_(),
    xc_(),
    dx_(),
    h_(),
    rh_(),
    area_(0),
    crossCentre_(Zero),
    uniform_(false),
    rdx_(0),
    dxMin_(0)
{
    const label nLocal = mesh.nCells();
    const label nCells = returnReduce(nLocal, sumOp<label>());
    if (nCells < 2)
    {
        notOneD("it has " + Foam::name(nCells) + " cells, at least 2 needed");
    }

    // Axis: the direction along which the cell centres spread (over all
    // processors: a processor may hold a single cell)
    const boundBox& bb = mesh.bounds();
    const vector span = bb.span();
    const boundBox centres(mesh.cellCentres(), true);
    axis_ = 0;
    for (direction d = 1; d < vector::nComponents; ++d)
    {
        if (centres.span()[d] > centres.span()[axis_]) axis_ = d;
    }
    axisDir_ = Zero;
    axisDir_[axis_] = 1;

    // Each cell must span the whole cross-section, and sit in its own slab
    const pointField& pts = mesh.points();
    const labelListList& cellPts = mesh.cellPoints();
    scalarField lo(nLocal), hi(nLocal);
    const scalar tol = 1e-6*mag(span);

    forAll(cellPts, celli)
    {
        boundBox cb(pts, cellPts[celli], false);
        for (direction d = 0; d < vector::nComponents; ++d)
        {
            if (d == axis_) continue;
            if
            (
                mag(cb.min()[d] - bb.min()[d]) > tol
             || mag(cb.max()[d] - bb.max()[d]) > tol
            )
            {
                notOneD
                (
                    "cell " + Foam::name(celli) + " does not span the cross"
                    " section in direction " + Foam::name(label(d))
                );
            }
        }
        lo[celli] = cb.min()[axis_];
        hi[celli] = cb.max()[axis_];
    }

    // The whole column on every processor: the grid is small, the parcels
    // are what is distributed
    List<scalarField> allLo(Pstream::nProcs()), allHi(Pstream::nProcs());
    allLo[Pstream::myProcNo()] = lo;
    allHi[Pstream::myProcNo()] = hi;
    Pstream::gatherList(allLo);
    Pstream::scatterList(allLo);
    Pstream::gatherList(allHi);
    Pstream::scatterList(allHi);

    scalarField gLo(nCells), gHi(nCells);
    labelList gProc(nCells), gCell(nCells);
    {
        label j = 0;
        forAll(allLo, proci)
        {
            forAll(allLo[proci], c)
            {
                gLo[j] = allLo[proci][c];
                gHi[j] = allHi[proci][c];
                gProc[j] = proci;
                gCell[j] = c;
                ++j;
            }
        }
    }

    SortableList<scalar> sortedLo(gLo);
    const labelList& order = sortedLo.indices();

    xf_.setSize(nCells + 1);
    xc_.setSize(nCells);
    dx_.setSize(nCells);
    cellOrder_.setSize(nCells, -1);
    cellProc_.setSize(nCells);
    xf_[0] = gLo[order[0]];
    forAll(order, i)
    {
        const label j = order[i];
        if (mag(gLo[j] - xf_[i]) > tol)
        {
            notOneD
            (
                "cells overlap or leave a gap along the column at "
              + Foam::name(xf_[i])
            );
        }
        xf_[i + 1] = gHi[j];
        dx_[i] = xf_[i + 1] - xf_[i];
        xc_[i] = 0.5*(xf_[i] + xf_[i + 1]);
        cellProc_[i] = gProc[j];
        if (gProc[j] == Pstream::myProcNo()) cellOrder_[i] = gCell[j];
    }

    h_.setSize(nCells + 1);
    h_[0] = xc_[0] - xf_[0];
    for (label k = 1; k < nCells; ++k)
    {
        h_[k] = xc_[k] - xc_[k - 1];
    }
    h_[nCells] = xf_[nCells] - xc_[nCells - 1];

    area_ = gSum(mesh.V())/(xf_[nCells] - xf_[0]);
    crossCentre_ = bb.centre();

    // Local faces in column order: internal faces, and the faces of
    // processor patches (whose upper cell is the one of this processor)
    columnIndex_.setSize(nLocal, -1);
    forAll(cellOrder_, i)
    {
        if (cellOrder_[i] >= 0) columnIndex_[cellOrder_[i]] = i;
    }
    const labelList& colOf = columnIndex_;
    faceOrder_.setSize(nCells + 1, -1);
    for (label facei = 0; facei < mesh.nInternalFaces(); ++facei)
    {
        const label a = colOf[mesh.faceOwner()[facei]];
        const label b = colOf[mesh.faceNeighbour()[facei]];
        if (mag(a - b) != 1)
        {
            notOneD("face " + Foam::name(facei) + " joins cells that are"
                " not neighbours along the column");
        }
        faceOrder_[max(a, b)] = facei;
    }

    const scalar dxMean = (xf_[nCells] - xf_[0])/nCells;
    uniform_ = (max(mag(dx_ - dxMean)) < 1e-10*dxMean);
    if (uniform_)
    {
        // Exact uniform centres make the O(1) look-up agree with them
        forAll(xc_, i) xc_[i] = xf_[0] + (i + 0.5)*dxMean;
        forAll(dx_, i) dx_[i] = dxMean;
        h_ = dxMean;
        h_[0] = h_[nCells] = 0.5*dxMean;
        rdx_ = 1/dxMean;
    }
    rh_ = 1/h_;
    dxMin_ = min(dx_);

    // Hat weight tables: adding the zero offset inside leaves
    // (x - xc_{k-1})/h_k exact
    wOffset_.setSize(nCells + 1, Zero);
    wOrigin_.setSize(nCells + 1, xf_[0]);
    wSlope_.setSize(nCells + 1, Zero);
    wOffset_[0] = 1;
    for (label k = 1; k < nCells; ++k)
    {
        wOrigin_[k] = xc_[k - 1];
        wSlope_[k] = rh_[k];
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::mppic1D::columnMesh::columnFace(const label facei) const
{
    const label i = columnIndex_[mesh_.faceOwner()[facei]];
    const scalar xFace = mesh_.faceCentres()[facei][axis_];
    return mag(xFace - xf_[i]) < mag(xFace - xf_[i + 1]) ? i : i + 1;
}


Foam::vector Foam::mppic1D::columnMesh::position(const scalar x) const
{
    vector p = crossCentre_;
    p[axis_] = x;
    return p;
}


// ************************************************************************* //
