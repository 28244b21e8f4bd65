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
    The parcel sums at the provisional positions x~ [24] that the grid
    system takes (parcelSums.H; doc/scheme.md sections 3.2 and 3.4), by
    either parcel pass: two passes locate every parcel's x~ and its drag
    [6], [31]-[33] here (draggedSums: in the vector kernels, the sums of a
    chunk in lanes); the fused pass has summed the parcels at x~ by
    species, segment and sign of v during the last move (nextSums_), and
    fusedSums forms the face sums from those with the drag per species and
    cell. Equation numbers [n] are those of Andrews & O'Rourke (1996).

    Sign convention: x points up and gx_ is the signed axial gravity, so
    the paper's -g is +gx_ here.

\*---------------------------------------------------------------------------*/

#include "parcelCloud.H"
#include "parcelForcing.H"
#include "processorSums.H"
#include "simdKernels.H"
#include "simdLanes.H"
#include "parcelMotion.H"
#include <algorithm>
#include <cstdlib>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::mppic1D::parcelCloud::moveFormsDrag() const
{
    return
        perParcelDrag_ && drag_->active() && interpolatedEps_
     && !drag_->law().f2 && !parcels_.radiusPerParcel();
}


Foam::mppic1D::simdKernels::dragInputs
Foam::mppic1D::parcelCloud::kernelDrag
(
    const columnGas& gas,
    const scalar dt
) const
{
    const bool drag = drag_->active();
    const dragLaw law =
        drag ? drag_->law() : dragLaw{false, 0, false, nullptr, nullptr, 0};

    // The volumes of radii per parcel and one nParticle (those of
    // parcelVolumes' kernel) formed by the kernels where D_s per parcel
    // reads the radii anyway
    const bool radiusVolumes =
        law.perRadius && parcels_.radiusPerParcel()
     && !parcels_.numberPerParcel() && speciesVolume_.size() == 1
     && parcels_.size() > 0;
    return
    {
        law, drag, gas.rhoGPadded().cdata(), gas.uFace().cdata(), dt,
        interpolatedEps_,
        species_.size() == 1 && !parcels_.radiusPerParcel(),
        radiusVolumes ? parcels_.nParticle(0) : 0
    };
}


void Foam::mppic1D::parcelCloud::provisionalChunk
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
) const
{
    const bool drag = drag_->active();

    // The drag per parcel in the vector kernels
    if (perParcelDrag_)
    {
        simdKernels::active().provisional
        (
            fusedParcelKernel(column_).uniform(), m, x, v, r,
            kernelDrag(gas, dt), k, w, D
        );
        return;
    }

    const scalarField& rhoGPadded = gas.rhoGPadded();
    const scalarField& uFace = gas.uFace();
    const bool slip = drag_->needsSlip();
    scalar uRel[chunkSize], rhoG[chunkSize];
    label epsCell[chunkSize];

    for (label j = 0; j < m; ++j)
    {
        // Provisional position [24], reflected like a real one (not at an
        // end the parcels leave through: beyond it x~ sums in the end cell)
        const scalar xt =
            parcelMotion::reflected
            (
                parcelMotion::advanced(x[j], v[j], dt), reflectLo_, reflectHi_
            );
        k[j] = column_.segment(xt);
        w[j] = column_.upperWeight(k[j], xt);

        if (drag)
        {
            // [31] S-weighted density, [32] gas velocity, [33] upwind
            // void fraction (the cell the parcel moves into), or that of
            // the cells of the segment interpolated at w
            rhoG[j] = (1 - w[j])*rhoGPadded[k[j]] + w[j]*rhoGPadded[k[j] + 1];
            epsCell[j] =
                interpolatedEps_ ? k[j] : v[j] > 0 ? k[j] + 1 : k[j];
            uRel[j] = slip ? mag(uFace[k[j]] - v[j]) : 0;
        }
    }

    if (drag)
    {
        drag_->D
        (
            m, r, uRel, rhoG, epsCell, interpolatedEps_ ? w : nullptr, D
        );
    }
}


void Foam::mppic1D::parcelCloud::twoPassSums
(
    const columnGas& gas,
    const scalar dt,
    parcelSums& sums
)
{
    const label n = parcels_.size();
    const scalarField& x = parcels_.x();
    const scalarField& v = parcels_.v();

    const bool drag = drag_->active();

    scalarField& sVol = sums.volume;
    scalarField& sB = sums.volumeB;
    scalarField& sDB = sums.volumeDB;
    scalarField& sDBV = volumeDBV_;
    padTheta_ = 0;
    sVol = 0;
    sB = 0;
    sDB = 0;
    sDBV = 0;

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
            gas, m, &x[p0], &v[p0], parcels_.radii(p0, m, r), dt, seg, w, D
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
                sVol[kF] += fVol;
                sB[kF] += fR;
                sDB[kF] += fDr;
                sDBV[kF] += fDrv;
                kF = k;
                fVol = fR = fDr = fDrv = 0;
            }
            fVol += vol[j];
            if (drag)
            {
                scalar volB, volDB, volDBV;
                dragLaw::faceTerms(dt, D[j], vol[j], v[p], volB, volDB, volDBV);
                fR += volB;
                fDr += volDB;
                fDrv += volDBV;
            }
        }
    }
    padTheta_[kT] += tLo;
    padTheta_[kT + 1] += tHi;
    sVol[kF] += fVol;
    sB[kF] += fR;
    sDB[kF] += fDr;
    sDBV[kF] += fDrv;

    completeSums(dt, sums);
}


void Foam::mppic1D::parcelCloud::parcelVolumes
(
    const label p0,
    const label m,
    scalar* vol
) const
{
    // speciesVolume_: as parcelArrays::volume evaluates it, to the last bit
    if (oneParcelVolume())
    {
        std::fill(vol, vol + m, speciesVolume_[0]);
        return;
    }

    // Radius per parcel, with nParticle per parcel or one species: in the
    // vector kernels (the operations of parcelArrays::volumes)
    if
    (
        m > 0 && parcels_.radiusPerParcel()
     && (parcels_.numberPerParcel() || speciesVolume_.size() == 1)
    )
    {
        float r[1];     // (radii per parcel: the stored ones, r unused)
        const scalar* nP = parcels_.nParticleData();
        simdKernels::active().volumes
        (
            m, nP ? nP + p0 : nullptr, nP ? 0 : parcels_.nParticle(p0),
            parcels_.radii(p0, m, r), vol
        );
        return;
    }
    parcels_.volumes(p0, m, vol);
}


bool Foam::mppic1D::parcelCloud::weightSkips()
{
    const char* env = std::getenv("MPPIC_WEIGHT_SKIP");
    if (!env || word(env) == "on")
    {
        return true;
    }
    if (word(env) != "off")
    {
        FatalErrorInFunction
            << "MPPIC_WEIGHT_SKIP " << env << ": on or off" << nl
            << exit(FatalError);
    }
    return false;
}


void Foam::mppic1D::parcelCloud::kernelSums
(
    const columnGas& gas,
    const scalar dt,
    const bool weights,
    const scalar beta,
    scalarField* const face[8],
    scalar* pad,
    scalar* keptD,
    const labelList* wanted,
    label* ranges
) const
{
    const label n = parcels_.size();
    const scalar* x = parcels_.x().cdata();
    const scalar* v = parcels_.v().cdata();
    const simdKernels& kernels = simdKernels::active();
    const label nT =
        weights ? simdKernels::nWeightedTerms : simdKernels::nTerms;

    // theta(x~) [40] and the face sums in runs of one segment, as
    // twoPassSums sums them: a chunk in two neighbouring segments adds its
    // lanes' totals, others parcel by parcel
    label seg[chunkSize];
    scalar w[chunkSize], vol[chunkSize], chunkD[chunkSize];
    scalar t[simdKernels::nWeightedTerms - 1][chunkSize];
    scalar lanes[2][simdKernels::nWeightedTerms][8];
    float r[chunkSize];
    label kRun = 0;
    scalar run[simdKernels::nWeightedTerms] = {};
    auto close = [&]()
    {
        for (label i = 0; i < 4; ++i)
        {
            if (face[i])
            {
                (*face[i])[kRun] += run[i];
            }
        }
        if (pad)
        {
            pad[kRun] += run[4];
            pad[kRun + 1] += run[5];
        }
        for (label i = simdKernels::nTerms; i < nT; ++i)
        {
            (*face[i - 2])[kRun] += run[i];
        }
        for (label i = 0; i < nT; ++i)
        {
            run[i] = 0;
        }
    };
    auto add = [&](const label k, const scalar term[])
    {
        if (k != kRun)
        {
            close();
            kRun = k;
        }
        for (label i = 0; i < nT; ++i)
        {
            run[i] += term[i];
        }
    };
    const bool oneVolume = oneParcelVolume();
    if (oneVolume)
    {
        parcelVolumes(0, chunkSize, vol);
    }

    const simdKernels::dragInputs in = kernelDrag(gas, dt);
    const simdKernels::weightInputs weighted{weights, beta};
    const fusedParcelKernel kernel(column_);

    // The one radius of all parcels written into r once
    if (in.oneRadius)
    {
        parcels_.radii(0, chunkSize, r);
    }

    // Whether none of the x~ [24] of parcels p .. p + mm - 1 lies in a
    // wanted segment: the range of their segments, as the sums locate
    // them (simdKernels::segmentRange)
    auto skippable = [&](const label p, const label mm)
    {
        label k0, k1;
        kernels.segmentRange(kernel.uniform(), mm, x + p, v + p, dt, k0, k1);
        return (*wanted)[k1] - (k0 > 0 ? (*wanted)[k0 - 1] : 0) == 0;
    };

    // The sums of parcels p .. p + mm - 1 (a chunk, or a run of its
    // blocks)
    auto sumParcels = [&](const label p, const label mm)
    {
        // (with in.volumeNumber: formed by the kernel)
        if (!oneVolume && in.volumeNumber == 0)
        {
            parcelVolumes(p, mm, vol);
        }

        label kMin, kMax;
        kernels.dragSums
        (
            kernel.uniform(), mm, x + p, v + p,
            in.oneRadius ? r : parcels_.radii(p, mm, r),
            vol, oneVolume, in, weighted, seg, w,
            keptD ? keptD + p : chunkD, kMin, kMax, t, lanes
        );
        if (ranges)
        {
            // (asked for without wanted only: p is a chunk's first parcel)
            ranges[2*(p/chunkSize)] = kMin;
            ranges[2*(p/chunkSize) + 1] = kMax;
        }
        if (kMax - kMin <= 1)
        {
            for (label h = 0; h <= kMax - kMin; ++h)
            {
                scalar total[simdKernels::nWeightedTerms];
                for (label i = 0; i < nT; ++i)
                {
                    total[i] = laneTotal(lanes[h][i]);
                }
                add(kMin + h, total);
            }
        }
        else
        {
            // Parcel by parcel in runs of one segment: each term's sum
            // takes the run's parcels in their order (the bits of adding
            // them one parcel at a time), the terms one after another
            // (their sums are apart: no sum waits on another's)
            const scalar* term[simdKernels::nWeightedTerms] = {vol};
            for (label i = 1; i < nT; ++i)
            {
                term[i] = t[i - 1];
            }
            for (label j = 0; j < mm;)
            {
                const label k = seg[j];
                label j1 = j + 1;
                while (j1 < mm && seg[j1] == k)
                {
                    ++j1;
                }
                if (k != kRun)
                {
                    close();
                    kRun = k;
                }
                for (label i = 0; i < nT; ++i)
                {
                    scalar sum = run[i];
                    for (label jj = j; jj < j1; ++jj)
                    {
                        sum += term[i][jj];
                    }
                    run[i] = sum;
                }
                j = j1;
            }
        }
    };

    // With wanted: a chunk that cannot be skipped whole is checked again
    // in blocks of 32 parcels (the parcels are sorted: a chunk of a small
    // case spans most of the column, a block a few segments), and its
    // runs of blocks that cannot be skipped are summed.
    // MPPIC_WEIGHT_SKIP=off sums every chunk (tests: the skips drop no
    // wanted parcel)
    const label block = 32;
    static const bool skips = weightSkips();
    for (label p0 = 0; p0 < n; p0 += chunkSize)
    {
        const label m = min(label(chunkSize), n - p0);
        if (!wanted || !skips)
        {
            sumParcels(p0, m);
            continue;
        }
        if (skippable(p0, m))
        {
            continue;
        }
        // Each block checked once; a run of blocks summed at its end
        label run0 = -1;
        for (label b = 0; b < m; b += block)
        {
            const bool skip = skippable(p0 + b, min(block, m - b));
            if (!skip && run0 < 0)
            {
                run0 = b;
            }
            else if (skip && run0 >= 0)
            {
                sumParcels(p0 + run0, b - run0);
                run0 = -1;
            }
        }
        if (run0 >= 0)
        {
            sumParcels(p0 + run0, m - run0);
        }
    }
    close();
}


void Foam::mppic1D::parcelCloud::draggedSums
(
    const columnGas& gas,
    const scalar dt,
    const bool weights,
    const scalar beta,
    parcelSums& sums
)
{
    // The sums of the terms of simdKernels::dragSums in their order: the
    // four face sums, (theta(x~) [40] below and above,) and the weights'
    // four
    scalarField* const face[8] =
    {
        &sums.volume, &sums.volumeB, &sums.volumeDB, &volumeDBV_,
        &sums.volumeLo, &sums.volumeHi, &sums.volumeBLo, &sums.volumeBHi
    };
    for (label i = 0; i < 4; ++i)
    {
        *face[i] = 0;
    }
    padTheta_ = 0;
    if (weights)
    {
        startWeightSums(sums);
    }
    // D kept for the move, unless the move forms it again
    const bool keep = !moveFormsDrag();
    parcelD_.setSize(keep ? parcels_.size() : 0);
    chunkRange_.setSize(2*((parcels_.size() + chunkSize - 1)/chunkSize));

    kernelSums
    (
        gas, dt, weights, beta, face, padTheta_.data(),
        keep ? parcelD_.data() : nullptr, nullptr, chunkRange_.data()
    );

    completeSums(dt, sums);
    if (weights)
    {
        completeWeightSums(sums);
    }
}


void Foam::mppic1D::parcelCloud::completeSums
(
    const scalar dt,
    parcelSums& sums
)
{
    const label N = column_.nCells();
    const bool drag = drag_->active();
    const scalar gx = gx_;
    scalarField& sVol = sums.volume;
    scalarField& sB = sums.volumeB;
    scalarField& sDB = sums.volumeDB;

    // The wall half cells are left out of [A1]-[A6] and [27b]
    for (scalarField* f : {&sVol, &sB, &sDB, &volumeDBV_})
    {
        (*f)[0] = 0;
        (*f)[N] = 0;
    }

    // [A2] and [A6] from the sums of vol D/(1+dt D) v, vol D/(1+dt D) and
    // vol/(1+dt D)
    if (drag)
    {
        forAll(volumeDBV_, k)
        {
            const scalar sDrv = volumeDBV_[k];
            sums.momentumDB[k] = sDrv + dt*gx*sDB[k];
            sums.forceDB[k] = sDrv - gx*sB[k];
        }
    }
    else
    {
        sB = sVol;
        sums.momentumDB = volumeDBV_;
        sums.forceDB = -gx*sVol;
    }

    // Parallel: every processor adds its parcels' share; one message
    sumOverProcessors
    (
        {&padTheta_, &sVol, &sB, &sDB, &sums.momentumDB, &sums.forceDB}
    );

    // theta(x~) [40]
    const scalar A = column_.area();
    forAll(sums.thetaTilde, i)
    {
        sums.thetaTilde[i] = padTheta_[i + 1]/(A*column_.dx()[i]);
    }
}


void Foam::mppic1D::parcelCloud::locateKept
(
    const fusedParcelKernel& kernel,
    const label m,
    const scalar* x,
    const scalar* v,
    const scalar dt,
    label* k,
    scalar* w
) const
{
    // The segment of x~ again, as the sums had it (the drag: not formed)
    const simdKernels::dragInputs locate
    {
        dragLaw{false, 0, false, nullptr, nullptr, 0}, false, nullptr,
        nullptr, dt, false, false, 0
    };
    simdKernels::active().provisional
    (
        kernel.uniform(), m, x, v, nullptr, locate, k, w, nullptr
    );
}


void Foam::mppic1D::parcelCloud::startWeightSums(parcelSums& sums) const
{
    const label N = column_.nCells();
    for
    (
        scalarField* s
      : {&sums.volumeLo, &sums.volumeHi, &sums.volumeBLo, &sums.volumeBHi}
    )
    {
        s->setSize(N + 1);
        *s = 0;
    }
}


void Foam::mppic1D::parcelCloud::completeWeightSums(parcelSums& sums) const
{
    // The half cells' parcels are left out, as of [A1]-[A6]
    const label N = column_.nCells();
    for
    (
        scalarField* s
      : {&sums.volumeLo, &sums.volumeHi, &sums.volumeBLo, &sums.volumeBHi}
    )
    {
        (*s)[0] = 0;
        (*s)[N] = 0;
    }

    // Parallel: every processor adds its parcels' share; one message
    sumOverProcessors
    (
        {&sums.volumeLo, &sums.volumeHi, &sums.volumeBLo, &sums.volumeBHi}
    );
}


void Foam::mppic1D::parcelCloud::formWeightSums
(
    const columnGas& gas,
    const scalar dt,
    const scalar beta,
    const scalar weightsBelow,
    parcelSums& sums
) const
{
    // doc/scheme.md section 5.2.2: a pass of its own over the parcels at
    // x~, with the segment, weight and D_p as the other sums have them
    // (formed again). A segment whose denser cell reaches weightsBelow
    // feels the filtered weights alone: its weight sums are multiplied by
    // 0 (stressInterpolation::faceShares), so they are not formed. wanted:
    // per segment, the count of wanted segments up to it (interior
    // segments 1 .. N-1; the half segments take no shares)
    startWeightSums(sums);
    const label N = column_.nCells();
    labelList& wanted = wantedSegments_;
    wanted.setSize(N + 1);
    wanted[0] = 0;
    for (label k = 1; k <= N; ++k)
    {
        const bool w =
            k < N && max(theta_[k - 1], theta_[k]) < weightsBelow;
        wanted[k] = wanted[k - 1] + (w ? 1 : 0);
    }

    // On a uniform column with the drag law's form: in the vector kernels
    // of the drag per parcel (their other sums not taken, D not kept)
    const bool law = !drag_->active() || drag_->law().available;
    if (column_.uniform() && law && !leaving_)
    {
        scalarField* const face[8] =
        {
            nullptr, nullptr, nullptr, nullptr,
            &sums.volumeLo, &sums.volumeHi, &sums.volumeBLo, &sums.volumeBHi
        };
        kernelSums(gas, dt, true, beta, face, nullptr, nullptr, &wanted);
        completeWeightSums(sums);
        return;
    }

    const label n = parcels_.size();
    const scalarField& x = parcels_.x();
    const scalarField& v = parcels_.v();
    const bool drag = drag_->active();
    scalar* sLo = sums.volumeLo.data();
    scalar* sHi = sums.volumeHi.data();
    scalar* sBLo = sums.volumeBLo.data();
    scalar* sBHi = sums.volumeBHi.data();
    scalar vol[chunkSize], w[chunkSize], D[chunkSize];
    float r[chunkSize];
    label seg[chunkSize];
    for (label p0 = 0; p0 < n; p0 += chunkSize)
    {
        const label m = min(label(chunkSize), n - p0);
        provisionalChunk
        (
            gas, m, &x[p0], &v[p0], parcels_.radii(p0, m, r), dt, seg, w, D
        );
        parcelVolumes(p0, m, vol);
        for (label j = 0; j < m; ++j)
        {
            const label k = seg[j];
            if (k == 0 || wanted[k] == wanted[k - 1]) continue;
            scalar lo, hi;
            parcelForcing::faceWeights(beta, w[j], lo, hi);
            // vol b as dragLaw::faceTerms forms it
            const scalar vb = drag ? vol[j]*(1/(1 + dt*D[j])) : vol[j];
            sLo[k] += vol[j]*lo;
            sHi[k] += vol[j]*hi;
            sBLo[k] += vb*lo;
            sBHi[k] += vb*hi;
        }
    }
    completeWeightSums(sums);
}


void Foam::mppic1D::parcelCloud::fusedSums
(
    const columnGas& gas,
    const scalar dt,
    parcelSums& sums
)
{
    const label N = column_.nCells();
    const label nS = species_.size();
    const bool drag = drag_->active();

    // D of each species in each padded cell: the drag model's own
    // per-parcel evaluation, given one parcel per cell
    dragB_.setSize(nS*(N + 2));
    dragDb_.setSize(nS*(N + 2));
    dragDtDb_.setSize(nS*(N + 2));
    if (drag)
    {
        List<float>& r = cellRadius_;
        scalarField& D = cellD_;
        if (cellIndex_.size() != N + 2)
        {
            r.setSize(N + 2);
            cellSlip_.setSize(N + 2, Zero);
            D.setSize(N + 2);
            cellIndex_ = identity(N + 2);
        }
        forAll(species_, s)
        {
            r = float(speciesRadius_[s]);
            drag_->D(N + 2, r.cdata(), cellSlip_.cdata(), gas.rhoGPadded().cdata(),
                cellIndex_.cdata(), nullptr, D.data());
            for (label c = 0; c < N + 2; ++c)
            {
                // As parcelSums and moveParcels code them
                const scalar dtD = dt*D[c];
                const scalar bc = 1/(1 + dtD);
                dragB_[s*(N + 2) + c] = bc;
                dragDb_[s*(N + 2) + c] = D[c]*bc;
                dragDtDb_[s*(N + 2) + c] = dtD*bc;
            }
        }
    }
    else
    {
        dragB_ = 1;
        dragDb_ = 0;
        dragDtDb_ = 0;
    }

    // Face sums: segment k's parcels with v > 0 take the D of padded cell
    // k + 1, the others that of cell k
    scalarField& sVol = sums.volume;
    scalarField& sB = sums.volumeB;
    scalarField& sDB = sums.volumeDB;
    scalarField& sDBV = volumeDBV_;
    padTheta_ = nextPadTheta_;
    sVol = 0;
    sB = 0;
    sDB = 0;
    sDBV = 0;
    for (label k = 0; k <= N; ++k)
    {
        for (label s = 0; s < nS; ++s)
        {
            const scalar* f = &nextSums_[4*(k*nS + s)];
            sVol[k] += f[0] + f[1];
            if (drag)
            {
                const label up = s*(N + 2) + k + 1, dn = s*(N + 2) + k;
                sB[k] += dragB_[up]*f[0] + dragB_[dn]*f[1];
                sDB[k] += dragDb_[up]*f[0] + dragDb_[dn]*f[1];
                sDBV[k] += dragDb_[up]*f[2] + dragDb_[dn]*f[3];
            }
        }
    }

    completeSums(dt, sums);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::mppic1D::parcelCloud::provisional
(
    const columnGas& gas,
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
            gas, m, &x[p0], &v[p0], parcels_.radii(p0, m, r), dt_, &seg[p0], w,
            &D[p0]
        );
    }
}


// ************************************************************************* //
