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
    column grid (columnGas) and a cloud of parcels (parcelCloud), advanced
    together by the paper's implicit scheme (doc/scheme.md section 3), one
    step per evolve(), in the paper's sequence of stages:

    -# provisional positions \f$ \tilde x = x^n + v^n \Delta t \f$ [24];
    -# grid state at n: \f$ p^n \f$ [22] (columnGas::stateAtN);
       drag \f$ D_p \f$ [6] at \f$ \tilde x \f$ from [31]-[33];
    -# parcel sums at \f$ \tilde x \f$ (parcelCloud::formSums): the face
       sums of the coefficients A..F [A1]-[A6], \f$ \theta_{i+1/2} \f$
       [27b] and \f$ \theta_i(\tilde x) \f$ [40] (parcelSums);
    -# the grid system of [14], [36], [39], [42] for
       \f$ (\epsilon\rho_G)^{n+1} \f$ and \f$ \tilde\theta \f$, linear
       through [21] and [26], solved directly (gridSystem), and the gas
       advanced to n+1 (columnGas::advance);
    -# parcel velocities [35] and positions [19], reflected at the walls,
       and \f$ \theta^{n+1} \f$ (parcelCloud::move with the
       parcelForcing of the solve).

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
        damping      | dampingModel dictionary (collision damping) | no | none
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

\*---------------------------------------------------------------------------*/

#ifndef mppic1D_mppicColumn_H
#define mppic1D_mppicColumn_H

#include "columnMesh.H"
#include "columnGas.H"
#include "parcelCloud.H"
#include "parcelSums.H"
#include "parcelForcing.H"
#include "gridSystem.H"
#include "stressInterpolation.H"
#include "columnFields.H"
#include "stageTimers.H"
#include "IOdictionary.H"
#include "Pair.H"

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
    // Private Data

        //- The column grid
        const columnMesh column_;

        //- constant/cloudProperties, its keywords checked
        const IOdictionary cloudDict_;

        //- Relative excess of theta over alphaPacked that stops the run
        const scalar packingTolerance_;

        //- The gas on the grid
        columnGas gas_;

        //- How the solids-stress force reaches the parcels
        const stressInterpolation stressInterpolation_;

        //- The particles
        parcelCloud cloud_;

        //- The grid system and its solve
        gridSystem grid_;

        //- What the parcel sums give the grid system, and what its solve
        //  gives the parcel update, at the last step
        parcelSums sums_;
        parcelForcing forcing_;

        //- Output fields
        columnFields fields_;

        //- Wall time of the stages
        stageTimers timers_;

        //- True when the start time held parcels to restart from
        bool restarted_;


    // Private Member Functions

        //- Dictionary read with its file named in errors
        static IOobject constantDict(const fvMesh& mesh, const word& name);

        //- Axial gravity of constant/g [m/s2] (signed, negative down)
        static scalar axialGravity(const columnMesh& column);

        //- Check that the models fit together
        void checkModels() const;

        //- Read the start time or set the initial state
        void initialise();

        //- Stop with a clear message on NaN/Inf or packing beyond the
        //  tolerance; the range of theta (min, max) otherwise
        Pair<scalar> checkFinite() const;

        //- Log a step: Courant numbers, volume fraction range, grid solve
        void logStep(const scalar dt, const Pair<scalar>& thetaRange) const;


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
            const columnGas& gas() const { return gas_; }
            const parcelCloud& cloud() const { return cloud_; }
            const gridSystem& grid() const { return grid_; }
            const parcelForcing& forcing() const { return forcing_; }

            //- True when started from a written time's parcels
            bool restarted() const { return restarted_; }

            //- Empty segments between occupied ones across which the
            //  stress jumps (the face force's uncoupled cells)
            label stressGaps() const;


        // Evolution

            //- Advance one time step of the mesh's Time
            void evolve();

            //- Update the output fields registered for runTime.write()
            //  (per cell) and the gas pressure. The solver calls it at
            //  write times, and after every step when a function object
            //  may read the fields between writes (probes)
            void updateFields();

            //- Write what runTime.write() does not: per-species volume
            //  fractions, the parcels in lagrangian/<cloudName>/ and the
            //  gas state alphaRho.air, alphaRhoUf.air; warn of stress gaps
            void write();

            //- Report the cost of the stages so far (ns per parcel-step,
            //  us per grid solve)
            void reportTiming() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace mppic1D
} // End namespace Foam

#endif

// ************************************************************************* //
