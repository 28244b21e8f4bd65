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
    Assembly, direct solve and back-substitution of the grid system
    (gridSystem.H; doc/scheme.md sections 3.5 and 3.6). Equation numbers
    [n] are those of Andrews & O'Rourke (1996).

    Sign convention: x points up and gx is the signed axial gravity, so
    the paper's -g is +gx here.

\*---------------------------------------------------------------------------*/

#include "gridSystem.H"
#include "checkedRead.H"
#include "block2.H"
#include <type_traits>
#include <limits>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::mppic1D::gridSystem::gridSystem
(
    const columnMesh& column,
    const dictionary& cloudDict
)
:
    column_(column),
    stressIterations_
    (
        getLabelInRangeOrDefault(cloudDict, "stressIterations", 0, 0, 100)
    ),
    packingIterations_
    (
        getLabelInRangeOrDefault(cloudDict, "packingIterations", 20, 0, 100)
    ),
    packingSteps_(0),
    dtOfDtDx_(0),
    filtered_(false),
    perParcel_(false),
    diluteSlope_(0),
    diluteSlopeFormed_(false),
    residual_(0)
{
    const label N = column.nCells();
    for (scalarField* f : {&tau_, &G_, &p0_, &tau0_, &convection_, &dtDx_,
        &pTilde_, &tauTilde_})
    {
        f->setSize(N, Zero);
    }
    for (scalarField* f : {&thetaF_, &coeffA_, &coeffB_, &coeffC_, &coeffD_,
        &coeffE_, &m0_, &q0_, &alphaRhoUfNew_, &Q_})
    {
        f->setSize(N + 1, Zero);
    }
    for (Field<vector2D>* f : {&mL_, &mR_, &qL_, &qR_})
    {
        f->setSize(N + 1, Zero);
    }
    system_.resize(N);
    for
    (
        scalarField* f
      : {&invThetaStar_, &m0W_, &q0W_, &faceDTau_, &faceGHi_, &faceGLo_,
         &faceWM_, &stressAcc_}
    )
    {
        f->setSize(N + 1, Zero);
    }
    mW_.setSize(N + 1);
    qW_.setSize(N + 1);
    wideSystem_.resize(N);
    rh_.setSize(N + 1, Zero);
    rAh_.setSize(N + 1, Zero);
    for (label k = 1; k < N; ++k)
    {
        rh_[k] = 1/column.h()[k];
        rAh_[k] = 1/(column.area()*column.h()[k]);
    }
    for (label side = 0; side < 2; ++side)
    {
        endM0_[side] = 0;
        endMX_[side] = Zero;
    }
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using Foam::label;
using Foam::scalar;

// Per interior face f of the filtered coupling: (tau0_f - tau0_{f-1})/h_f,
// G_f/h_f and G_{f-1}/h_f, every divisor positive (a loop the compiler
// vectorises; in the member function it did not)
void faceStress
(
    const label N,
    const scalar* __restrict__ h,
    const scalar* __restrict__ G,
    const scalar* __restrict__ t0,
    scalar* __restrict__ dTau,
    scalar* __restrict__ GHi,
    scalar* __restrict__ GLo
)
{
    for (label f = 1; f < N; ++f)
    {
        dTau[f] = (t0[f] - t0[f - 1])/h[f];
        GHi[f] = G[f]/h[f];
        GLo[f] = G[f - 1]/h[f];
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::mppic1D::gridSystem::assemble
(
    const scalar dt,
    const columnGas& gas,
    const parcelCloud& cloud,
    const parcelSums& sums,
    const stressInterpolation& interpolation
)
{
    const label N = column_.nCells();
    const bool gasActive = gas.active();
    const bool drag = cloud.drag().active();
    const bool stress = cloud.stress().active();
    const scalar rhoS = cloud.rhoS();
    const scalar gx = cloud.gx();
    const scalar rdtS = dt/rhoS;
    const scalar rdt = 1/dt;

    // Gas state at n: a = eps rho_G, M, and p_a, p_theta of [21]
    const scalarField& a = gas.alphaRho();
    const scalarField& M = gas.alphaRhoUf();
    const scalarField& pa = gas.dpdAlphaRho();
    const scalarField& pb = gas.dpdTheta();
    const scalarField& conv = convection_;
    const scalarField& p0 = p0_;
    const scalarField& t0 = tau0_;


    // The face coefficients, face by face without a dependence between
    // faces (a loop the compiler vectorises). Every division is by a
    // positive number, as the vectorised loop divides in every lane: with
    // the FPE trap on, 0/0 in a lane whose result is discarded would stop
    // the run. An empty face (volume 0, hence volumeB 0) divides 0 by the
    // smallest normal double (a subnormal divisor takes the processor many
    // times as long, and most faces above a settled bed are empty); any
    // occupied face's volume, a parcel's at least, is far above that
    const scalar smallestVolume = std::numeric_limits<scalar>::min();
    const scalar* __restrict__ rh = rh_.cdata();
    const scalar* __restrict__ rAh = rAh_.cdata();
    const scalar* __restrict__ vol = sums.volume.cdata();
    const scalar* __restrict__ volB = sums.volumeB.cdata();
    const scalar* __restrict__ volDB = sums.volumeDB.cdata();
    const scalar* __restrict__ momDB = sums.momentumDB.cdata();
    const scalar* __restrict__ forceDB = sums.forceDB.cdata();
    // (G_ is zero without a stress model: only the model sets it)
    const scalar* __restrict__ G = G_.cdata();
    const scalar* __restrict__ aP = a.cdata();
    const scalar* __restrict__ MP = M.cdata();
    const scalar* __restrict__ paP = pa.cdata();
    const scalar* __restrict__ pbP = pb.cdata();
    const scalar* __restrict__ convP = conv.cdata();
    const scalar* __restrict__ p0P = p0.cdata();
    const scalar* __restrict__ t0P = t0.cdata();
    scalar* __restrict__ thetaFk = thetaF_.data();
    scalar* __restrict__ Ack = coeffA_.data();
    scalar* __restrict__ Bk = coeffB_.data();
    scalar* __restrict__ Ck = coeffC_.data();
    scalar* __restrict__ Dk = coeffD_.data();
    scalar* __restrict__ Ek = coeffE_.data();
    scalar* __restrict__ m0k = m0_.data();
    scalar* __restrict__ q0k = q0_.data();
    vector2D* __restrict__ mLk = mL_.data();
    vector2D* __restrict__ mRk = mR_.data();
    vector2D* __restrict__ qLk = qL_.data();
    vector2D* __restrict__ qRk = qR_.data();
    scalar* __restrict__ wMk = faceWM_.data();

    // One loop per use of the gas and the drag (constants in the loop);
    // the coefficient arrays are members of their own, apart from the
    // inputs. Without faceStress (the filtered coupling) the fluxes leave
    // out the stress, which assembleFiltered adds over three faces
    auto faces = [&](auto gasTag, auto dragTag, auto faceStressTag)
    {
        constexpr bool gasActive = decltype(gasTag)::value;
        constexpr bool drag = decltype(dragTag)::value;
        constexpr bool faceStress = decltype(faceStressTag)::value;
        constexpr bool gasDrag = gasActive && drag;
        #pragma GCC ivdep
        for (label k = 1; k < N; ++k)
        {
            const label l = k - 1;
            const scalar rhk = rh[k];
            const scalar rAhk = rAh[k];

            // Coefficients [A1]-[A6] and theta_f [27b]
            const scalar vk = vol[k], vBk = volB[k];
            const scalar vDBk = volDB[k], mDBk = momDB[k];
            const bool occupied = vk > 0;
            const scalar thetaF = vk*rAhk;
            const scalar C = vBk*rAhk;
            const scalar E = occupied ? vBk/max(vk, smallestVolume) : 0;
            const scalar Df = occupied ? 1 - E : 0;
            const scalar F = rhoS*forceDB[k]*rAhk;
            const scalar abar = 0.5*(aP[l] + aP[k]);
            const scalar Ac =
                (gasDrag ? rhoS*vDBk*rAhk : 0)/(gasDrag ? abar : 1);
            const scalar B = (drag ? rhoS*mDBk : 0)*rAhk;
            thetaFk[k] = thetaF;
            Ack[k] = Ac;
            Bk[k] = B;
            Ck[k] = C;
            Dk[k] = Df;
            Ek[k] = E;
            const scalar DfS = faceStress ? Df : 0;
            const scalar ES = faceStress ? E : 0;

            // Gas momentum [36]: M = m0 + mL & X_l + mR & X_k
            const scalar GL = G[l];
            const scalar GR = G[k];
            // (m0, mL, mR are zero without a gas)
            const scalar wM = dt/(1 + dt*Ac);
            wMk[k] = wM;
            const scalar m0Gas =
                wM
               *(
                    MP[k]*rdt - (convP[k] - convP[l])*rhk + B + abar*gx
                  - (1 - C)*(p0P[k] - p0P[l])*rhk
                  - DfS*(t0P[k] - t0P[l])*rhk
                );
            const scalar m0 = gasActive ? m0Gas : 0;
            const scalar mLx = gasActive ? wM*(1 - C)*paP[l]*rhk : 0;
            const scalar mLy =
                gasActive ? wM*((1 - C)*pbP[l] + DfS*GL)*rhk : 0;
            const scalar mRx = gasActive ? -(wM*(1 - C)*paP[k])*rhk : 0;
            const scalar mRy =
                gasActive ? -(wM*((1 - C)*pbP[k] + DfS*GR))*rhk : 0;

            // Particle correction flux [42]: Q = q0 + qL & X_l + qR & X_k
            const scalar q0 =
                rdtS
               *(
                    Ac*m0 - C*(p0P[k] - p0P[l])*rhk
                  - ES*(t0P[k] - t0P[l])*rhk - F
                );
            m0k[k] = m0;
            q0k[k] = q0;
            mLk[k].x() = mLx;
            mLk[k].y() = mLy;
            mRk[k].x() = mRx;
            mRk[k].y() = mRy;
            qLk[k].x() = rdtS*(Ac*mLx + C*paP[l]*rhk);
            qLk[k].y() = rdtS*(Ac*mLy + (C*pbP[l] + ES*GL)*rhk);
            qRk[k].x() = rdtS*(Ac*mRx - C*paP[k]*rhk);
            qRk[k].y() = rdtS*(Ac*mRy - (C*pbP[k] + ES*GR)*rhk);
        }
    };
    typedef std::true_type yes;
    typedef std::false_type no;
    filtered_ = interpolation.filters(stress);
    auto facesFor = [&](auto faceStressTag)
    {
        if (gasActive && drag) faces(yes(), yes(), faceStressTag);
        else if (gasActive) faces(yes(), no(), faceStressTag);
        else if (drag) faces(no(), yes(), faceStressTag);
        else faces(no(), no(), faceStressTag);
    };
    if (filtered_)
    {
        // The rows are formed as the solve reaches them (solve), apart
        // from those of open ends: all rows first, then the ends'
        facesFor(no());
        assembleFiltered(dt, gas, cloud, sums, interpolation);
        if (gas.ends().open())
        {
            for (label i = 0; i < N; ++i)
            {
                filteredRow(i, a, sums.thetaTilde);
            }
            assembleEnds
            (
                dt, gas, cloud, wideSystem_.band(0), wideSystem_.source()
            );
        }
        return;
    }
    facesFor(yes());

    // System rows: gas continuity [14] and particle continuity [39]. Face
    // k is the upper face of cell k-1 and the lower face of cell k; row i
    // adds its lower face's fluxes, then its upper face's (the order of
    // the sums face by face), each row by itself
    Field<tensor2D>& L = system_.lower();
    Field<tensor2D>& D = system_.diag();
    Field<tensor2D>& U = system_.upper();
    Field<vector2D>& R = system_.source();
    const scalar* __restrict__ dtDx = dtDx_.cdata();
    const scalar* __restrict__ thetaTilde = sums.thetaTilde.cdata();
    tensor2D* __restrict__ Lr = L.data();
    tensor2D* __restrict__ Dr = D.data();
    tensor2D* __restrict__ Ur = U.data();
    vector2D* __restrict__ Rr = R.data();
    auto row = [&](const label i, const bool lowerFace, const bool upperFace)
    {
        const scalar c = dtDx[i];
        tensor2D Di = tensor2D::I;
        vector2D Ri(aP[i], thetaTilde[i]);
        Lr[i] = tensor2D::zero;
        Ur[i] = tensor2D::zero;
        if (lowerFace)
        {
            const label k = i;
            const tensor2D JL(mLk[k].x(), mLk[k].y(), qLk[k].x(), qLk[k].y());
            const tensor2D JR(mRk[k].x(), mRk[k].y(), qRk[k].x(), qRk[k].y());
            Di -= c*JR;
            Lr[i] = -c*JL;
            Ri += c*vector2D(m0k[k], q0k[k]);
        }
        if (upperFace)
        {
            const label k = i + 1;
            const tensor2D JL(mLk[k].x(), mLk[k].y(), qLk[k].x(), qLk[k].y());
            const tensor2D JR(mRk[k].x(), mRk[k].y(), qRk[k].x(), qRk[k].y());
            Di += c*JL;
            Ur[i] = c*JR;
            Ri -= c*vector2D(m0k[k], q0k[k]);
        }
        Dr[i] = Di;
        Rr[i] = Ri;
    };
    row(0, false, N > 1);
    for (label i = 1; i < N - 1; ++i)
    {
        row(i, true, true);
    }
    if (N > 1)
    {
        row(N - 1, true, false);
    }

    if (gas.ends().open())
    {
        assembleEnds(dt, gas, cloud, D, R);
    }
}


void Foam::mppic1D::gridSystem::assembleFiltered
(
    const scalar dt,
    const columnGas& gas,
    const parcelCloud& cloud,
    const parcelSums& sums,
    const stressInterpolation& interpolation
)
{
    // doc/scheme.md section 5.2.1. A parcel of segment k feels
    // sum_o w_o a_{k+o}, a_j = -(tau~_j - tau~_{j-1})/(h_j rho_s theta*_j),
    // in [35]; summed over the segment's parcels as the face force is in
    // [A4], [A5], face k's fluxes [36] and [42] gain, for each face
    // f = k + o of weight w_o,
    //   M: -wM w_o (theta_f,k - C_k)/theta*_f (tau~_f - tau~_{f-1})/h_f,
    //   Q: dt/rho_s (A_k M_stress - w_o C_k/theta*_f (tau~_f - tau~_{f-1})/h_f)
    // with tau~ = tau0 + G theta~ [26]: linear in the cells k-2 .. k+1
    const label N = column_.nCells();
    const scalarField& h = column_.h();
    const bool gasActive = gas.active();
    const scalar rdtS = dt/cloud.rhoS();
    const scalarField& inv = invThetaStar_;

    // The stress of each interior face as the (up to three) segments that
    // feel it take it, formed once (the end faces carry no weight: folded
    // onto faces 1 and N-1)
    faceStress
    (
        N, h.cdata(), G_.cdata(), tau0_.cdata(),
        faceDTau_.data(), faceGHi_.data(), faceGLo_.data()
    );

    // One loop per coupling and use of the gas (constants in the loop).
    // The arrays through local pointers: a store through a member's
    // data would make the compiler load every member's pointer again
    const scalar* __restrict__ invP = inv.cdata();
    const scalar* __restrict__ AcP = coeffA_.cdata();
    const scalar* __restrict__ CP = coeffC_.cdata();
    const scalar* __restrict__ wMP = faceWM_.cdata();
    const scalar* __restrict__ thetaFP = thetaF_.cdata();
    const scalar* __restrict__ rAhP = rAh_.cdata();
    const scalar* __restrict__ dTauP = faceDTau_.cdata();
    const scalar* __restrict__ GHiP = faceGHi_.cdata();
    const scalar* __restrict__ GLoP = faceGLo_.cdata();
    const scalar* __restrict__ m0P = m0_.cdata();
    const scalar* __restrict__ q0P = q0_.cdata();
    const vector2D* __restrict__ mLP = mL_.cdata();
    const vector2D* __restrict__ mRP = mR_.cdata();
    const vector2D* __restrict__ qLP = qL_.cdata();
    const vector2D* __restrict__ qRP = qR_.cdata();
    const FixedList<scalar, 3>* __restrict__ shareVP = shareV_.cdata();
    const FixedList<scalar, 3>* __restrict__ shareBP = shareB_.cdata();
    scalar* __restrict__ m0WP = m0W_.data();
    scalar* __restrict__ q0WP = q0W_.data();
    FixedList<vector2D, 4>* __restrict__ mWP = mW_.data();
    FixedList<vector2D, 4>* __restrict__ qWP = qW_.data();
    auto segments = [&](auto sharesTag, auto gasTag)
    {
        constexpr bool shares = decltype(sharesTag)::value;
        constexpr bool gasActive = decltype(gasTag)::value;
        for (label k = 1; k < N; ++k)
        {
            // filtered: the segment's weights w_o on theta_f and C;
            // conservative: the shares of its volume and drag-weighted volume
            // that feel each face (stressInterpolation::faceShares)
            scalar w[3] = {0, 0, 0};
            if (!shares)
            {
                interpolation.segmentWeights(k, N, w);
            }
            const scalar Ac = AcP[k];
            const scalar C = CP[k];
            const scalar wM = wMP[k];

            // Slots c = 0 .. 3 are the cells k-2 .. k+1
            FixedList<vector2D, 4> mS(Zero), qS(Zero);
            scalar m0S = 0, q0S = 0;
            for (label o = -1; o <= 1; ++o)
            {
                const label f = k + o;
                const scalar sV = shares ? shareVP[k][o + 1] : 0;
                const scalar sB = shares ? shareBP[k][o + 1] : 0;
                if (!((shares ? sV : w[o + 1]) > 0)) continue;
                const scalar dtau = dTauP[f];
                const scalar GHi = GHiP[f], GLo = GLoP[f];
                const label cHi = f - k + 2, cLo = cHi - 1;

                // [36]: the drag-coupled part of the parcels' stress force
                const scalar mc =
                    !gasActive ? 0
                  : shares ? wM*(sV - sB)*rAhP[k]*invP[f]
                  : wM*w[o + 1]*(thetaFP[k] - C)*invP[f];
                m0S -= mc*dtau;
                mS[cHi].y() -= mc*GHi;
                mS[cLo].y() += mc*GLo;

                // [42]: the part of it the parcels keep
                const scalar qc =
                    shares
                  ? rdtS*sB*rAhP[k]*invP[f]
                  : rdtS*w[o + 1]*C*invP[f];
                q0S -= qc*dtau;
                qS[cHi].y() -= qc*GHi;
                qS[cLo].y() += qc*GLo;
            }

            m0WP[k] = m0P[k] + m0S;
            q0WP[k] = q0P[k] + rdtS*Ac*m0S + q0S;
            FixedList<vector2D, 4>& mWk = mWP[k];
            FixedList<vector2D, 4>& qWk = qWP[k];
            for (label c = 0; c < 4; ++c)
            {
                mWk[c] = mS[c];
                qWk[c] = rdtS*Ac*mS[c] + qS[c];
            }
            mWk[1] += mLP[k];
            mWk[2] += mRP[k];
            qWk[1] += qLP[k];
            qWk[2] += qRP[k];
        }
    };
    typedef std::true_type yes;
    typedef std::false_type no;
    if (perParcel_ && gasActive) segments(yes(), yes());
    else if (perParcel_) segments(yes(), no());
    else if (gasActive) segments(no(), yes());
    else segments(no(), no());
}


inline void Foam::mppic1D::gridSystem::filteredRow
(
    const label i,
    const scalarField& a,
    const scalarField& thetaTilde
)
{
    // Rows [14], [39], row by row: face i is the lower face of cell i
    // (its constant flux enters the source with +, its derivatives the
    // band with -), face i + 1 the upper (the opposite signs), in that
    // order. Block o of the row (cell i + o) takes slot o + 2 of face i
    // and slot o + 1 of face i + 1, formed in registers and stored once.
    // The rows 2 .. N-3 have every block and both faces: their tests are
    // left out (ends false)
    const label N = column_.nCells();
    const scalar* __restrict__ m0WP = m0W_.cdata();
    const scalar* __restrict__ q0WP = q0W_.cdata();
    const FixedList<vector2D, 4>* __restrict__ mWP = mW_.cdata();
    const FixedList<vector2D, 4>* __restrict__ qWP = qW_.cdata();
    auto row = [&](auto endsTag)
    {
        constexpr bool ends = decltype(endsTag)::value;
        const scalar c = dtDx_[i];
        const bool lower = !ends || i >= 1, upper = !ends || i + 1 < N;

        vector2D Ri(a[i], thetaTilde[i]);
        if (lower) Ri += c*vector2D(m0WP[i], q0WP[i]);
        if (upper) Ri -= c*vector2D(m0WP[i + 1], q0WP[i + 1]);
        wideSystem_.source()[i] = Ri;

        for (label o = -2; o <= 2; ++o)
        {
            tensor2D B = o == 0 ? tensor2D::I : tensor2D(Zero);
            if (!ends || (i + o >= 0 && i + o < N))
            {
                if (lower && o <= 1)
                {
                    const vector2D& m = mWP[i][o + 2];
                    const vector2D& q = qWP[i][o + 2];
                    B -= c*tensor2D(m.x(), m.y(), q.x(), q.y());
                }
                if (upper && o >= -1)
                {
                    const vector2D& m = mWP[i + 1][o + 1];
                    const vector2D& q = qWP[i + 1][o + 1];
                    B += c*tensor2D(m.x(), m.y(), q.x(), q.y());
                }
            }
            wideSystem_.band(o)[i] = B;
        }
    };
    if (i >= 2 && i < N - 2)
    {
        row(std::false_type());
    }
    else
    {
        row(std::true_type());
    }
}


void Foam::mppic1D::gridSystem::assembleEnds
(
    const scalar dt,
    const columnGas& gas,
    const parcelCloud& cloud,
    Field<tensor2D>& D,
    Field<vector2D>& R
)
{
    // Open ends (doc/scheme.md section 4.5): the end face e carries the gas
    // flux M_e = m0 + mX & X_c of its end cell c alone and Q_e = 0; it is
    // the upper face of cell c at the top (sign s = +1), the lower at the
    // bottom (s = -1), in [14] of cell c only
    const label N = column_.nCells();
    const scalarField& h = column_.h();
    const scalar gx = cloud.gx();
    const scalar t = column_.mesh().time().value();
    const scalarField& theta = cloud.theta();
    const scalarField& a = gas.alphaRho();
    const scalarField& M = gas.alphaRhoUf();
    const scalarField& uF = gas.uFace();
    const scalarField& pa = gas.dpdAlphaRho();
    const scalarField& pb = gas.dpdTheta();
    const scalarField& conv = convection_;

    for (label side = 0; side < 2; ++side)
    {
        const columnEnd& end = gas.ends()[side];
        endM0_[side] = 0;
        endMX_[side] = Zero;
        if (!end.open()) continue;

        const label c = side == 0 ? 0 : N - 1;
        const label f = side == 0 ? 0 : N;
        const scalar s = end.sign();

        if (end.givenFlux())
        {
            // Inlet: the given mass flux, or the superficial velocity at
            // the end cell's density, U a_c^{n+1}/eps_c^n
            scalar M0 = 0, dMda = 0;
            end.flux(t, 1 - theta[c], M0, dMda);
            endM0_[side] = M0;
            endMX_[side] = vector2D(dMda, 0);
        }
        else
        {
            // Outlet: [36] across the half cell h_f with p_out on the face
            // and a ghost beyond it that repeats cell c (abar = a_c, no
            // stress gradient, convective flux M_f u_f of the face itself);
            // the half cell's parcels are left out of the face sums, as at
            // a wall, so A = B = C = D = 0 there
            const scalar pOut = end.pressure(t);
            const scalar convGhost = M[f]*uF[f];
            endM0_[side] =
                dt
               *(
                    M[f]/dt - s*(convGhost - conv[c])/h[f] + a[c]*gx
                  - s*(pOut - p0_[c])/h[f]
                );
            endMX_[side] = s*dt*vector2D(pa[c], pb[c])/h[f];
        }

        const scalar cc = s*dtDx_[c];
        D[c] += cc*tensor2D(endMX_[side].x(), endMX_[side].y(), 0, 0);
        R[c].x() -= cc*endM0_[side];

        if (!(D[c].xx() > 0))
        {
            FatalErrorInFunction
                << "The gas row of end cell " << c << " at the "
                << end.type() << " '" << end.patch() << "' has lost its"
                << " diagonal (" << D[c].xx() << ") at time " << t
                << ": the inflow takes more gas out of the cell in a step"
                << " than it holds" << nl
                << "    Reduce deltaT in system/controlDict" << nl
                << exit(FatalError);
        }
    }
}


void Foam::mppic1D::gridSystem::lineariseStress
(
    const scalarField& thetaAbout,
    const bool stress
)
{
    // tau~ = tau0 + G theta~ [26] about thetaAbout, tau_ and G_ there (the
    // arrays through local pointers, as in assembleFiltered)
    const label n = tau0_.size();
    const scalar* __restrict__ thetaP = thetaAbout.cdata();
    const scalar* __restrict__ tauP = tau_.cdata();
    const scalar* __restrict__ GP = G_.cdata();
    scalar* __restrict__ t0P = tau0_.data();
    for (label i = 0; i < n; ++i)
    {
        t0P[i] = stress ? tauP[i] - GP[i]*thetaP[i] : 0;
    }
}


void Foam::mppic1D::gridSystem::backSubstitute
(
    const columnGas& gas,
    const parcelCloud& cloud,
    const stressInterpolation& interpolation,
    parcelForcing& forcing
)
{
    const label N = column_.nCells();
    const scalarField& h = column_.h();
    const bool gasActive = gas.active();
    const bool stress = cloud.stress().active();
    const scalar rhoS = cloud.rhoS();
    const scalar gx = cloud.gx();
    const scalarField& a = gas.alphaRho();
    const scalarField& pa = gas.dpdAlphaRho();
    const scalarField& pb = gas.dpdTheta();

    // p~ [21], tau~ [26] (the arrays through local pointers, as in
    // assembleFiltered)
    {
        const label n = X_.size();
        const vector2D* __restrict__ XP = X_.cdata();
        const scalar* __restrict__ p0P = p0_.cdata();
        const scalar* __restrict__ paP = pa.cdata();
        const scalar* __restrict__ pbP = pb.cdata();
        const scalar* __restrict__ t0P = tau0_.cdata();
        const scalar* __restrict__ GP = G_.cdata();
        scalar* __restrict__ pTP = pTilde_.data();
        scalar* __restrict__ tTP = tauTilde_.data();
        for (label i = 0; i < n; ++i)
        {
            pTP[i] = p0P[i] + paP[i]*XP[i].x() + pbP[i]*XP[i].y();
        }
        for (label i = 0; i < n; ++i)
        {
            tTP[i] = stress ? t0P[i] + GP[i]*XP[i].y() : 0;
        }
    }

    // The non-drag acceleration of [35] in a segment, from the gradients
    // across face f, the stress's over the volume fraction thf. Every
    // divisor is positive (1 where the stress is not divided by thf), so
    // that a loop of it can be vectorised
    const scalar* __restrict__ pT = pTilde_.cdata();
    const scalar* __restrict__ tT = tauTilde_.cdata();
    const scalar* __restrict__ rh = rh_.cdata();
    auto acceleration = [=](const label f, const scalar thf)
    {
        const bool divided = stress && thf > 0;
        const scalar gradP = (pT[f] - pT[f - 1])*rh[f];
        const scalar gradTau =
            divided ? (tT[f] - tT[f - 1])*rh[f]/(divided ? thf : 1) : 0;
        return gx - (gradP + gradTau)/rhoS;
    };

    // M^{n+1} [36], Q [42] and, per segment for [35], u~_G [30]
    // (denominator at n, as in [A1]) and the non-drag acceleration
    scalarField& Mnew = alphaRhoUfNew_;
    scalarField& uGas = forcing.uGas;
    scalarField& acc = forcing.acc;
    uGas.setSize(N + 1);
    acc.setSize(N + 1);
    Mnew = 0;
    if (gas.ends().open())
    {
        Mnew[0] = endM0_[0] + (endMX_[0] & X_[0]);
        Mnew[N] = endM0_[1] + (endMX_[1] & X_[N - 1]);
    }
    if (filtered_)
    {
        // (M and Q as the two rows of a block, block2)
        // The faces 2 .. N-2 have all four cells: their tests are left
        // out (ends false)
        using namespace block2;
        const scalar* __restrict__ m0WP = m0W_.cdata();
        const scalar* __restrict__ q0WP = q0W_.cdata();
        const FixedList<vector2D, 4>* __restrict__ mWP = mW_.cdata();
        const FixedList<vector2D, 4>* __restrict__ qWP = qW_.cdata();
        const vector2D* __restrict__ XP = X_.cdata();
        scalar* __restrict__ MnewP = Mnew.data();
        scalar* __restrict__ QP = Q_.data();
        auto face = [&](const label k, auto endsTag)
        {
            constexpr bool ends = decltype(endsTag)::value;
            lanes MQ{m0WP[k], q0WP[k]};
            for (label c = 0; c < 4; ++c)
            {
                const label cell = k + c - 2;
                if (ends && (cell < 0 || cell >= N)) continue;
                MQ =
                    MQ
                  + dot
                    (
                        rows{load(mWP[k][c]), load(qWP[k][c])},
                        load(XP[cell])
                    );
            }
            MnewP[k] = MQ[0];
            QP[k] = MQ[1];
        };
        const label interiorEnd = max(N - 1, label(2));
        for (label k = 1; k < min(label(2), N); ++k)
        {
            face(k, std::true_type());
        }
        for (label k = 2; k < interiorEnd; ++k)
        {
            face(k, std::false_type());
        }
        for (label k = interiorEnd; k < N; ++k)
        {
            face(k, std::true_type());
        }
    }
    else
    {
        for (label k = 1; k < N; ++k)
        {
            const label l = k - 1;
            Mnew[k] = m0_[k] + (mL_[k] & X_[l]) + (mR_[k] & X_[k]);
            Q_[k] = q0_[k] + (qL_[k] & X_[l]) + (qR_[k] & X_[k]);
        }
    }

    // u~_G and the acceleration face by face, in loops of their own that
    // the compiler vectorises (a^n > 0 with a gas)
    {
        const scalar* __restrict__ Mn = Mnew.cdata();
        const scalar* __restrict__ aC = a.cdata();
        scalar* __restrict__ uG = uGas.data();
        if (gasActive)
        {
            for (label k = 1; k < N; ++k)
            {
                uG[k] = Mn[k]/(0.5*(aC[k - 1] + aC[k]));
            }
        }
        else
        {
            for (label k = 1; k < N; ++k)
            {
                uG[k] = 0;
            }
        }

        const scalar* __restrict__ thF = thetaF_.cdata();
        scalar* __restrict__ ac = acc.data();
        const bool filtered = filtered_;
        for (label k = 1; k < N; ++k)
        {
            ac[k] = acceleration(k, filtered ? 0 : thF[k]);
        }
    }

    // End half cells: u~_G = M_e^{n+1}/a_c^n (0 at a wall), gradients of
    // the adjacent interior face and its theta_f (the end cell's theta
    // where that face has none)
    const scalarField& theta = cloud.theta();
    const label endCell[2] = {0, N - 1};
    const label endSeg[2] = {0, N};
    const label nextFace[2] = {1, N - 1};
    for (label side = 0; side < 2; ++side)
    {
        const label f = nextFace[side];
        const scalar thf =
            thetaF_[f] > 0 ? thetaF_[f] : theta[endCell[side]];
        uGas[endSeg[side]] =
            gas.ends()[side].open()
          ? Mnew[endSeg[side]]/a[endCell[side]]
          : 0;
        acc[endSeg[side]] = acceleration(f, filtered_ ? 0 : thf);
    }

    forcing.interpolated = false;

    // The filtered stress force (section 5.2.1), added to the pressure
    // gradient's acceleration above: segment k (the end half segments as
    // their neighbours 1 and N-1) feels the stress accelerations of faces
    // k-1, k, k+1 over theta*
    if (filtered_)
    {
        // (a loop the compiler vectorises, through local pointers; every
        // divisor positive)
        scalarField& aS = stressAcc_;
        aS = 0;
        {
            const scalar* __restrict__ tT = tauTilde_.cdata();
            const scalar* __restrict__ hP = h.cdata();
            const scalar* __restrict__ invP = invThetaStar_.cdata();
            scalar* __restrict__ aSP = aS.data();
            for (label j = 1; j < N; ++j)
            {
                aSP[j] = -(tT[j] - tT[j - 1])/hP[j]*invP[j]/rhoS;
            }
        }
        interpolation.addStressForce(N, aS, theta, response_, forcing);
    }

    // The stress force interpolated within the segments (section 5.2)
    if (interpolation.interpolates(stress))
    {
        interpolation.interpolate
        (
            column_, thetaF_, theta, tauTilde_, rhoS, forcing
        );
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::mppic1D::gridSystem::solve
(
    const scalar dt,
    const columnGas& gas,
    const parcelCloud& cloud,
    const parcelSums& sums,
    const stressInterpolation& interpolation,
    parcelForcing& forcing
)
{
    const label N = column_.nCells();
    const scalarField& dx = column_.dx();
    const solidsStressModel& stressModel = cloud.stress();
    const bool stress = stressModel.active();
    const scalarField& theta = cloud.theta();
    const scalarField& a = gas.alphaRho();
    const scalarField& M = gas.alphaRhoUf();
    const scalarField& uF = gas.uFace();

    // Solids stress [7] at theta^n and its slope [26]
    if (stress)
    {
        stressModel.correct(theta, tau_, G_);
    }

    // dt/dx per cell (each used three times)
    if (dt != dtOfDtDx_)
    {
        forAll(dtDx_, i)
        {
            dtDx_[i] = dt/dx[i];
        }
        dtOfDtDx_ = dt;
    }

    // Explicit upwind convective term [16] per cell
    // (the arrays through local pointers, as in assembleFiltered)
    convection_ = 0;
    if (gas.active())
    {
        const scalar* __restrict__ MP = M.cdata();
        const scalar* __restrict__ uFP = uF.cdata();
        scalar* __restrict__ conv = convection_.data();
        for (label i = 0; i < N; ++i)
        {
            const scalar mm = 0.5*(MP[i] + MP[i + 1]);
            conv[i] = mm*(mm > 0 ? uFP[i] : uFP[i + 1]);
        }
    }

    // Linearisation constants: p~ = p0 + p_a a + p_theta theta~ [21],
    // tau~ = tau0 + G theta~ [26]
    const scalarField& p = gas.p();
    const scalarField& pa = gas.dpdAlphaRho();
    const scalarField& pb = gas.dpdTheta();
    {
        const scalar* __restrict__ pP = p.cdata();
        const scalar* __restrict__ paP = pa.cdata();
        const scalar* __restrict__ pbP = pb.cdata();
        const scalar* __restrict__ aP = a.cdata();
        const scalar* __restrict__ thetaP = theta.cdata();
        scalar* __restrict__ p0P = p0_.data();
        for (label i = 0; i < N; ++i)
        {
            p0P[i] = pP[i] - paP[i]*aP[i] - pbP[i]*thetaP[i];
        }
    }
    lineariseStress(theta, stress);

    // The paper linearises tau about theta^n [26]. With stressIterations
    // > 0 the stress is re-linearised about the last theta~ and the system
    // solved again (Newton on tau(theta~); the parcel sums, hence A..F, do
    // not change): a bed that a large step would push past close packing
    // then feels the full stress of where it goes. Where theta^n or the
    // solve's theta~ reaches alphaPacked in any cell, [26] is taken about
    // or towards the model's continuation past close packing, and the
    // linearised stress misses the model's there by orders of magnitude
    // (doc/scheme.md 5.1): the step then iterates so, up to
    // packingIterations times, whatever stressIterations says
    // The filtered coupling's 1/theta* (section 5.2.1), with the stress
    // slope of the dilute limit
    if (interpolation.filters(stress))
    {
        // (the model's slope at theta = 0, the same every step: formed
        // at the first)
        if (!diluteSlopeFormed_)
        {
            scalarField tau0(1), G0(1);
            stressModel.correct(scalarField(1, Zero), tau0, G0);
            diluteSlope_ = G0[0];
            diluteSlopeFormed_ = true;
        }
        perParcel_ = interpolation.perParcel(stress);
        if (perParcel_)
        {
            interpolation.responses(column_, sums, dt, response_);
            interpolation.faceShares
            (
                N, sums, theta, response_, shareV_, shareB_
            );
        }
        interpolation.inverseThetaStar
        (
            column_, sums.volume, shareV_, sums.thetaTilde, gas.rhoGPadded(),
            diluteSlope_, cloud.rhoS(), cloud.gx(), invThetaStar_
        );
    }

    const scalar alphaPacked = stressModel.alphaPacked();
    bool packed = false;
    scalarField thetaPrev;
    for (label iter = 0; ; ++iter)
    {
        assemble(dt, gas, cloud, sums, interpolation);
        if (filtered_)
        {
            if (gas.ends().open())
            {
                wideSystem_.solve(X_);
            }
            else
            {
                wideSystem_.solve
                (
                    X_,
                    [&](const label i)
                    {
                        filteredRow(i, a, sums.thetaTilde);
                    }
                );
            }
            residual_ = wideSystem_.residual();
        }
        else
        {
            system_.solve(X_);
            residual_ = system_.relativeResidual(X_);
        }

        if (!stress) break;
        if (!packed && iter == 0 && packingIterations_ > stressIterations_)
        {
            forAll(X_, i)
            {
                if (max(X_[i].y(), theta[i]) >= alphaPacked)
                {
                    packed = true;
                    ++packingSteps_;
                    break;
                }
            }
        }
        if (iter >= (packed ? packingIterations_ : stressIterations_)) break;
        scalarField thetaNew(N);
        forAll(X_, i)
        {
            thetaNew[i] = min(max(X_[i].y(), scalar(0)), scalar(0.9999));
        }
        if (iter > 0 && max(mag(thetaNew - thetaPrev)) < 1e-12) break;
        thetaPrev = thetaNew;
        stressModel.correct(thetaNew, tau_, G_);
        lineariseStress(thetaNew, true);
    }

    backSubstitute(gas, cloud, interpolation, forcing);
}


// ************************************************************************* //
