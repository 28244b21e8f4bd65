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
    Foam::mppic1D::mppicColumn

Description
    The 1D MP-PIC model of Andrews & O'Rourke (1996): a gas on the staggered
    column grid and a cloud of parcels, advanced together by the paper's
    implicit scheme (doc/scheme.md section 3), one step per evolve():

    -# provisional positions \f$ \tilde x = x^n + v^n \Delta t \f$ [24];
    -# grid state at n: \f$ p^n \f$ [22], \f$ \tau^n \f$ [7] from
       \f$ \theta^n \f$ [23]; drag \f$ D_p \f$ [6] at \f$ \tilde x \f$
       from [31]-[33];
    -# parcel sums at \f$ \tilde x \f$: the face coefficients A..F
       [A1]-[A6], \f$ \theta_{i+1/2} \f$ [27b] and
       \f$ \theta_i(\tilde x) \f$;
    -# the grid system of [14], [36], [39], [42] for
       \f$ (\epsilon\rho_G)^{n+1} \f$ and \f$ \tilde\theta \f$, linear
       through [21] and [26], solved directly (blockTridiagonal2);
    -# parcel velocities [35] and positions [19], reflected at the walls.

    Terms a case switches off are skipped, not computed as zeros: drag
    (none), solids stress (none), gas (equationOfState none).

Usage
    constant/cloudProperties:
    \table
        Property     | Description                        | Required | Default
        cloudName    | name of the lagrangian/ folder     | no  | particles
        rho          | particle material density [kg/m3]  | yes |
        restitution  | wall restitution coefficient e     | no  | 0
        sortInterval | steps between sorts of the parcels along the
                       column (speed only; 0 never), integer | no | 20
        stressIterations | re-linearisations of the solids stress
                       about theta~ per step (0: the paper's [26]),
                       integer in [0, 100]                 | no | 0
        packingTolerance | the run stops when theta exceeds
                       alphaPacked (1 + packingTolerance) | no | 0.02
        stressInterpolation | solids-stress force on a parcel: face (the
                       paper: the gradient across its own segment's face),
                       sparse (blends in the next segment's where that
                       holds less than half as many particles) or linear
                       (always blends) | no | face
        fusedParcelPass | one pass over the parcels per step where the
                       drag depends on the species and cell only and
                       each species has one radius (speed only) | no | true
        species      | dictionary of particleSpecies      | yes |
        drag         | dragModel dictionary               | yes |
        solidsStress | solidsStressModel dictionary       | yes |
        injection    | dictionary of initial parcel sets  | yes |
    \endtable
    Each injection set:
    \table
        Property  | Description                          | Required | Default
        species   | species name                         | yes |
        nParcels  | number of parcels, integer > 0       | yes |
        start     | lower end of the interval [m]        | yes |
        end       | upper end of the interval [m]        | yes |
        nParticle | real particles per parcel            | either |
        alpha     | volume fraction the set gives its interval | or |
                    (exactly one of nParticle and alpha)
        velocity  | initial parcel velocity, Function1 of x | no | 0
        radiusRange | (rMin rMax): radii spread over a narrow size
                      distribution instead of the species radius | no |
    \endtable
    Parcels are spaced uniformly: \f$ x_j = start + (j + 1/2)(end -
    start)/nParcels \f$. The names of the species and of the injection sets
    are the user's; the sets' velocity and the gas's initialVelocity are
    Function1 entries (velocity 0.1; velocity constant 0.1; velocity table
    (...); velocity sine; with velocityCoeffs { ... }; or velocity { type
    sine; ... }).

    constant/gasProperties:
    \table
        Property        | Description                    | Required | Default
        equationOfState | gasStateModel dictionary       | yes |
        mu              | gas viscosity [Pa s] (for drag) | with drag |
        initialVelocity | gas velocity, Function1 of x   | no | 0
    \endtable

    constant/g: gravity, as uniformDimensionedVectorField; its component
    along the column axis is used.

    Each dictionary takes the keywords above only (a submodel's: type and
    those of its header), and a keyword it does not take stops the run
    (checkKeywords of checkedRead.H): a misspelt keyword is never ignored.
    #include, #inputMode and $ expansions work as everywhere in OpenFOAM;
    an entry that only serves $ expansions is removed after use with
    #remove (tutorials/tertiarySettling).

SourceFiles
    mppicColumn.C
    mppicColumnInitialise.C
    mppicColumnStep.C
    mppicColumnIO.C
    mppicColumnParallel.C
    mppicColumnFused.C

\*---------------------------------------------------------------------------*/

#ifndef mppic1D_mppicColumn_H
#define mppic1D_mppicColumn_H

#include "columnMesh.H"
#include "parcelArrays.H"
#include "particleSpecies.H"
#include "dragModel.H"
#include "solidsStressModel.H"
#include "gasStateModel.H"
#include "blockTridiagonal2.H"
#include "fusedParcelKernel.H"
#include "IOdictionary.H"
#include "Enum.H"
#include "volFields.H"
#include "surfaceFields.H"

#include <functional>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace mppic1D
{

/*---------------------------------------------------------------------------*\
                         Class mppicColumn Declaration
\*---------------------------------------------------------------------------*/

class mppicColumn
{
public:

    //- Parcels evaluated per drag-model call
    static const label chunkSize = fusedParcelKernel::maxChunk;


private:

    // Private Data

        //- The column grid
        const columnMesh column_;

        //- constant/cloudProperties
        const IOdictionary cloudDict_;

        //- constant/gasProperties
        const IOdictionary gasDict_;

        //- Name of the cloud (its lagrangian/ folder)
        const word cloudName_;

        //- Particle material density [kg/m3]
        const scalar rhoS_;

        //- Wall restitution coefficient
        const scalar restitution_;

        //- Steps between sorts of the parcels along the column (0: never)
        const label sortInterval_;

        //- Newton iterations on the solids stress per step (0: the
        //  paper's linearisation about theta^n only)
        const label stressIterations_;

        //- Relative excess of theta over alphaPacked that stops the run
        const scalar packingTolerance_;

        //- fusedParcelPass as asked for in cloudProperties
        const bool fusedRequested_;

        //- How the solids-stress force reaches the parcels
        enum class stressForce { face, sparse, linear };
        static const Enum<stressForce> stressForceNames_;
        const stressForce stressForce_;

        //- Gravity along the column axis (signed, negative down) [m/s2]
        scalar gx_;

        //- Species
        PtrList<particleSpecies> species_;

        //- Submodels
        autoPtr<gasStateModel> gas_;
        autoPtr<dragModel> drag_;
        autoPtr<solidsStressModel> stress_;

        //- The parcels
        parcelArrays parcels_;


        // Grid state at time n

            //- Gas mass per volume a = eps rho_G, per cell
            scalarField a_;

            //- Gas mass flux M = eps rho_G u_G, per face (0 at the walls)
            scalarField M_;

            //- Particle volume fraction theta^n [23], per cell
            scalarField theta_;


        // Results of the last step (diagnostics and tests)

            //- Particle correction flux Q = theta du_s [42], per face
            scalarField Q_;

            //- theta at the provisional positions [40], per cell: the
            //  source of the particle continuity rows [39]
            scalarField thetaX_;

            //- Relative residual of the grid solve
            scalar residual_;

            //- Largest parcel speed after the step [m/s]
            //  (GREAT before the first: a bound on every parcel's speed,
            //  which fusedParcelKernel takes)
            scalar maxParcelSpeed_;

            //- True when the start time held parcels to restart from
            bool restarted_;

            //- Whether p_, pa_ and pb_ are those of a_ and theta_:
            //  updateFields forms them after a step, and the next step's
            //  gridStateAtN takes them (the gas state is a pow a cell);
            //  without that update gridStateAtN forms them
            bool gasStateCurrent_;

            //- Wall time of the stages [s]: parcel sums, grid, parcel move,
            //  and the parcel-steps and steps they cover
            scalar timeSums_, timeGrid_, timeMove_, parcelSteps_;
            label steps_;

            //- Parcel work of the fastest step per parcel [s] (the figure
            //  least disturbed by other load on the machine)
            scalar fastestStep_;

            //- Chunks the fused pass moved, and those it moved in one loop
            //  (fusedParcelKernel::moveInLanes): how well sorted the
            //  parcels are
            scalar chunksMoved_, chunksInLanes_;

            //- Whether the timers run (from the second step of a run)
            bool timing_;


        // Work arrays

            //- Per cell: pressure, its derivatives, stress, its slope
            scalarField p_, pa_, pb_, tau_, G_, pTilde_, tauTilde_;

            //- Per cell, padded by a ghost at each end (index = cell + 1)
            scalarField padTheta_, padRhoG_, padEps_;

            //- Per face: gas velocity at n, parcel sums
            scalarField uF_, sVol_, sR_, sDr_, sDv_, sFr_;

            //- Per face: coefficients [A1]-[A5] and theta_f [27b]
            scalarField cA_, cB_, cC_, cD_, cE_, thetaF_;

            //- Per face: fluxes linear in the unknowns of the two cells:
            //  M = m0 + mL & X_L + mR & X_R, likewise Q
            scalarField m0_, q0_;
            Field<vector2D> mL_, mR_, qL_, qR_;

            //- Per segment: u~_G and the non-drag acceleration of [35]
            scalarField uT_, acc_;

            //- solveGrid's per cell: dt/dx, the convective term [16], the
            //  constants of the linearised p~ and tau~; per face: M^{n+1}
            scalarField dtDx_, conv_, p0_, t0_, Mnew_;

            //- Per segment, with stressInterpolation sparse or linear: the
            //  change of the stress acceleration towards the lower and the
            //  upper neighbouring segment; a parcel at weight w < 1/2 adds
            //  (1/2 - w) accLo_, at w > 1/2 (w - 1/2) accHi_ (empty with
            //  face)
            scalarField accLo_, accHi_;

            //- Time step of the last step
            scalar dt_;

            //- Largest sound speed at the start of the last step [m/s]
            scalar soundSpeedMax_;

            //- The grid system and its solution
            blockTridiagonal2 system_;
            Field<vector2D> X_;


        // Fused parcel pass (mppicColumnFused.C)

            //- True when the step makes one pass over the parcels
            bool fused_;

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


        // Output fields

            volScalarField alpha_;
            volScalarField pField_;
            volScalarField rhoField_;
            volScalarField alphaRhoField_;
            volVectorField UField_;
            surfaceScalarField alphaRhoUfField_;
            PtrList<volScalarField> alphaSpecies_;


    // Private Member Functions

        //- Dictionary read with its file named in errors
        static IOobject constantDict(const fvMesh& mesh, const word& name);

        //- stressInterpolation of dict (FatalIOError on an unknown name)
        static stressForce readStressForce(const dictionary& dict);

        //- Check that the models fit together
        void checkModels() const;

        //- Place the parcels of the injection dictionary
        void inject();

        //- Initial gas state from gasProperties
        void initialiseGas();

        //- Read parcels and gas state of the start time; false if no
        //  processor has parcels there
        bool readRestart();

        //- Read this processor's parcels of the start time (io: the
        //  IOobject of a parcel file by name)
        void readParcels(const std::function<IOobject(const word&)>& io);

        //- Fail on theta >= alphaPacked, naming the dictionary
        void checkInitialPacking() const;

        //- Sum a field over the processors (no-op in serial)
        static void sumOverProcessors(scalarField& f);

        //- Send parcels that left this processor's cells to their owners;
        //  false when none did (anywhere)
        bool transferParcels();

        //- Log a step: Courant numbers, volume fraction range, grid solve
        void logStep(const scalar dt) const;

        //- Whether this step sends parcels to the owners of their cells:
        //  in parallel, at the steps that write (the sums are over all
        //  processors, so between writes a parcel may stay where it is)
        bool transferDue() const
        {
            return Pstream::parRun() && column_.mesh().time().writeTime();
        }

        //- theta [23] of positions x (all parcels) into theta
        void volumeFraction(scalarField& theta) const;

        //- Per-species volume fractions
        void speciesVolumeFractions(PtrList<scalarField>& thetas) const;

        //- theta^n from the parcels as they are held (start, restart);
        //  the fused pass's sums and the gas state are formed again
        void updateTheta();

        // Stages of a step

            //- Segment of x~ [24], hat weight, and D_p [6] of m parcels
            void provisionalChunk
            (
                const label m,
                const scalar* x,
                const scalar* v,
                const float* r,
                const scalar dt,
                label* k,
                scalar* w,
                scalar* D
            ) const;

            //- Grid quantities at time n
            void gridStateAtN();

            //- Parcel sums at the provisional positions
            void parcelSums(const scalar dt);

            //- Wall half cells, [A2] and [A6], processor sums and theta(x~)
            //  from the face sums of either parcel pass
            void completeSums(const scalar dt);

            //- Assemble the grid system, solve, back-substitute
            void solveGrid(const scalar dt);

            //- accLo_ and accHi_ from the stress of the solve
            void interpolateStress();

            //- True when the stress acceleration is interpolated within
            //  the segments (a stress model and stressInterpolation sparse
            //  or linear)
            bool interpolatesStress() const
            {
                return stress_->active() && stressForce_ != stressForce::face;
            }

            //- Final parcel update and theta^{n+1}
            void moveParcels(const scalar dt);

            //- Stop with a clear message on NaN/Inf
            void checkFinite() const;

        // Fused parcel pass: the move of step n also sums the parcels at
        // the x~ of step n + 1, by species, segment and sign of v, which
        // are all the face sums need when D is per species and cell

            //- Decide whether the pass can be fused, from the drag model
            //  and the parcels
            void selectParcelPass();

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

            //- One pass over the parcels: with Move the final update [35]
            //  and [19], theta^{n+1}, then the sums at the next x~;
            //  without, the sums only (first step, after a restart or
            //  transfer, or a changed time step)
            template<bool Move, bool MultiSpecies, bool PerParcelNumber>
            void fusedPass(const scalar dt);

            //- Dispatch to the instance of fusedPass
            void fusedPass(const scalar dt, const bool move);

            //- Drag tables and face sums from nextSums_
            void fusedSums(const scalar dt);

        //- Patch types of the output fields
        wordList scalarPatchTypes() const;
        wordList vectorPatchTypes() const;


public:

    //- Runtime type information
    ClassName("mppicColumn");


    // Constructors

        //- Construct from the mesh, reading constant/ and the start time
        explicit mppicColumn(const fvMesh& mesh);

        mppicColumn(const mppicColumn&) = delete;


    // Member Functions

        // Access

            const columnMesh& column() const { return column_; }
            const parcelArrays& parcels() const { return parcels_; }
            scalar rhoS() const { return rhoS_; }
            const scalarField& M() const { return M_; }
            const scalarField& theta() const { return theta_; }
            const scalarField& Q() const { return Q_; }
            const scalarField& pTilde() const { return pTilde_; }
            const scalarField& tauTilde() const { return tauTilde_; }
            const scalarField& coeffA() const { return cA_; }
            const scalarField& coeffB() const { return cB_; }
            const scalarField& coeffC() const { return cC_; }
            const scalarField& coeffD() const { return cD_; }
            const scalarField& coeffE() const { return cE_; }
            const scalarField& thetaF() const { return thetaF_; }
            const scalarField& uTilde() const { return uT_; }

            //- Segments of x~ and drag functions D_p of parcels at x, v
            //  with the grid state at the start of the last step (the
            //  values that step used when x, v are the parcels' x^n, v^n)
            void provisional
            (
                const scalarField& x,
                const scalarField& v,
                labelList& seg,
                scalarField& D
            ) const;
            scalar residual() const { return residual_; }

            //- Gas mass in the column [kg]
            scalar gasMass() const;

            //- Real particles and parcels over all processors
            scalar totalParticles() const;
            label totalParcels() const;


        // Evolution

            //- Advance one time step of the mesh's Time
            void evolve();

            //- Update the output fields registered for runTime.write()
            //  (per cell) and the gas state p_, pa_, pb_. The solver calls
            //  it at write times, and after every step when a function
            //  object may read the fields between writes (probes)
            void updateFields();

            //- Write what runTime.write() does not: per-species volume
            //  fractions, the parcels in lagrangian/<cloudName>/ and the
            //  gas state alphaRho.air, alphaRhoUf.air
            void write();

            //- Write the parcels of the current time
            void writeParcels() const;

            //- Write the gas state a restart reads, alphaRho.air and
            //  alphaRhoUf.air (exactly, in binary at any precision)
            void writeGasState() const;

            //- Empty segments between occupied ones across which the
            //  stress jumps (the face force's uncoupled cells)
            label stressGaps() const;

            //- Warn at a write when there are stress gaps and the face
            //  force is in use
            void warnStressGaps() const;

            //- True when started from a written time's parcels
            bool restarted() const { return restarted_; }

            //- Report the cost of the stages so far (ns per parcel-step,
            //  us per grid solve)
            void reportTiming() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace mppic1D
} // End namespace Foam

#endif

// ************************************************************************* //
