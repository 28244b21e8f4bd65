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

Class
    Foam::mppic1D::columnMesh

Description
    The staggered 1D grid of the MP-PIC scheme, read off an OpenFOAM fvMesh
    that is one cell thick in two directions (blockMesh or gmshToFoam, cells
    in any order, uniform or graded along the column).

    In a parallel run every processor holds the geometry of the whole
    column (a few numbers per cell) and knows which processor holds each
    cell; cellOrder() maps column cells to the local mesh cells (-1 for
    cells of other processors).

    Cells are ordered along the column axis: cell i (0..N-1) has centre
    \f$ x_i \f$ and width \f$ \Delta x_i \f$; face k (0..N) lies between
    cells k-1 and k, faces 0 and N are the walls.  The face-centred
    nearest-neighbour functions \f$ T_{k} \f$ [17] split the column into
    N+1 segments: segment k is \f$ [x_{k-1}, x_k) \f$ for interior faces,
    segment 0 the half cell \f$ [x_{f,0}, x_0) \f$ and segment N the half
    cell \f$ [x_{N-1}, x_{f,N}] \f$.  On segment k the hat weights [23]
    are \f$ S_{k-1} = (x_k - x)/h_k \f$, \f$ S_k = 1 - S_{k-1} \f$ with
    \f$ h_k = x_k - x_{k-1} \f$; in the wall half cells the hat is folded
    into the wall cell (\f$ S = 1 \f$), so \f$ \sum_i S_i = 1 \f$ everywhere
    (doc/scheme.md sections 2 and 4.1).

SourceFiles
    columnMesh.C

\*---------------------------------------------------------------------------*/

#ifndef mppic1D_columnMesh_H
#define mppic1D_columnMesh_H

#include "fvMesh.H"
#include "parcelMotion.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace mppic1D
{

/*---------------------------------------------------------------------------*\
                         Class columnMesh Declaration
\*---------------------------------------------------------------------------*/

class columnMesh
{
    // Private Data

        //- The OpenFOAM mesh
        const fvMesh& mesh_;

        //- Column axis: 0, 1 or 2
        direction axis_;

        //- Unit vector along the column
        vector axisDir_;

        //- Mesh cell of column cell i (-1: on another processor)
        labelList cellOrder_;

        //- Processor holding column cell i
        labelList cellProc_;

        //- Column cell of local mesh cell c
        labelList columnIndex_;

        //- Internal mesh face of column face k (-1: none on this processor)
        labelList faceOrder_;

        //- Face positions, N+1
        scalarField xf_;

        //- Cell centres (midpoints of the faces), N
        scalarField xc_;

        //- Cell widths, N
        scalarField dx_;

        //- Segment lengths, N+1: h_0 and h_N are the wall half cells
        scalarField h_;

        //- Their inverses (the hat weights multiply, not divide)
        scalarField rh_;

        //- Hat weight of a graded column as w_k(x) = wOffset_k + (x -
        //  wOrigin_k) wSlope_k: (x - xc_{k-1})/h_k inside, 1 on segment 0,
        //  0 on segment N, with no branch
        scalarField wOffset_, wOrigin_, wSlope_;

        //- Cross-section area [m2]
        scalar area_;

        //- Cell centre of the cross-section (for parcel positions)
        vector crossCentre_;

        //- True when all widths agree to round-off: O(1) segment look-up
        bool uniform_;

        //- Inverse width of a uniform mesh
        scalar rdx_;

        //- Smallest cell width (the Courant numbers' of the log)
        scalar dxMin_;


    // Private Member Functions

        //- Stop with a FatalIOError naming the mesh files
        void notOneD(const string& why) const;


public:

    // Constructors

        //- Construct from an fvMesh; FatalIOError when it is not 1D
        explicit columnMesh(const fvMesh& mesh);


    // Member Functions

        // Access

            const fvMesh& mesh() const { return mesh_; }
            label nCells() const { return xc_.size(); }
            direction axis() const { return axis_; }
            const vector& axisDir() const { return axisDir_; }
            const labelList& cellOrder() const { return cellOrder_; }
            const labelList& cellProc() const { return cellProc_; }

            //- Column face k of a processor-patch face (lower face of the
            //  local cell when k equals its column index)
            label columnFace(const label facei) const;
            const labelList& faceOrder() const { return faceOrder_; }
            const scalarField& xf() const { return xf_; }
            const scalarField& xc() const { return xc_; }
            const scalarField& dx() const { return dx_; }
            const scalarField& h() const { return h_; }
            scalar area() const { return area_; }
            scalar xMin() const { return xf_[0]; }
            scalar xMax() const { return xf_[xf_.size() - 1]; }
            scalar length() const { return xMax() - xMin(); }
            bool uniform() const { return uniform_; }


            //- Inverse cell width of a uniform column
            scalar rdx() const { return rdx_; }

            //- Smallest cell width
            scalar dxMin() const { return dxMin_; }

            //- Position in space of axial coordinate x
            vector position(const scalar x) const;


        // Interpolation (inline, used per parcel)

            //- Segment of a uniform column from s = (x - xc_0)/dx
            static inline label uniformSegment(const scalar s, const label N);

            //- Upper hat weight of segment k of a uniform column from s
            static inline scalar uniformWeight
            (
                const scalar s,
                const label k,
                const label N
            );

            //- Segment k of x: the number of cell centres at or below x
            inline label segment(const scalar x) const;

            //- Hat weight w of the upper cell of segment k:
            //  S_k(x) = w, S_{k-1}(x) = 1 - w; w = 1 on segment 0 (all to
            //  cell 0) and 0 on segment N (all to cell N-1), so arrays
            //  padded with a ghost cell at each end need no branch
            inline scalar upperWeight(const label k, const scalar x) const;

            //- Column cell containing x (the upper one on a face)
            inline label cellOf(const scalar x) const;

            //- Reflect x (and v, with restitution e) at the walls
            inline void reflect(scalar& x, scalar& v, const scalar e) const;

            //- Reflect a position only
            inline scalar reflected(const scalar x) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace mppic1D
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "columnMeshI.H"

#endif

// ************************************************************************* //
