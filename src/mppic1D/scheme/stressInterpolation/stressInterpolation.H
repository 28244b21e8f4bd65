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
    Foam::mppic1D::stressInterpolation

Description
    How the solids-stress force reaches the parcels (doc/scheme.md section
    5.2), keyword stressInterpolation of constant/cloudProperties:
      - face: the paper's, the stress gradient across the parcel's own
        segment's face (in parcelForcing::acc);
      - sparse: also interpolated towards a neighbouring segment that
        holds less than half as many particles;
      - linear: always interpolated between the segments' midpoints;
      - filtered: a parcel in segment k feels the stress accelerations of
        faces k-1, k, k+1 with the weights ((1-g)/4, (1+g)/2, (1-g)/4)
        (g: filterResponse, the weights' response to the odd-even mode),
        each over a face volume fraction theta* between the parcels'
        deposit W on that face and the grid mean theta^ of its two cells,
        inside the implicit grid solve (block pentadiagonal; section 5.2.1).

    filtered reads filteredCoeffs (all optional):
    \table
        Property       | Description                          | Default
        filterResponse | g in [0, 1]; 1 is the paper's face force | 0.1
        selfForceCap   | c in [0, 1000]: the force of a lone parcel's own deposit
                         at most c times its weight less buoyancy   | 0.9
    \endtable

    With face, an empty segment between occupied ones leaves its two cells
    uncoupled; gaps() counts such segments across which the stress jumps,
    and warnGaps() warns of them at a write.

SourceFiles
    stressInterpolation.C

\*---------------------------------------------------------------------------*/

#ifndef mppic1D_stressInterpolation_H
#define mppic1D_stressInterpolation_H

#include "columnMesh.H"
#include "parcelForcing.H"
#include "dictionary.H"
#include "Enum.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace mppic1D
{

/*---------------------------------------------------------------------------*\
                     Class stressInterpolation Declaration
\*---------------------------------------------------------------------------*/

class stressInterpolation
{
public:

    enum class method { face, sparse, linear, filtered };
    static const Enum<method> methodNames;


private:

    // Private Data

        //- File of the keyword (for the warning)
        const fileName dictPath_;

        const method method_;

        //- filtered: g of the face weights and the self-force cap c
        scalar filterResponse_;
        scalar selfForceCap_;


    // Private Member Functions

        //- stressInterpolation of dict (FatalIOError on an unknown name)
        static method read(const dictionary& dict);


public:

    // Constructors

        //- Read stressInterpolation (default face) of constant/cloudProperties
        explicit stressInterpolation(const dictionary& cloudDict);


    // Member Functions

        method type() const { return method_; }

        //- True when the stress acceleration varies within the segments
        //  (a stress model, and sparse or linear)
        bool interpolates(const bool stressActive) const
        {
            return
                stressActive
             && (method_ == method::sparse || method_ == method::linear);
        }

        //- True when the stress force is filtered over three faces inside
        //  the grid solve (a stress model, and filtered)
        bool filters(const bool stressActive) const
        {
            return stressActive && method_ == method::filtered;
        }

        //- The weights of segment k (1 .. N-1) on faces k-1, k, k+1:
        //  ((1-g)/4, (1+g)/2, (1-g)/4), those beyond face 1 or N-1 folded
        //  onto it
        void segmentWeights(const label k, const label N, scalar w[3]) const;

        //- filtered: 1/theta* per face (0 at the walls and where both
        //  theta_W and theta^ are 0), from the segment volumes V_k at x~
        //  [27b], theta at x~ [40], the gas density per cell (padded with
        //  a ghost at each end) and the stress slope G0 of the dilute limit
        void inverseThetaStar
        (
            const columnMesh& column,
            const scalarField& segmentVolume,
            const scalarField& thetaTilde,
            const scalarField& rhoGPadded,
            const scalar G0,
            const scalar rhoS,
            const scalar gx,
            scalarField& inv
        ) const;

        //- forcing.accLo and accHi from the stress tau~ of the solve,
        //  theta_f [27b] per face and theta^n per cell
        void interpolate
        (
            const columnMesh& column,
            const scalarField& thetaF,
            const scalarField& theta,
            const scalarField& tauTilde,
            const scalar rhoS,
            parcelForcing& forcing
        ) const;

        //- Empty segments between occupied ones across which the stress
        //  jumps by more than a tenth of the weight a segment of its
        //  cells' mean theta would put on it (weightPerTheta: rho_s |gx|)
        static label gaps
        (
            const columnMesh& column,
            const scalarField& thetaF,
            const scalarField& theta,
            const scalarField& tauTilde,
            const scalar weightPerTheta
        );

        //- Warn at a write of five or more gaps, with the face force
        void warnGaps
        (
            const columnMesh& column,
            const scalarField& thetaF,
            const scalarField& theta,
            const scalarField& tauTilde,
            const scalar weightPerTheta
        ) const;
};


} // End namespace mppic1D
} // End namespace Foam

#endif

// ************************************************************************* //
