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
        inside the implicit grid solve (block pentadiagonal; section 5.2.1);
      - conservative (the default): the filtered weights over the
        parcels' deposit W on each face alone (theta* = theta_W: the stress
        force conserves the particles' momentum, and a lone parcel feels
        none of its own deposit), g close to 1 (nearly the face force)
        where the parcels are at rest or slow, g small where they stream
        through the grid, relaxing to their drag over a good part of a
        segment (the odd-even mode of a fine grid, section 5.2.3); where
        the segment's cells are dilute the weights follow each parcel's
        position, so that the force is continuous along the column and a
        lone parcel has a place of rest (section 5.2.2).

    filtered reads filteredCoeffs (all optional):
    \table
        Property       | Description                          | Default
        filterResponse | g in [0, 1]; 1 is the paper's face force | 0.1
        selfForceCap   | c in [0, 1000]: the force of a lone parcel's own deposit
                         at most c times its weight less buoyancy   | 0.9
    \endtable

    conservative reads conservativeCoeffs (all optional):
    \table
        Property       | Description                          | Default
        filterResponse | g of the weights where the parcels do not stream | 0.9
        streamingResponse | g where they stream                 | 0.1
        streamingBelow | l/h up to which a segment's parcels do not stream:
                         l = |v|/D, the distance they travel in a drag
                         relaxation time, h the segment length | 0.1
        streamingAbove | l/h from which they stream (linear between; the
                         share fades out as dt D goes from 1/2 to 1) | 0.2
        narrowWeight   | beta in [0, 1]: the position-dependent weights are
                         beta times the narrow hat (linear between the
                         neighbouring faces) plus 1 - beta times the wide
                         hat (over three faces)                 | 0.5
        diluteBelow    | theta^n of a segment's denser cell up to which its
                         weights are position-dependent alone   | 0.02
        denseAbove     | theta^n from which they are the filtered ones alone
                         (linear between)                       | 0.1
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
#include "parcelSums.H"
#include "dictionary.H"
#include "Enum.H"
#include "FixedList.H"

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

    enum class method { face, sparse, linear, filtered, conservative };
    static const Enum<method> methodNames;


private:

    // Private Data

        //- File of the keyword (for the warning)
        const fileName dictPath_;

        const method method_;

        //- filtered: g of the face weights and the self-force cap c
        scalar filterResponse_;
        scalar selfForceCap_;

        //- conservative: the narrow hat's share beta of the
        //  position-dependent weights
        scalar narrowWeight_;

        //- conservative: theta^n range over which the position-dependent
        //  weights give way to the filtered ones (diluteBelow, denseAbove)
        scalar diluteRange_[2];

        //- conservative: g where the parcels stream, and the range of l/h
        //  over which they come to (streamingBelow, streamingAbove)
        scalar streamingResponse_;
        scalar streamingRange_[2];

        //- Work space of inverseThetaStar: the deposit per face (kept,
        //  so that a step allocates none)
        mutable scalarField deposit_;


    // Private Member Functions

        //- stressInterpolation of dict (FatalIOError on an unknown name)
        static method read(const dictionary& dict);


public:

    // Constructors

        //- Read stressInterpolation (default conservative) of
        //  constant/cloudProperties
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
        //  the grid solve (a stress model, and filtered or conservative)
        bool filters(const bool stressActive) const
        {
            return
                stressActive
             && (
                    method_ == method::filtered
                 || method_ == method::conservative
                );
        }

        //- True when the parcels' weights on the three faces may follow
        //  their positions (a stress model, and conservative): the parcel
        //  sums then include parcelSums' volumeLo .. volumeBHi
        bool perParcel(const bool stressActive) const
        {
            return stressActive && method_ == method::conservative;
        }

        //- conservative: beta of parcelForcing::faceWeights
        scalar narrowWeight() const { return narrowWeight_; }

        //- conservative: the theta^n from which a segment's weights are the
        //  filtered ones alone (diluteShare 0)
        scalar denseAbove() const { return diluteRange_[1]; }

        //- conservative: the share s_k of the position-dependent weights in
        //  segment k, from the larger theta^n of its two cells: 1 up to
        //  diluteBelow, 0 from denseAbove, linear between (the filtered
        //  weights take 1 - s_k)
        scalar diluteShare(const scalar thetaMax) const
        {
            if (thetaMax <= diluteRange_[0]) return 1;
            if (thetaMax >= diluteRange_[1]) return 0;
            return
                (diluteRange_[1] - thetaMax)
               /(diluteRange_[1] - diluteRange_[0]);
        }

        //- conservative: the filter response g_k of segment k (1 .. N-1)
        //  from its parcel sums at x~ and the time step: filterResponse
        //  where the parcels do not stream, streamingResponse where they
        //  do (section 5.2.3)
        void responses
        (
            const columnMesh& column,
            const parcelSums& sums,
            const scalar dt,
            scalarField& response
        ) const;

        //- conservative: per segment k (1 .. N-1, 0 and N left 0) and face
        //  k+o (o = -1, 0, 1 at index o + 1), from the parcel sums: the
        //  particle volume of the segment that feels face k+o's stress
        //  acceleration (shareV) and its drag-weighted part sum vol b
        //  (shareB), folded onto face 1 and N-1 where they would reach
        //  beyond; theta^n per cell gives the diluteShare, response the
        //  segments' filter responses
        void faceShares
        (
            const label N,
            const parcelSums& sums,
            const scalarField& theta,
            const scalarField& response,
            List<FixedList<scalar, 3>>& shareV,
            List<FixedList<scalar, 3>>& shareB
        ) const;

        //- Add the stress accelerations aS of the faces (1 .. N-1) to the
        //  forcing of every segment (the end half segments 0 and N as
        //  segments 1 and N-1 at their end cell's centre): filtered per
        //  segment, conservative also through accLo and accHi, given theta^n
        //  per cell (diluteShare) and the segments' filter responses
        //  (conservative; unused otherwise)
        void addStressForce
        (
            const label N,
            const scalarField& aS,
            const scalarField& theta,
            const scalarField& response,
            parcelForcing& forcing
        ) const;

        //- The weights of segment k (1 .. N-1) on faces k-1, k, k+1:
        //  ((1-g)/4, (1+g)/2, (1-g)/4), those beyond face 1 or N-1 folded
        //  onto it; g the filter response (filterResponse by default)
        void segmentWeights
        (
            const label k,
            const label N,
            scalar w[3],
            const scalar g
        ) const
        {
            // A weight on a face beyond the first or last interior face
            // goes to that face, so the weights of every segment add up
            // to 1 (inline: the grid's loops call it per segment)
            const scalar w3[3] = {0.25*(1 - g), 0.5*(1 + g), 0.25*(1 - g)};
            w[0] = w[1] = w[2] = 0;
            for (label o = -1; o <= 1; ++o)
            {
                const label j = min(max(k + o, label(1)), N - 1);
                w[j - k + 1] += w3[o + 1];
            }
        }

        void segmentWeights(const label k, const label N, scalar w[3]) const
        {
            segmentWeights(k, N, w, filterResponse_);
        }

        //- filtered: 1/theta* per face (0 at the walls and where both
        //  theta_W and theta^ are 0), from the segment volumes V_k at x~
        //  [27b] (filtered) or their face shares (faceShares,
        //  conservative), theta at x~ [40], the gas
        //  density per cell (padded with a ghost at each end) and the
        //  stress slope G0 of the dilute limit; conservative: 1/theta_W
        //  alone
        void inverseThetaStar
        (
            const columnMesh& column,
            const scalarField& segmentVolume,
            const List<FixedList<scalar, 3>>& shareV,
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
