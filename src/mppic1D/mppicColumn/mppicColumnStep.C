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
    One time step of the MP-PIC scheme (doc/scheme.md section 3; the walls
    section 4). Equation numbers [n] are those of Andrews & O'Rourke
    (1996).

    Sign convention: x points up and gx_ is the signed axial gravity, so
    the paper's -g is +gx_ here.

\*---------------------------------------------------------------------------*/

#include "mppicColumn.H"
#include "thetaRunSum.H"
#include "simdKernels.H"
#include "logLine.H"
#include <chrono>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::mppic1D::mppicColumn::gridStateAtN()
{
    const label N = column_.nCells();

    if (!gasStateCurrent_)
    {
        gas_->correct(a_, theta_, p_, pa_, pb_);
    }
    gasStateCurrent_ = false;   // a_ and theta_ change in this step
    if (stress_->active())
    {
        stress_->correct(theta_, tau_, G_);
    }

    // Cell values padded with a ghost at each end (index = cell + 1); the
    // ghosts repeat the wall cells, which [31] and [33] take for the half
    // cells
    forAll(theta_, i)
    {
        padEps_[i + 1] = 1 - theta_[i];
        padRhoG_[i + 1] = gas_->active() ? a_[i]/(1 - theta_[i]) : 0;
    }
    padEps_[0] = padEps_[1];
    padEps_[N + 1] = padEps_[N];
    padRhoG_[0] = padRhoG_[1];
    padRhoG_[N + 1] = padRhoG_[N];
    if (drag_->active())
    {
        drag_->correct(padEps_);
    }

    // Largest sound speed of the state at n (for the acoustic Courant)
    soundSpeedMax_ = 0;
    if (gas_->active())
    {
        forAll(a_, i)
        {
            soundSpeedMax_ =
                max(soundSpeedMax_, gas_->soundSpeed(a_[i], theta_[i], p_[i]));
        }
    }

    // Gas velocity at the faces [32]; zero on the walls
    uF_ = 0;
    if (gas_->active())
    {
        for (label k = 1; k < N; ++k)
        {
            uF_[k] = 2*M_[k]/(a_[k - 1] + a_[k]);
        }
    }
}


void Foam::mppic1D::mppicColumn::provisionalChunk
(
    const label m,
    const scalar* x,
    const scalar* v,
    const float* r,
    const scalar dt,
    label* k,
    scalar* w,
    scalar* D
) const
{
    const bool drag = drag_->active();
    const bool slip = drag_->needsSlip();
    scalar uRel[chunkSize], rhoG[chunkSize];
    label epsCell[chunkSize];

    for (label j = 0; j < m; ++j)
    {
        // Provisional position [24], reflected like a real one
        const scalar xt =
            column_.reflected(parcelMotion::advanced(x[j], v[j], dt));
        k[j] = column_.segment(xt);
        w[j] = column_.upperWeight(k[j], xt);

        if (drag)
        {
            // [31] S-weighted density, [32] gas velocity, [33] upwind
            // void fraction (the cell the parcel moves into)
            rhoG[j] = (1 - w[j])*padRhoG_[k[j]] + w[j]*padRhoG_[k[j] + 1];
            epsCell[j] = v[j] > 0 ? k[j] + 1 : k[j];
            uRel[j] = slip ? mag(uF_[k[j]] - v[j]) : 0;
        }
    }

    if (drag)
    {
        drag_->D(m, r, uRel, rhoG, epsCell, D);
    }
}


void Foam::mppic1D::mppicColumn::provisional
(
    const scalarField& x,
    const scalarField& v,
    labelList& seg,
    scalarField& D
) const
{
    const label n = x.size();
    seg.setSize(n);
    D.setSize(n, Zero);
    scalar w[chunkSize];
    float r[chunkSize];
    for (label p0 = 0; p0 < n; p0 += chunkSize)
    {
        const label m = min(label(chunkSize), n - p0);
        provisionalChunk
        (
            m, &x[p0], &v[p0], parcels_.radii(p0, m, r), dt_, &seg[p0], w,
            &D[p0]
        );
    }
}


void Foam::mppic1D::mppicColumn::parcelSums(const scalar dt)
{
    const label n = parcels_.size();
    const scalarField& x = parcels_.x();
    const scalarField& v = parcels_.v();

    const bool drag = drag_->active();

    padTheta_ = 0;
    sVol_ = 0;
    sR_ = 0;
    sDr_ = 0;
    sDv_ = 0;
    sFr_ = 0;

    scalar vol[chunkSize], w[chunkSize], D[chunkSize];
    float r[chunkSize];
    label seg[chunkSize];

    // Run-length sums: consecutive parcels of one segment (the parcels
    // are kept sorted along the column) add into registers, and a segment's
    // totals go to memory once per run instead of once per parcel
    label kT = 0;
    scalar tLo = 0, tHi = 0;
    label kF = 0;
    scalar fVol = 0, fR = 0, fDr = 0, fDrv = 0;

    for (label p0 = 0; p0 < n; p0 += chunkSize)
    {
        const label m = min(label(chunkSize), n - p0);
        provisionalChunk
        (
            m, &x[p0], &v[p0], parcels_.radii(p0, m, r), dt, seg, w, D
        );

        // theta(x~) [40]
        for (label j = 0; j < m; ++j)
        {
            const label k = seg[j];
            vol[j] = parcels_.volume(p0 + j);
            if (k != kT)
            {
                padTheta_[kT] += tLo;
                padTheta_[kT + 1] += tHi;
                kT = k;
                tLo = tHi = 0;
            }
            tLo += (1 - w[j])*vol[j];
            tHi += w[j]*vol[j];
        }

        // T-weighted face sums of [A1]-[A6], [27b]; the half cells'
        // segments 0 and N are summed too but not used
        for (label j = 0; j < m; ++j)
        {
            const label p = p0 + j;
            const label k = seg[j];
            if (k != kF)
            {
                sVol_[kF] += fVol;
                sR_[kF] += fR;
                sDr_[kF] += fDr;
                sDv_[kF] += fDrv;
                kF = k;
                fVol = fR = fDr = fDrv = 0;
            }
            fVol += vol[j];
            if (drag)
            {
                const scalar b = 1/(1 + dt*D[j]);
                const scalar Db = D[j]*b;
                fR += vol[j]*b;
                fDr += vol[j]*Db;
                fDrv += vol[j]*Db*v[p];
            }
        }
    }
    padTheta_[kT] += tLo;
    padTheta_[kT + 1] += tHi;
    sVol_[kF] += fVol;
    sR_[kF] += fR;
    sDr_[kF] += fDr;
    sDv_[kF] += fDrv;

    completeSums(dt);
}


void Foam::mppic1D::mppicColumn::completeSums(const scalar dt)
{
    const label N = column_.nCells();
    const bool drag = drag_->active();
    const scalar gx = gx_;

    // The wall half cells are left out of [A1]-[A6] and [27b]
    for (scalarField* f : {&sVol_, &sR_, &sDr_, &sDv_})
    {
        (*f)[0] = 0;
        (*f)[N] = 0;
    }

    // [A2] and [A6] from the sums of vol D/(1+dt D) v, vol D/(1+dt D) and
    // vol/(1+dt D): sDv_ holds the first until here
    if (drag)
    {
        forAll(sDv_, k)
        {
            const scalar sDrv = sDv_[k];
            sDv_[k] = sDrv + dt*gx*sDr_[k];
            sFr_[k] = sDrv - gx*sR_[k];
        }
    }
    else
    {
        sR_ = sVol_;
        sFr_ = -gx*sVol_;
    }

    // Parallel: every processor adds its parcels' share; one message
    if (Pstream::parRun())
    {
        scalarField all(N + 2 + 5*(N + 1));
        SubList<scalar>(all, N + 2, 0) = padTheta_;
        label o = N + 2;
        for (const scalarField* f : {&sVol_, &sR_, &sDr_, &sDv_, &sFr_})
        {
            SubList<scalar>(all, N + 1, o) = *f;
            o += N + 1;
        }
        sumOverProcessors(all);
        padTheta_ = SubList<scalar>(all, N + 2, 0);
        o = N + 2;
        for (scalarField* f : {&sVol_, &sR_, &sDr_, &sDv_, &sFr_})
        {
            *f = SubList<scalar>(all, N + 1, o);
            o += N + 1;
        }
    }

    const scalar A = column_.area();
    forAll(thetaX_, i)
    {
        thetaX_[i] = padTheta_[i + 1]/(A*column_.dx()[i]);
    }
}


void Foam::mppic1D::mppicColumn::solveGrid(const scalar dt)
{
    const label N = column_.nCells();
    const scalarField& h = column_.h();
    const scalarField& dx = column_.dx();
    const scalar A = column_.area();
    const bool gas = gas_->active();
    const bool drag = drag_->active();
    const bool stress = stress_->active();
    const scalar rdtS = dt/rhoS_;

    // dt/dx per cell (each used three times)
    scalarField& dtDx = dtDx_;
    forAll(dtDx, i)
    {
        dtDx[i] = dt/dx[i];
    }

    // Explicit upwind convective term [16] per cell
    scalarField& conv = conv_;
    conv = 0;
    if (gas)
    {
        forAll(conv, i)
        {
            const scalar mm = 0.5*(M_[i] + M_[i + 1]);
            conv[i] = mm*(mm > 0 ? uF_[i] : uF_[i + 1]);
        }
    }

    // Linearisation constants: p~ = p0 + pa a + pb b, tau~ = t0 + G b
    scalarField& p0 = p0_;
    scalarField& t0 = t0_;
    t0 = 0;
    forAll(p0, i)
    {
        p0[i] = p_[i] - pa_[i]*a_[i] - pb_[i]*theta_[i];
        if (stress) t0[i] = tau_[i] - G_[i]*theta_[i];
    }

    // The paper linearises tau about theta^n [26]. With stressIterations
    // > 0 the stress is re-linearised about the last theta~ and the system
    // solved again (Newton on tau(theta~); the parcel sums, hence A..F, do
    // not change): a bed that a large step would push past close packing
    // then feels the full stress of where it goes
    scalarField thetaPrev;
    for (label iter = 0; ; ++iter)
    {

    // System rows: gas continuity [14] and particle continuity [39]
    Field<tensor2D>& L = system_.lower();
    Field<tensor2D>& D = system_.diag();
    Field<tensor2D>& U = system_.upper();
    Field<vector2D>& R = system_.source();
    L = Zero;
    U = Zero;
    D = tensor2D::I;
    forAll(R, i)
    {
        R[i] = vector2D(a_[i], thetaX_[i]);
    }

    for (label k = 1; k < N; ++k)
    {
        const label l = k - 1;
        const scalar Ah = A*h[k];

        // Coefficients [A1]-[A6] and theta_f [27b]
        const scalar thetaF = sVol_[k]/Ah;
        const scalar C = sR_[k]/Ah;
        const scalar E = sVol_[k] > 0 ? sR_[k]/sVol_[k] : 0;
        const scalar Df = sVol_[k] > 0 ? 1 - E : 0;
        const scalar F = rhoS_*sFr_[k]/Ah;
        const scalar abar = 0.5*(a_[l] + a_[k]);
        const scalar Ac = (gas && drag) ? rhoS_*sDr_[k]/(Ah*abar) : 0;
        const scalar B = drag ? rhoS_*sDv_[k]/Ah : 0;
        thetaF_[k] = thetaF;
        cA_[k] = Ac;
        cB_[k] = B;
        cC_[k] = C;
        cD_[k] = Df;
        cE_[k] = E;

        // Gas momentum [36]: M = m0 + mL & X_l + mR & X_k
        vector2D mL(Zero), mR(Zero);
        scalar m0 = 0;
        if (gas)
        {
            const scalar wM = dt/(1 + dt*Ac);
            m0 =
                wM
               *(
                    M_[k]/dt - (conv[k] - conv[l])/h[k] + B + abar*gx_
                  - (1 - C)*(p0[k] - p0[l])/h[k]
                  - Df*(t0[k] - t0[l])/h[k]
                );
            mL = vector2D
            (
                wM*(1 - C)*pa_[l],
                wM*((1 - C)*pb_[l] + Df*(stress ? G_[l] : 0))
            )/h[k];
            mR = -vector2D
            (
                wM*(1 - C)*pa_[k],
                wM*((1 - C)*pb_[k] + Df*(stress ? G_[k] : 0))
            )/h[k];
        }

        // Particle correction flux [42]: Q = q0 + qL & X_l + qR & X_k
        const scalar GL = stress ? G_[l] : 0;
        const scalar GR = stress ? G_[k] : 0;
        const scalar q0 =
            rdtS
           *(
                Ac*m0 - C*(p0[k] - p0[l])/h[k] - E*(t0[k] - t0[l])/h[k] - F
            );
        const vector2D qL
        (
            rdtS*(Ac*mL.x() + C*pa_[l]/h[k]),
            rdtS*(Ac*mL.y() + (C*pb_[l] + E*GL)/h[k])
        );
        const vector2D qR
        (
            rdtS*(Ac*mR.x() - C*pa_[k]/h[k]),
            rdtS*(Ac*mR.y() - (C*pb_[k] + E*GR)/h[k])
        );

        m0_[k] = m0;
        q0_[k] = q0;
        mL_[k] = mL;
        mR_[k] = mR;
        qL_[k] = qL;
        qR_[k] = qR;

        // Face k is the upper face of cell l and the lower face of cell k
        const tensor2D JL(mL.x(), mL.y(), qL.x(), qL.y());
        const tensor2D JR(mR.x(), mR.y(), qR.x(), qR.y());
        const vector2D f0(m0, q0);

        const scalar cl = dtDx[l];
        D[l] += cl*JL;
        U[l] = cl*JR;
        R[l] -= cl*f0;

        const scalar ck = dtDx[k];
        D[k] -= ck*JR;
        L[k] = -ck*JL;
        R[k] += ck*f0;
    }

    system_.solve(X_);
    residual_ = system_.relativeResidual(X_);

    if (!stress || iter >= stressIterations_) break;
    scalarField thetaNew(N);
    forAll(X_, i) thetaNew[i] = min(max(X_[i].y(), scalar(0)), scalar(0.9999));
    if (iter > 0 && max(mag(thetaNew - thetaPrev)) < 1e-12) break;
    thetaPrev = thetaNew;
    stress_->correct(thetaNew, tau_, G_);
    forAll(t0, i) t0[i] = tau_[i] - G_[i]*thetaNew[i];
    }

    // Back-substitution: p~ [21], tau~ [26], M^{n+1} [36], Q [42]
    forAll(X_, i)
    {
        const scalar b = X_[i].y();
        pTilde_[i] = p0[i] + pa_[i]*X_[i].x() + pb_[i]*b;
        tauTilde_[i] = stress ? t0[i] + G_[i]*b : 0;
    }

    scalarField& Mnew = Mnew_;
    Mnew = 0;
    for (label k = 1; k < N; ++k)
    {
        const label l = k - 1;
        Mnew[k] = m0_[k] + (mL_[k] & X_[l]) + (mR_[k] & X_[k]);
        Q_[k] = q0_[k] + (qL_[k] & X_[l]) + (qR_[k] & X_[k]);

        // Per segment for [35]: u~_G [30] (denominator at n, as in [A1])
        uT_[k] = gas ? Mnew[k]/(0.5*(a_[l] + a_[k])) : 0;
        const scalar gradP = (pTilde_[k] - pTilde_[l])/h[k];
        const scalar gradTau =
            (stress && thetaF_[k] > 0)
          ? (tauTilde_[k] - tauTilde_[l])/(h[k]*thetaF_[k])
          : 0;
        acc_[k] = gx_ - (gradP + gradTau)/rhoS_;
    }

    // Wall half cells: u~_G = 0, gradients of the adjacent interior face
    // and its theta_f (the wall cell's theta where that face has none)
    const label wallCell[2] = {0, N - 1};
    const label wallSeg[2] = {0, N};
    const label nextFace[2] = {1, N - 1};
    for (label side = 0; side < 2; ++side)
    {
        const label f = nextFace[side];
        const scalar thf =
            thetaF_[f] > 0 ? thetaF_[f] : theta_[wallCell[side]];
        const scalar gradP = (pTilde_[f] - pTilde_[f - 1])/h[f];
        const scalar gradTau =
            (stress && thf > 0)
          ? (tauTilde_[f] - tauTilde_[f - 1])/(h[f]*thf)
          : 0;
        uT_[wallSeg[side]] = 0;
        acc_[wallSeg[side]] = gx_ - (gradP + gradTau)/rhoS_;
    }

    if (interpolatesStress())
    {
        interpolateStress();
    }

    // Gas continuity [14] in flux form with the back-substituted fluxes:
    // equal to the solve's a^{n+1} up to its residual, and conserving the
    // gas mass to round-off whatever that residual
    if (gas)
    {
        forAll(a_, i)
        {
            a_[i] -= dtDx[i]*(Mnew[i + 1] - Mnew[i]);
        }
    }
    M_ = Mnew;
}


void Foam::mppic1D::mppicColumn::interpolateStress()
{
    // doc/scheme.md section 5.2. The paper's force on a parcel in segment
    // k is the stress gradient across face k alone. Where segments
    // alternate full and empty the cells either side of an empty one are
    // not coupled, and a bed can come to rest held up by a saw-tooth
    // stress (Ps 500: wall theta 0.31 for 0.44), or a fine grid cluster
    // into every other segment. Here the stress acceleration is also
    // interpolated between the segments' midpoints, towards an empty
    // neighbour taking that segment's gradient over the mean theta of its
    // two cells; with sparse only towards a neighbour holding less than
    // half the own segment's particles, by 1 - 2 theta_f(neighbour)/
    // theta_f(own), so that evenly filled segments (a bed) keep the
    // paper's force. The blend is explicit (the grid solve does not
    // foresee it): at a stiff bed top it keeps some parcels moving
    // (problem 8: 27 of 500 at up to 2 mm/s at 60 s, where the face force
    // rests; a factor 1 - theta_f ratio would leave 419 moving)
    const label N = column_.nCells();
    const scalarField& h = column_.h();
    scalarField accT(N + 1, Zero);
    for (label k = 1; k < N; ++k)
    {
        const scalar th =
            thetaF_[k] > 0 ? thetaF_[k] : 0.5*(theta_[k - 1] + theta_[k]);
        if (th > 0)
        {
            accT[k] = -(tauTilde_[k] - tauTilde_[k - 1])/(h[k]*th*rhoS_);
        }
    }
    accT[0] = accT[1];
    accT[N] = accT[N - 1];

    accLo_.setSize(N + 1);
    accHi_.setSize(N + 1);
    accLo_ = 0;
    accHi_ = 0;
    const bool linear = stressForce_ == stressForce::linear;
    for (label k = 1; k < N; ++k)
    {
        if (!(thetaF_[k] > 0)) continue;
        const scalar fLo =
            linear ? 1 : max(scalar(0), 1 - 2*thetaF_[k - 1]/thetaF_[k]);
        const scalar fHi =
            linear ? 1 : max(scalar(0), 1 - 2*thetaF_[k + 1]/thetaF_[k]);
        accLo_[k] = fLo*(accT[k - 1] - accT[k]);
        accHi_[k] = fHi*(accT[k + 1] - accT[k]);
    }
}


void Foam::mppic1D::mppicColumn::moveParcels(const scalar dt)
{
    const bool interp = interpolatesStress();
    const label n = parcels_.size();
    scalarField& x = parcels_.x();
    scalarField& v = parcels_.v();
    const bool drag = drag_->active();
    const scalar e = restitution_;

    padTheta_ = 0;
    scalar vMax = 0;
    thetaRunSum thetaNew(padTheta_);

    label seg[chunkSize], kNew[chunkSize];
    scalar w[chunkSize], D[chunkSize], wNew[chunkSize], vol[chunkSize];
    float r[chunkSize];

    for (label p0 = 0; p0 < n; p0 += chunkSize)
    {
        // Segment and drag of x~ again, as parcelSums had them: cheaper
        // than storing them per parcel (memory traffic)
        const label m = min(label(chunkSize), n - p0);
        provisionalChunk
        (
            m, &x[p0], &v[p0], parcels_.radii(p0, m, r), dt, seg, w, D
        );

        for (label j = 0; j < m; ++j)
        {
            const label p = p0 + j;
            const label k = seg[j];

            // The stress acceleration interpolated within the segment
            // (stressInterpolation sparse or linear)
            scalar ak = acc_[k];
            if (interp)
            {
                ak +=
                    w[j] < 0.5
                  ? (0.5 - w[j])*accLo_[k]
                  : (w[j] - 0.5)*accHi_[k];
            }

            // [35], coded with 1/(1 + dt D) and dt D/(1 + dt D) so that
            // D = 1e20 stays finite
            scalar vn;
            if (drag)
            {
                const scalar dtD = dt*D[j];
                const scalar b = 1/(1 + dtD);
                vn = b*(v[p] + dt*ak) + dtD*b*uT_[k];
            }
            else
            {
                vn = v[p] + dt*ak;
            }

            // [19] from x^n, reflected at the walls
            scalar xn = parcelMotion::advanced(x[p], vn, dt);
            column_.reflect(xn, vn, e);
            x[p] = xn;
            v[p] = vn;
            vMax = max(vMax, mag(vn));

            kNew[j] = column_.segment(xn);
            wNew[j] = column_.upperWeight(kNew[j], xn);
            vol[j] = parcels_.volume(p);
        }

        // theta^{n+1} [23] for the next step
        thetaNew.add(m, kNew, wNew, vol);
    }
    thetaNew.finish();

    maxParcelSpeed_ = returnReduce(vMax, maxOp<scalar>());

    if (transferDue() && transferParcels())
    {
        // theta^{n+1} from the parcels each processor holds after the
        // transfer, in their order: what a restart recomputes
        volumeFraction(theta_);
        return;
    }
    sumOverProcessors(padTheta_);

    const scalar A = column_.area();
    forAll(theta_, i)
    {
        theta_[i] = padTheta_[i + 1]/(A*column_.dx()[i]);
    }
}


void Foam::mppic1D::mppicColumn::checkFinite() const
{
    // Finite, theta below 1 (the gas keeps a volume) and, with a gas, a
    // positive gas density: anything else is a step beyond what the
    // linearised scheme can take
    bool ok = std::isfinite(residual_);
    const bool gas = gas_->active();
    forAll(a_, i)
    {
        ok =
            ok && std::isfinite(a_[i]) && std::isfinite(theta_[i])
         && theta_[i] < 1 && (!gas || a_[i] > 0);
    }
    // Past close packing by more than the tolerance: the step has pushed
    // parcels further than the linearised stress can hold them back
    const scalar thetaMax = max(theta_);
    const scalar thetaLimit = stress_->alphaPacked()*(1 + packingTolerance_);
    if (ok && stress_->active() && thetaMax > thetaLimit)
    {
        const label i = findMax(theta_);
        FatalErrorInFunction
            << "The particle volume fraction " << thetaMax << " in cell " << i
            << " (x = " << column_.xc()[i] << " m) at time "
            << column_.mesh().time().timeName()
            << " exceeds close packing alphaPacked "
            << stress_->alphaPacked() << " by more than packingTolerance "
            << packingTolerance_ << nl
            << "    Nothing of this step is written. Reduce deltaT in"
            << " system/controlDict, or set stressIterations (e.g. 3) in"
            << " constant/cloudProperties" << nl
            << exit(FatalError);
    }

    if (!ok)
    {
        FatalErrorInFunction
            << "The solution is no longer finite or physical at time "
            << column_.mesh().time().timeName() << ": max theta "
            << max(theta_) << ", min gas density eps rho_G " << min(a_)
            << ", grid residual " << residual_ << nl
            << "    Nothing of this step is written; the time step "
            << column_.mesh().time().deltaTValue() << " s is too large"
            << " for the linearised scheme here." << nl
            << "    Reduce deltaT in system/controlDict" << nl
            << exit(FatalError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::mppic1D::mppicColumn::reportTiming() const
{
    if (!steps_) return;
    const scalar ps = returnReduce(parcelSteps_, sumOp<scalar>());
    const scalar tParcels =
        returnReduce(timeSums_ + timeMove_, maxOp<scalar>());
    Info<< "Timing over " << steps_ << " steps (all but the first) of "
        << ps/steps_
        << " parcels:" << nl
        << "    parcel work " << 1e9*tParcels/max(ps, 1.0)
        << " ns per parcel-step (sums " << 1e9*timeSums_/max(ps, 1.0)
        << ", move " << 1e9*timeMove_/max(ps, 1.0) << ", this processor)"
        << nl
        << "    fastest step " << 1e9*fastestStep_
        << " ns per parcel-step (this processor)" << nl
        << "    parcel loops " << simdKernels::active().name
        << " (registers of " << simdKernels::active().width
        << (simdKernels::active().width > 1 ? " doubles)" : " double)") << nl
        << "    grid solve " << 1e6*timeGrid_/steps_ << " us per step, "
        << 1e9*timeGrid_/(steps_*column_.nCells()) << " ns per cell"
        << nl;
    const scalar moved = returnReduce(chunksMoved_, sumOp<scalar>());
    if (moved > 0)
    {
        Info<< "    fused pass: "
            << 100*returnReduce(chunksInLanes_, sumOp<scalar>())/moved
            << "% of " << moved << " chunk moves in one loop" << nl;
    }
    Info<< endl;
}


void Foam::mppic1D::mppicColumn::evolve()
{
    const scalar dt = column_.mesh().time().deltaTValue();
    const label N = column_.nCells();

    // Size the per-cell and per-face arrays kept between steps (at the
    // first step; the stages' temporaries are allocated per step)
    dt_ = dt;
    if (system_.size() != N)
    {
        for (scalarField* f : {&p_, &pa_, &pb_, &pTilde_, &tauTilde_,
            &thetaX_, &dtDx_, &conv_, &p0_, &t0_})
        {
            f->setSize(N, Zero);
        }
        tau_.setSize(N, Zero);
        G_.setSize(N, Zero);
        for (scalarField* f : {&padTheta_, &padRhoG_, &padEps_})
        {
            f->setSize(N + 2, Zero);
        }
        for (scalarField* f : {&uF_, &sVol_, &sR_, &sDr_, &sDv_, &sFr_,
            &cA_, &cB_, &cC_, &cD_, &cE_, &thetaF_, &m0_, &q0_,
            &uT_, &acc_, &Mnew_})
        {
            f->setSize(N + 1, Zero);
        }
        for (Field<vector2D>* f : {&mL_, &mR_, &qL_, &qR_})
        {
            f->setSize(N + 1, Zero);
        }
        system_.resize(N);
    }

    // Wall time of the stages (reportTiming)
    typedef std::chrono::steady_clock clock;
    auto seconds = [](clock::time_point a, clock::time_point b)
    {
        return std::chrono::duration<double>(b - a).count();
    };
    const clock::time_point t0 = clock::now();

    // The fused pass sums the parcels at x~ during the last move; without
    // that move (first step, restart, transfer, new time step) one pass
    // of sums only, in the parcels' order before the sort below, as the
    // uninterrupted run had them: a restart then repeats it bit for bit
    if (fused_ && !(nextSumsValid_ && nextSumsDt_ == dt))
    {
        fusedPass(dt, false);
    }

    // Keep the parcels sorted along the column: the run-length sums then
    // touch memory once per segment. Scheduled by the time index, so a
    // restart sorts at the same steps as the uninterrupted run
    const label timeIndex = column_.mesh().time().timeIndex();
    if (sortInterval_ > 0 && timeIndex % sortInterval_ == 0 && !sorted())
    {
        labelList key;
        sortKeys(key);
        parcels_.sort(key, (N + 1)*species_.size());
        chunkCodesValid_ = false;
    }

    gridStateAtN();
    if (fused_)
    {
        fusedSums(dt);
    }
    else
    {
        parcelSums(dt);
    }
    const clock::time_point t1 = clock::now();
    solveGrid(dt);
    const clock::time_point t2 = clock::now();
    const label nParcels = parcels_.size();
    if (fused_)
    {
        fusedPass(dt, true);
    }
    else
    {
        moveParcels(dt);
    }
    const clock::time_point t3 = clock::now();

    // The first step of a run is not timed: it waits at its first
    // reduction for every processor to finish starting, and it locates
    // the parcels once more (the fused pass's first sums)
    if (!timing_)
    {
        timing_ = true;
        checkFinite();
        logStep(dt);
        return;
    }
    timeSums_ += seconds(t0, t1);
    timeGrid_ += seconds(t1, t2);
    timeMove_ += seconds(t2, t3);
    if (nParcels > 0)
    {
        const scalar perParcel =
            (seconds(t0, t1) + seconds(t2, t3))/nParcels;
        fastestStep_ = steps_ ? min(fastestStep_, perParcel) : perParcel;
    }
    parcelSteps_ += nParcels;
    ++steps_;
    checkFinite();
    logStep(dt);
}


void Foam::mppic1D::mppicColumn::logStep(const scalar dt) const
{
    // Courant numbers, volume fraction range, grid solve
    const label N = column_.nCells();
    const scalar dxMin = min(column_.dx());
    scalar CoGas = 0, CoAc = soundSpeedMax_;
    if (gas_->active())
    {
        for (label k = 1; k < N; ++k)
        {
            CoGas = max(CoGas, mag(2*M_[k]/(a_[k - 1] + a_[k])));
        }
    }
    logLine line;
    line<< "Courant Number parcels max: " << maxParcelSpeed_*dt/dxMin
        << " gas max: " << CoGas*dt/dxMin
        << " acoustic max: " << CoAc*dt/dxMin << "\n"
        << "alpha." << cloudName_.c_str() << " min: " << min(theta_)
        << " max: " << max(theta_) << "\n"
        << "blockThomas:  Solving for (alphaRho.air alpha."
        << cloudName_.c_str()
        << "), Initial residual = 1, Final residual = " << residual_
        << ", No Iterations 1\n";
    static_cast<OSstream&>(Info)<< line;
}


// ************************************************************************* //
