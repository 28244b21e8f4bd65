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
    The fused parcel pass of parcelCloud: one pass over the parcels per step
    (doc/scheme.md section 6.2). fusedSums (parcelCloudSums.C) forms the face
    sums from what this pass leaves.

    When D [6] depends on the parcel's species and its upwind cell [33]
    only (no Re term, one radius per species), every parcel of a species
    in segment k with v > 0 has the D of padded cell k + 1, and with
    v <= 0 that of cell k. The face sums [A1]-[A6] then follow from four
    sums per segment and species, sum vol and sum vol v for either sign,
    and these need no grid state: the move of step n forms them at the
    x~ = x^{n+1} + v^{n+1} dt of step n + 1. Each parcel is read and
    written once per step instead of read twice (sums, then move) with the
    drag evaluated twice.

    The parcels' new x, v and the face sums agree with those of
    twoPassMove and twoPassSums to round-off (the same D; the terms are
    grouped differently).

\*---------------------------------------------------------------------------*/

#include "parcelCloud.H"
#include "fusedParcelKernel.H"
#include "thetaRunSum.H"
#include "faceRunSum.H"
#include "simdKernels.H"
#include <algorithm>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::mppic1D::parcelCloud::sortKeys(labelList& key) const
{
    key.setSize(parcels_.size());
    if (!column_.uniform())
    {
        forAll(key, p)
        {
            key[p] = sortKey(p);
        }
        return;
    }

    // Uniform column: sortKey's operations (columnMesh::segment) in a loop
    // without the test of the column in it, which vectorises
    const label n = parcels_.size();
    const label N = column_.nCells(), nS = species_.size();
    const scalar xc0 = column_.xc()[0], rdx = column_.rdx();
    const scalar* __restrict__ x = parcels_.x().cdata();
    const speciesIndex* __restrict__ id = parcels_.typeId().cdata();
    label* __restrict__ k = key.data();
    for (label p = 0; p < n; ++p)
    {
        k[p] =
            parcelMotion::uniformSegment
            (
                parcelMotion::uniformCoordinate(x[p], xc0, rdx), N
            )*nS
          + id[p];
    }
}


bool Foam::mppic1D::parcelCloud::sorted() const
{
    // Without a key list: the check costs no memory, a sort 4 bytes a
    // parcel. A parcel out of order costs at most the two chunks it
    // spoils (their sums take the per-parcel path); below one such parcel
    // in a hundred chunks the sort would cost more than it saves
    const label n = parcels_.size();
    label last = 0, descents = 0;
    if (!column_.uniform())
    {
        for (label p = 0; p < n; ++p)
        {
            const label key = sortKey(p);
            descents += key < last;
            last = key;
        }
        return descents <= n/(100*chunk_);
    }

    // Uniform column: in loops without branches (simdKernels)
    descents = simdKernels::active().descents
    (
        n, parcels_.x().cdata(), parcels_.typeId().cdata(),
        column_.nCells(), species_.size(), column_.xc()[0], column_.rdx()
    );
    return descents <= n/(100*chunk_);
}


template<bool Move, bool MultiSpecies, bool PerParcelNumber>
void Foam::mppic1D::parcelCloud::fusedPass
(
    const scalar dt,
    const parcelForcing* forcing
)
{
    const label N = column_.nCells();
    const label nS = species_.size();
    const label n = parcels_.size();
    scalar* x = parcels_.x().data();
    scalar* v = parcels_.v().data();
    const scalar* nP = parcels_.nParticleData();
    const speciesIndex* id = parcels_.typeId().cdata();
    const scalar* rS = speciesRadius_.cdata();
    const scalar* volS = speciesVolume_.cdata();

    // [35] as v^{n+1} = B v^n + A per species, segment and sign of v^n
    if (Move)
    {
        dragBv_.setSize(2*nS*(N + 1));
        dragA_.setSize(2*nS*(N + 1));
        for (label sp = 0; sp < nS; ++sp)
        {
            for (label k = 0; k <= N; ++k)
            {
                for (label up = 0; up < 2; ++up)
                {
                    const label c = sp*(N + 2) + k + up;
                    const label i = 2*(sp*(N + 1) + k) + up;
                    dragBv_[i] = dragB_[c];
                    dragA_[i] =
                        dragB_[c]*(dt*forcing->acc[k])
                      + dragDtDb_[c]*forcing->uGas[k];
                }
            }
        }
    }

    nextSums_.setSize(4*(N + 1)*nS);
    nextPadTheta_.setSize(N + 2);
    nextSums_ = 0;
    nextPadTheta_ = 0;
    if (Move)
    {
        padTheta_ = 0;
    }

    const bool interp = Move && forcing->interpolated;
    const fusedParcelKernel kernel(column_);
    fusedParcelKernel::inputs in
    {
        dt, restitution_, dragBv_.cdata(), dragA_.cdata(),
        MultiSpecies ? id : nullptr,
        interp ? forcing->accLo.cdata() : nullptr,
        interp ? forcing->accHi.cdata() : nullptr,
        -1, maxParcelSpeed_
    };
    const label nChunks = (n + chunk_ - 1)/chunk_;
    const bool codesKnown = Move && chunkCodesValid_;
    chunkCodes_.setSize(nChunks);
    label kNew[chunkSize], kNext[chunkSize];
    scalar wNew[chunkSize], wNext[chunkSize], vol[chunkSize];
    scalar vMax[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    fusedParcelKernel::outputs out{kNew, wNew, kNext, wNext, vMax, -1};
    if (!MultiSpecies && !PerParcelNumber)
    {
        std::fill(vol, vol + chunkSize, volS[0]);
    }

    // theta^{n+1} [23] at x^{n+1}; at the next x~, theta [40] and the
    // face sums
    thetaRunSum thetaNew(padTheta_);
    thetaRunSum thetaNext(nextPadTheta_);
    faceRunSum faceNext(nextSums_, nS);

    for (label p0 = 0; p0 < n; p0 += chunk_)
    {
        const label m = min(chunk_, n - p0);
        const label chunk = p0/chunk_;
        if (Move)
        {
            in.code = codesKnown ? chunkCodes_[chunk] : -1;

            // The usual chunk, in one segment or two and of one species:
            // one loop
            if (!PerParcelNumber && kernel.inLanes(m, in))
            {
                const label sp = MultiSpecies ? (in.code >> 1)/(N + 1) : 0;
                const scalar volSp = volS[sp];
                fusedParcelKernel::laneSums sums;
                kernel.moveInLanes(p0, m, x, v, in, out, sums);
                chunkCodes_[chunk] = out.nextCode;
                ++chunksInLanes_;
                if (MultiSpecies && !(sums.newFits && sums.nextFits))
                {
                    std::fill(vol, vol + m, volSp);
                }

                // Per segment with parcels, lower first (as the run sums)
                const label k0 = sums.k, k1 = sums.k + sums.span;
                if (sums.newFits)
                {
                    const scalar nHi = sums.nHiNewTotal;
                    if (m > nHi)
                    {
                        thetaNew.addLanes(k0, m - nHi, volSp, sums.wNew[0]);
                    }
                    if (nHi > 0)
                    {
                        thetaNew.addLanes(k1, nHi, volSp, sums.wNew[1]);
                    }
                }
                else
                {
                    thetaNew.add(m, kNew, wNew, vol);
                }
                if (sums.nextFits)
                {
                    const scalar nHi = sums.nHiNextTotal;
                    for (label r = 0; r < 2; ++r)
                    {
                        const scalar nr = r ? nHi : m - nHi;
                        if (nr > 0)
                        {
                            thetaNext.addLanes
                            (
                                r ? k1 : k0, nr, volSp, sums.wNext[r]
                            );
                            faceNext.addLanes
                            (
                                (r ? k1 : k0)*nS + sp, nr, volSp,
                                sums.nUp[r], sums.vUp[r], sums.vDn[r]
                            );
                        }
                    }
                }
                else
                {
                    thetaNext.add(m, kNext, wNext, vol);
                    faceNext.add
                    (
                        m, kNext, MultiSpecies ? id + p0 : nullptr, vol,
                        v + p0
                    );
                }
                continue;
            }
            kernel.move(p0, m, x, v, in, out);
        }
        else
        {
            kernel.locateNext(p0, m, x, v, MultiSpecies ? id : nullptr, dt, out);
        }
        chunkCodes_[chunk] = out.nextCode;

        // Parcel volumes as parcelArrays::volume evaluates them
        if (MultiSpecies || PerParcelNumber)
        {
            for (label j = 0; j < m; ++j)
            {
                const label sp = MultiSpecies ? id[p0 + j] : 0;
                vol[j] =
                    PerParcelNumber
                  ? parcelArrays::volumeOf(nP[p0 + j], rS[sp])
                  : volS[sp];
            }
        }

        if (Move)
        {
            thetaNew.add(m, kNew, wNew, vol);
        }
        thetaNext.add(m, kNext, wNext, vol);
        faceNext.add(m, kNext, MultiSpecies ? id + p0 : nullptr, vol, v + p0);
    }
    if (Move)
    {
        chunksMoved_ += nChunks;
    }
    thetaNext.finish();
    faceNext.finish();
    nextSumsValid_ = true;
    chunkCodesValid_ = true;
    nextSumsDt_ = dt;

    if (!Move) return;

    thetaNew.finish();
    maxParcelSpeed_ =
        returnReduce(*std::max_element(vMax, vMax + 8), maxOp<scalar>());
}


void Foam::mppic1D::parcelCloud::fusedPass
(
    const scalar dt,
    const parcelForcing* forcing
)
{
    const bool multi = species_.size() > 1;
    const bool number = perParcelNumber_;

    #define callFusedPass(M)                                                 \
        if (multi && number) fusedPass<M, true, true>(dt, forcing);          \
        else if (multi) fusedPass<M, true, false>(dt, forcing);              \
        else if (number) fusedPass<M, false, true>(dt, forcing);             \
        else fusedPass<M, false, false>(dt, forcing);

    if (forcing)
    {
        callFusedPass(true)
    }
    else
    {
        callFusedPass(false)
    }

    #undef callFusedPass
}


// ************************************************************************* //
