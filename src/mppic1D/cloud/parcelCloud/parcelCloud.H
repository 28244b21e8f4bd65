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
    Foam::mppic1D::parcelCloud

Description
    The particles of the column: the species, the parcels (parcelArrays),
    their volume fraction theta^n [23], the particle-phase submodels (drag
    [6], solids stress [7], collision damping) and the two parcel stages
    of a step
    (doc/scheme.md sections 3.2, 3.4, 3.6 and 6):

    -# formSums: the provisional positions x~ [24], the drag D_p there
       [31]-[33], and the parcel sums the grid system takes (parcelSums:
       theta(x~) [40] and the face sums of [A1]-[A6], [27b]);
    -# move: the parcel update [35] and [19], reflected at the walls and
       at the inlets and reflecting outlets, theta^{n+1} [23], then the
       collision damping (dampingModel) where the case has one.

    At an outlet whose particles leave (columnEnds, doc/scheme.md section
    4.5) a provisional x~ beyond the face is not reflected (it sums in the
    end cell, S = 1 there), and a parcel whose x^{n+1} lies beyond it is
    removed: the parcels, particles and mass that left are summed over the
    processors, logged and written at each write time to
    <time>/uniform/particlesLeft (a restart continues them), so that
    inside + left = initial exactly. Such a case takes the two passes (the
    fused pass keeps its parcels).

    Either as two passes over the parcels (sums, then move), or fused (one
    pass a step, fusedParcelPass): where D depends on the species and the
    cell only and each species has one radius, the move of step n also
    sums the parcels at the x~ of step n + 1 (doc/scheme.md section 6.2).
    Where D depends on the slip velocity or the radii vary within a
    species, D at the next x~ takes the theta^{n+1} and rho_G^{n+1} of all
    parcels: the fused pass's kernels then evaluate the drag per parcel in
    two passes, the sums and the move, each a vector loop a chunk; the
    sums keep each parcel's D for the move.

Usage
    constant/cloudProperties: the keywords of mppicColumn.H that describe
    the particles (cloudName, rho, restitution, sortInterval,
    fusedParcelPass, species, drag, solidsStress, damping, injection).

SourceFiles
    parcelCloud.C
    parcelCloudInject.C
    parcelCloudSums.C
    parcelCloudMove.C
    parcelCloudFused.C
    parcelCloudIO.C

\*---------------------------------------------------------------------------*/

#ifndef mppic1D_parcelCloud_H
#define mppic1D_parcelCloud_H

#include "columnMesh.H"
#include "parcelArrays.H"
#include "particleSpecies.H"
#include "dragModel.H"
#include "solidsStressModel.H"
#include "dampingModel.H"
#include "fusedParcelKernel.H"
#include "simdKernels.H"
#include "parcelSums.H"
#include "parcelForcing.H"
#include "columnGas.H"
#include "columnEnds.H"

#include <functional>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace mppic1D
{

/*---------------------------------------------------------------------------*\
                         Class parcelCloud Declaration
\*---------------------------------------------------------------------------*/

class parcelCloud
{
public:

    //- Parcels evaluated per drag-model call
    static const label chunkSize = fusedParcelKernel::maxChunk;


private:

    // Private Data

        const columnMesh& column_;

        //- constant/cloudProperties
        const dictionary& dict_;

        //- Name of the cloud (its lagrangian/ folder)
        const word name_;

        //- Particle material density rho_s [kg/m3]
        const scalar rhoS_;

        //- Wall restitution coefficient e
        const scalar restitution_;

        //- Where parcels reflect: the end faces x_min, x_max, or -/+GREAT
        //  at an end the parcels leave through
        scalar reflectLo_, reflectHi_;

        //- True when parcels can leave through an end
        const bool leaving_;

        //- Parcels, particles and their mass [kg] that have left the
        //  column (over all processors)
        scalar leftParcels_, leftParticles_, leftMass_;

        //- Steps between sorts of the parcels along the column (0: never)
        const label sortInterval_;

        //- fusedParcelPass as asked for in cloudProperties
        const bool fusedRequested_;

        //- Gravity along the column axis (signed, negative down) [m/s2]
        const scalar gx_;

        //- Species
        PtrList<particleSpecies> species_;

        //- Drag [6], solids stress [7] and collision damping
        autoPtr<dragModel> drag_;
        autoPtr<solidsStressModel> stress_;
        autoPtr<dampingModel> damping_;

        //- dragVoidFraction of cloudDict, default upwind (FatalIOError on
        //  another value)
        static bool readDragVoidFraction(const dictionary& cloudDict);

        //- dragVoidFraction interpolated: the drag's void-fraction factors
        //  at x~ interpolated between the cells of its segment (hat
        //  weights) in place of the upwind cell's [33]
        const bool interpolatedEps_;

        //- The parcels
        parcelArrays parcels_;

        //- Particle volume fraction theta^n [23], per cell
        scalarField theta_;

        //- Largest parcel speed after the last step [m/s] (GREAT before
        //  the first: a bound on every parcel's speed, which
        //  fusedParcelKernel takes)
        scalar maxParcelSpeed_;

        //- Time step of the last formSums (provisional's)
        scalar dt_;


        // Work arrays of the parcel stages

            //- Parcel volume per cell, padded by a ghost at each end
            //  (index = cell + 1): at x~ in formSums, at x^{n+1} in move
            scalarField padTheta_;

            //- eps = 1 - theta^n per cell, padded: the drag's [33]
            scalarField padEps_;

            //- Per face: sum vol_p D_p b_p v_p, from which [A2] and [A6]
            //  follow (completeSums)
            scalarField volumeDBV_;


        // Fused parcel pass (parcelCloudFused.C)

            //- True when the step makes one pass over the parcels
            bool fused_;

            //- True when the parcel stages take the vector kernels with
            //  the drag per parcel (simdKernels::provisional and
            //  moveDragged): the drag depends on the slip velocity, or the
            //  radii vary within a species, on a uniform column. Two
            //  passes a step, sums then move: D at the next x~ takes
            //  theta^{n+1} [33] and rho_G^{n+1} [31] of all parcels
            bool perParcelDrag_;

            //- With perParcelDrag_ where the move does not form D again
            //  (moveFormsDrag): each parcel's D [6] at its x~, formed by
            //  draggedSums for the move of the same step; otherwise empty
            scalarField parcelD_;

            //- With perParcelDrag_: per chunk of chunkSize parcels the
            //  range kMin, kMax of the segments of its x~ that draggedSums
            //  found, for the move of the same step (a chunk in one
            //  segment need not locate its x~ again)
            labelList chunkRange_;

            //- True when nParticle is read per parcel (it varies within
            //  a species; parcelArrays then holds it per parcel on every
            //  processor); otherwise speciesVolume_ holds each parcel's
            bool perParcelNumber_;

            //- Per species: the parcels' radius (as stored, single
            //  precision) and particle volume of a parcel
            scalarList speciesRadius_, speciesVolume_;

            //- Per segment and species, for the next step's x~: parcel
            //  volume and volume times velocity, for v > 0 and v <= 0
            //  (which selects the upwind cell [33] of the drag)
            scalarField nextSums_;

            //- theta at the next step's x~, padded
            scalarField nextPadTheta_;

            //- True when nextSums_ hold the current parcels at time step
            //  nextSumsDt_
            bool nextSumsValid_;
            scalar nextSumsDt_;

            //- Per chunk of parcels, fusedParcelKernel's code of the next
            //  x~ (its segments and species; -1: more than two segments or
            //  species), valid while the parcels keep their order
            labelList chunkCodes_;
            bool chunkCodesValid_;

            //- Parcels per chunk of the fused pass and of theta's sums
            //  (volumeFraction): chunkSize, or fewer for a fused pass with
            //  few parcels a cell (selectParcelPass)
            label chunk_;

            //- Per species and padded cell: 1/(1 + dt D), D/(1 + dt D) and
            //  dt D/(1 + dt D)
            scalarField dragB_, dragDb_, dragDtDb_;

            //- fusedSums' input to the drag model, one parcel per padded
            //  cell: radius, slip (zero), cell; and its D
            List<float> cellRadius_;
            scalarField cellSlip_, cellD_;
            labelList cellIndex_;

            //- [35] as v^{n+1} = B v^n + A, per species, segment and sign
            //  of v^n (fusedParcelKernel::inputs)
            scalarField dragBv_, dragA_;

            //- formWeightSums' count of wanted segments up to each (work
            //  space kept across steps: none allocated a step)
            mutable labelList wantedSegments_;

            //- Chunks the fused pass moved, and those it moved in one loop
            //  (fusedParcelKernel::moveInLanes): how well sorted the
            //  parcels are
            scalar chunksMoved_, chunksInLanes_;


    // Private Member Functions

        //- Read this processor's parcels of the start time (io: the
        //  IOobject of a parcel file by name)
        void readParcels(const std::function<IOobject(const word&)>& io);

        //- theta^{n+1} of the parcel move from padTheta_, after the
        //  transfer of parcels between processors where one is due
        void finishMove();

        //- Whether this step sends parcels to the owners of their cells:
        //  in parallel, at the steps that write (the sums are over all
        //  processors, so between writes a parcel may stay where it is)
        bool transferDue() const
        {
            return Pstream::parRun() && column_.mesh().time().writeTime();
        }


        // Two passes (parcelCloudSums.C, parcelCloudMove.C)

            //- With perParcelDrag_: whether draggedMove forms each D again
            //  from the drag law instead of reading parcelD_: without the
            //  Re term, with dragVoidFraction interpolated and the radius
            //  held per species (D is then D_s of the species times the
            //  factor of the segment's cells at the weight of x~, which the
            //  move locates anyway; with the Re term, whose Newton steps
            //  cost more than reading D, or radii per parcel, D is kept)
            bool moveFormsDrag() const;

            //- The drag law and the gas state at n [31]-[33] of the drag
            //  per parcel in the vector kernels
            simdKernels::dragInputs kernelDrag
            (
                const columnGas& gas,
                const scalar dt
            ) const;

            //- Segment of x~ [24], hat weight, and D_p [6] of m parcels,
            //  with the gas state at n
            void provisionalChunk
            (
                const columnGas& gas,
                const label m,
                const scalar* x,
                const scalar* v,
                const float* r,
                const scalar dt,
                label* k,
                scalar* w,
                scalar* D
            ) const;

            //- Segment of x~ [24] and hat weight of m parcels in the
            //  vector kernels, without the drag: the passes after
            //  draggedSums, which take the D_p it kept (parcelD_) or form
            //  it again at that segment and weight
            void locateKept
            (
                const fusedParcelKernel& kernel,
                const label m,
                const scalar* x,
                const scalar* v,
                const scalar dt,
                label* k,
                scalar* w
            ) const;

            //- Parcel sums at the provisional positions
            void twoPassSums
            (
                const columnGas& gas,
                const scalar dt,
                parcelSums& sums
            );

            //- Wall half cells, [A2] and [A6], processor sums and theta(x~)
            //  from the face sums of either parcel pass
            void completeSums(const scalar dt, parcelSums& sums);

            //- Final parcel update into padTheta_ (theta^{n+1})
            void twoPassMove
            (
                const columnGas& gas,
                const scalar dt,
                const parcelForcing& forcing
            );

            //- Whether every parcel has one volume, speciesVolume_[0] (one
            //  species, one radius and nParticle)
            bool oneParcelVolume() const
            {
                return
                    species_.size() == 1 && !perParcelNumber_
                 && !parcels_.radiusPerParcel();
            }

            //- Volumes of parcels p0 .. p0 + m - 1 (parcelArrays::volume),
            //  without reading the parcels where all share one
            void parcelVolumes
            (
                const label p0,
                const label m,
                scalar* vol
            ) const;

            //- Whether the weight pass skips the chunks and blocks of
            //  parcels that lie in no wanted segment (the default;
            //  MPPIC_WEIGHT_SKIP=off: not, for the tests; another value
            //  stops with a FatalError)
            static bool weightSkips();

            //- The sums of the drag per parcel in the vector kernels
            //  (simdKernels::dragSums) on a uniform column, in runs of one
            //  segment: of vol, vol b, vol D b and vol D b v into face[0]
            //  .. face[3] (each null: not summed), of theta(x~) [40] into
            //  pad (null: not summed), with weights those of
            //  formWeightSums into face[4] .. face[7]; each parcel's D
            //  into keptD (null: not kept); with wanted (per segment 0 ..
            //  N, the count of wanted segments up to and including it) a
            //  chunk, or a block of 32 parcels of it, is skipped whose x~
            //  all lie in segments none of which is wanted
            void kernelSums
            (
                const columnGas& gas,
                const scalar dt,
                const bool weights,
                const scalar beta,
                scalarField* const face[8],
                scalar* pad,
                scalar* keptD,
                const labelList* wanted = nullptr,
                label* ranges = nullptr
            ) const;

            //- twoPassSums in the vector kernels (perParcelDrag_): the
            //  face sums in lanes, each parcel's D kept for the move; with
            //  weights those of formWeightSums too, in the same lanes
            void draggedSums
            (
                const columnGas& gas,
                const scalar dt,
                const bool weights,
                const scalar beta,
                parcelSums& sums
            );

            //- The sums of stressInterpolation conservative by a pass of
            //  their own (the fused pass, the two passes): vol_p and
            //  vol_p b_p times each parcel's weights on its segment's
            //  lower and upper neighbouring face (narrow hat share beta;
            //  section 5.2.2); in the vector kernels (kernelSums) where
            //  they run; only for the segments whose denser cell has
            //  theta^n below weightsBelow (a chunk, or a block of 32
            //  parcels of it, none of whose x~ can lie in one is skipped)
            void formWeightSums
            (
                const columnGas& gas,
                const scalar dt,
                const scalar beta,
                const scalar weightsBelow,
                parcelSums& sums
            ) const;

            //- The sums of formWeightSums sized and zero, and the end
            //  faces' zeroed and all summed over the processors after them
            void startWeightSums(parcelSums& sums) const;
            void completeWeightSums(parcelSums& sums) const;

            //- twoPassMove in the vector kernels (perParcelDrag_), with the
            //  D of draggedSums (kept, or formed again: moveFormsDrag)
            void draggedMove
            (
                const columnGas& gas,
                const scalar dt,
                const parcelForcing& forcing
            );


        // Fused pass (parcelCloudFused.C): the move of step n also sums
        // the parcels at the x~ of step n + 1, by species, segment and
        // sign of v, which are all the face sums need when D is per
        // species and cell

            //- Sort key of parcel p: segment, then species
            label sortKey(const label p) const
            {
                return
                    column_.segment(parcels_.x()[p])*species_.size()
                  + parcels_.typeId()[p];
            }

            //- Sort keys of all parcels
            void sortKeys(labelList& key) const;

            //- True when the parcels are in the order of their keys, but
            //  for a few (at most one per hundred chunks)
            bool sorted() const;

            //- One pass over the parcels: with Move (forcing given) the
            //  final update [35] and [19] and theta^{n+1} into padTheta_,
            //  then the sums at the next x~; without, the sums only (first
            //  step, after a restart or transfer, or a changed time step)
            template<bool Move, bool MultiSpecies, bool PerParcelNumber>
            void fusedPass(const scalar dt, const parcelForcing* forcing);

            //- Dispatch to the instance of fusedPass
            void fusedPass(const scalar dt, const parcelForcing* forcing);

            //- Drag tables and face sums from nextSums_
            void fusedSums
            (
                const columnGas& gas,
                const scalar dt,
                parcelSums& sums
            );


public:

    // Constructors

        //- Construct on the column from constant/cloudProperties (whose
        //  keywords the caller has checked), with the gas's dictionary
        //  (the drag's viscosity), the column's ends and the axial gravity
        //  gx
        parcelCloud
        (
            const columnMesh& column,
            const dictionary& cloudDict,
            const dictionary& gasDict,
            const columnEnds& ends,
            const scalar gx
        );

        parcelCloud(const parcelCloud&) = delete;


    // Member Functions

        // Access

            const word& name() const { return name_; }
            const dictionary& dict() const { return dict_; }
            scalar rhoS() const { return rhoS_; }
            scalar gx() const { return gx_; }
            const PtrList<particleSpecies>& species() const
            {
                return species_;
            }
            const dragModel& drag() const { return drag_(); }
            const solidsStressModel& stress() const { return stress_(); }
            const dampingModel& damping() const { return damping_(); }
            const parcelArrays& parcels() const { return parcels_; }
            const scalarField& theta() const { return theta_; }

            //- dragVoidFraction interpolated (else upwind, the paper's [33])
            bool interpolatedEps() const { return interpolatedEps_; }
            scalar maxParcelSpeed() const { return maxParcelSpeed_; }
            scalar chunksMoved() const { return chunksMoved_; }
            scalar chunksInLanes() const { return chunksInLanes_; }

            //- Parcels, particles and mass [kg] that have left the column
            scalar leftParcels() const { return leftParcels_; }
            scalar leftParticles() const { return leftParticles_; }
            scalar leftMass() const { return leftMass_; }

            //- Real particles and parcels over all processors
            scalar totalParticles() const;
            label totalParcels() const;

            //- theta [23] of the parcels' positions into theta
            void volumeFraction(scalarField& theta) const;

            //- Per-species volume fractions
            void speciesVolumeFractions(PtrList<scalarField>& thetas) const;

            //- Segments of x~ and drag functions D_p of parcels at x, v
            //  with the gas state at n of the last step (the values that
            //  step used when x, v are the parcels' x^n, v^n)
            void provisional
            (
                const columnGas& gas,
                const scalarField& x,
                const scalarField& v,
                labelList& seg,
                scalarField& D
            ) const;


        // Initial state (parcelCloudInject.C, parcelCloudIO.C)

            //- Place the parcels of the injection dictionary
            void inject();

            //- Fail on theta >= alphaPacked, naming the dictionary
            void checkInitialPacking() const;

            //- Read the parcels of the start time; false if no processor
            //  has parcels there
            bool readRestart();

            //- theta^n from the parcels as they are held (start, restart);
            //  the fused pass's sums are formed again
            void updateTheta();

            //- Decide whether the pass can be fused, from the drag model
            //  and the parcels, and the chunks of the pass: before theta
            //  is summed (updateTheta sums it in those chunks)
            void selectParcelPass();

            //- Log the parcel pass, storage and loops
            void logParcelPass() const;


        // Stages of a step

            //- Before the sums of a step: the fused pass's sums at x~ where
            //  the last move formed none (first step, restart, transfer,
            //  new time step), and the sort along the column when due
            void prepareStep(const scalar dt);

            //- Drag at n [6], [33] and the parcel sums at x~ [24], [40],
            //  [A1]-[A6], with the gas state at n; with weights
            //  (stressInterpolation conservative) also the sums of vol_p
            //  and vol_p b_p times each parcel's weights on its segment's
            //  lower and upper neighbouring face (narrow hat share beta;
            //  section 5.2.2), over all processors, for the segments whose
            //  denser cell has theta^n below weightsBelow (denseAbove: the
            //  others feel the filtered weights alone, their weight sums
            //  multiplied by 0, and are left 0)
            void formSums
            (
                const columnGas& gas,
                const scalar dt,
                parcelSums& sums,
                const bool weights,
                const scalar beta,
                const scalar weightsBelow
            );

            //- Parcel update [35], [19] with the grid solve's forcing,
            //  theta^{n+1}, and the collision damping where there is one
            void move
            (
                const columnGas& gas,
                const scalar dt,
                const parcelForcing& forcing
            );


        // Output

            //- Write the parcels of the current time in lagrangian/<name>/
            //  and, where parcels can leave, those that have left in
            //  uniform/particlesLeft
            void writeParcels() const;
};


} // End namespace mppic1D
} // End namespace Foam

#endif

// ************************************************************************* //
