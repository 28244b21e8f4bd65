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
    Foam::mppic1D::gridSystem

Description
    The implicit grid system of the MP-PIC step (doc/scheme.md sections
    3.5 and 3.6): gas continuity [14] and particle continuity [39], with
    the gas momentum [36] and the particle correction flux [42] at each
    face linear in the unknowns (eps rho_G)^{n+1} and theta~ of its two
    cells through the linearised pressure [21] and stress [26]. Assembled
    from the gas state at n (columnGas) and the parcel sums at x~
    (parcelSums), solved directly as a 2x2 block-tridiagonal system
    (blockTridiagonal2), then back-substituted: p~ [21], tau~ [26], the new
    gas mass fluxes M^{n+1} [36], Q [42] and the forcing of the parcel
    update [35] (parcelForcing).

    The walls carry no flux (M = Q = 0 on faces 0 and N); their half cells
    take the gradients of the adjacent interior face (section 4.2). An open
    end (columnEnds, section 4.5) gives its face a gas flux linear in its
    end cell's unknowns alone, M_e = m0 + mX & X_c (an inlet's given flux,
    or an outlet's [36] across the half cell with the pressure given on
    the face), and Q_e = 0; it enters [14] of that cell only.

Usage
    constant/cloudProperties:
    \table
        Property         | Description                       | Required | Default
        stressIterations | re-linearisations of the solids stress about
                           theta~ per step (0: the paper's [26]), integer
                           in [0, 100]                          | no | 0
        packingIterations | the most Newton iterations a step takes
                           where the solve's theta~ reaches alphaPacked
                           (0: none), integer in [0, 100]     | no | 20
    \endtable

SourceFiles
    gridSystem.C

\*---------------------------------------------------------------------------*/

#ifndef mppic1D_gridSystem_H
#define mppic1D_gridSystem_H

#include "columnMesh.H"
#include "columnGas.H"
#include "parcelCloud.H"
#include "parcelSums.H"
#include "parcelForcing.H"
#include "stressInterpolation.H"
#include "blockTridiagonal2.H"
#include "blockPentadiagonal2.H"
#include "FixedList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace mppic1D
{

/*---------------------------------------------------------------------------*\
                         Class gridSystem Declaration
\*---------------------------------------------------------------------------*/

class gridSystem
{
    // Private Data

        const columnMesh& column_;

        //- Newton iterations on the solids stress per step (0: the
        //  paper's linearisation about theta^n only)
        const label stressIterations_;

        //- The most Newton iterations of a step whose linearised solve
        //  reaches close packing in some cell (doc/scheme.md 5.1)
        const label packingIterations_;

        //- Steps that took them, since the start of the run
        label packingSteps_;


        // Per cell

            //- Solids stress tau [7] and its slope G = dtau/dtheta [26]
            //  about which the step linearises
            scalarField tau_, G_;

            //- Constants of the linearised pressure and stress:
            //  p~ = p0 + p_a a + p_theta theta~ [21],
            //  tau~ = tau0 + G theta~ [26]
            scalarField p0_, tau0_;

            //- Explicit upwind convective flux of [16]
            scalarField convection_;

            //- dt/dx, and the dt it is of (formed again when dt changes)
            scalarField dtDx_;
            scalar dtOfDtDx_;

            //- Per face, 1/h and 1/(A h): the face loops multiply by them
            //  rather than divide (the column does not change)
            scalarField rh_, rAh_;

            //- p~ [21] and tau~ [26] of the solve
            scalarField pTilde_, tauTilde_;


        // Per face (N + 1; the walls 0 and N hold zero)

            //- theta_{i+1/2} [27b]
            scalarField thetaF_;

            //- Coefficients A..E of [A1]-[A5]
            scalarField coeffA_, coeffB_, coeffC_, coeffD_, coeffE_;

            //- Gas mass flux [36] and particle correction flux [42] linear
            //  in the unknowns X = (a, theta~) of the face's two cells:
            //  M = m0 + mL & X_L + mR & X_R, Q = q0 + qL & X_L + qR & X_R
            scalarField m0_, q0_;
            Field<vector2D> mL_, mR_, qL_, qR_;

            //- M^{n+1} [36] and Q = theta du_s [42] of the solve
            scalarField alphaRhoUfNew_, Q_;

            //- The end faces' gas flux M_e = m0 + mX & X_c (bottom, top;
            //  zero at a wall)
            scalar endM0_[2];
            vector2D endMX_[2];


        //- The system and its solution X = (a^{n+1}, theta~) per cell
        blockTridiagonal2 system_;
        Field<vector2D> X_;


        // The filtered stress coupling (section 5.2.1)

            //- Whether the last solve filtered the stress force
            bool filtered_;

            //- 1/theta* per face
            scalarField invThetaStar_;

            //- Whether the weights follow the parcels (conservative), and
            //  then, per segment, the volume and the drag-weighted volume
            //  of its parcels that feel each of its three faces
            //  (stressInterpolation::faceShares) and its filter response
            //  (stressInterpolation::responses)
            bool perParcel_;
            List<FixedList<scalar, 3>> shareV_, shareB_;
            scalarField response_;

            //- Face fluxes linear in the cells k-2 .. k+1 of face k:
            //  M = m0 + sum_c mW_c & X_{k+c}, Q = q0 + sum_c qW_c & X_{k+c}
            //  (the gas part of m0_, q0_ and the stress of three faces)
            scalarField m0W_, q0W_;
            List<FixedList<vector2D, 4>> mW_, qW_;

            //- Per face, (tau0_f - tau0_{f-1})/h_f, G_f/h_f, G_{f-1}/h_f:
            //  the stress of a face as its three segments take it, formed
            //  once; and dt/(1 + dt A_f) of [36] (assemble's)
            scalarField faceDTau_, faceGHi_, faceGLo_, faceWM_;

            //- The stress acceleration of each face over theta* (for
            //  stressInterpolation::addStressForce)
            scalarField stressAcc_;

            //- Its system
            blockPentadiagonal2 wideSystem_;

            //- The stress slope of the dilute limit, dtau/dtheta at
            //  theta = 0 (1/theta*), once formed
            scalar diluteSlope_;
            bool diluteSlopeFormed_;

        //- Relative residual of the solve
        scalar residual_;


    // Private Member Functions

        //- Rows of [14] and [39] with the face fluxes [36], [42], given
        //  the stress linearisation tau0_, G_
        void assemble
        (
            const scalar dt,
            const columnGas& gas,
            const parcelCloud& cloud,
            const parcelSums& sums,
            const stressInterpolation& interpolation
        );

        //- The filtered stress coupling's face fluxes, from the
        //  stress-free face coefficients (its rows: filteredRow)
        void assembleFiltered
        (
            const scalar dt,
            const columnGas& gas,
            const parcelCloud& cloud,
            const parcelSums& sums,
            const stressInterpolation& interpolation
        );

        //- Row i of the filtered coupling's system into wideSystem_,
        //  from assembleFiltered's face fluxes; a: the gas's a^n,
        //  thetaTilde: the parcel sums' (inlined: in the solve's loop a
        //  call would spill the elimination's blocks around it)
        __attribute__((always_inline)) inline void filteredRow
        (
            const label i,
            const scalarField& a,
            const scalarField& thetaTilde
        );

        //- The rows of the end cells for the open ends, into the
        //  diagonal blocks D and the source R of the system solved
        void assembleEnds
        (
            const scalar dt,
            const columnGas& gas,
            const parcelCloud& cloud,
            Field<tensor2D>& D,
            Field<vector2D>& R
        );

        //- tau0_ of [26], the stress linearised about thetaAbout from
        //  tau_ and G_ there (0 without a stress model)
        void lineariseStress(const scalarField& thetaAbout, const bool stress);

        //- p~, tau~, M^{n+1}, Q and the parcel forcing from X_
        void backSubstitute
        (
            const columnGas& gas,
            const parcelCloud& cloud,
            const stressInterpolation& interpolation,
            parcelForcing& forcing
        );


public:

    // Constructors

        //- Construct for the column, reading stressIterations
        gridSystem(const columnMesh& column, const dictionary& cloudDict);


    // Member Functions

        // Access

            const scalarField& pTilde() const { return pTilde_; }
            const scalarField& tauTilde() const { return tauTilde_; }
            const scalarField& thetaF() const { return thetaF_; }
            const scalarField& coeffA() const { return coeffA_; }
            const scalarField& coeffB() const { return coeffB_; }
            const scalarField& coeffC() const { return coeffC_; }
            const scalarField& coeffD() const { return coeffD_; }
            const scalarField& coeffE() const { return coeffE_; }
            const scalarField& Q() const { return Q_; }

            //- The solve's unknowns per cell, (a^{n+1}, theta~)
            const Field<vector2D>& solution() const { return X_; }
            const scalarField& alphaRhoUfNew() const
            {
                return alphaRhoUfNew_;
            }
            scalar residual() const { return residual_; }

            //- Steps iterated since the start because the linearised
            //  solve reached close packing
            label packingSteps() const { return packingSteps_; }

            //- The direct solve of the last step, for the log: block
            //  Thomas, or its pentadiagonal form (filtered)
            const char* solverName() const
            {
                return filtered_ ? "blockPentadiagonal" : "blockThomas";
            }

            //- dt/dx per cell of the last solve
            const scalarField& dtDx() const { return dtDx_; }


        // Stage of a step

            //- Assemble, solve and back-substitute: the gas mass fluxes
            //  M^{n+1} (alphaRhoUfNew) and the forcing of [35]
            void solve
            (
                const scalar dt,
                const columnGas& gas,
                const parcelCloud& cloud,
                const parcelSums& sums,
                const stressInterpolation& interpolation,
                parcelForcing& forcing
            );
};


} // End namespace mppic1D
} // End namespace Foam

#endif

// ************************************************************************* //
