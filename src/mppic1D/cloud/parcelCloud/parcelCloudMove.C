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
    The parcel update of the two-pass step (doc/scheme.md section 3.6):
    [35] with the grid solve's forcing, [19] from x^n, reflected at the
    walls (section 4.3), and the parcel volume per cell at x^{n+1} for
    theta^{n+1} [23]. Parcels beyond an end they leave through (section
    4.5) are removed and counted. draggedMove is the same update in the
    vector kernels (simdKernels::moveDragged), for the drag per parcel
    (section 6.2), with the D that draggedSums kept or formed again
    (moveFormsDrag). Equation numbers [n] are those of Andrews & O'Rourke
    (1996).

\*---------------------------------------------------------------------------*/

#include "parcelCloud.H"
#include "thetaRunSum.H"
#include "simdKernels.H"
#include "simdLanes.H"
#include <algorithm>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::mppic1D::parcelCloud::twoPassMove
(
    const columnGas& gas,
    const scalar dt,
    const parcelForcing& forcing
)
{
    const bool interp = forcing.interpolated;
    const scalarField& acc = forcing.acc;
    const scalarField& uGas = forcing.uGas;
    const label n = parcels_.size();
    scalarField& x = parcels_.x();
    scalarField& v = parcels_.v();
    const bool drag = drag_->active();
    const scalar e = restitution_;

    padTheta_ = 0;
    scalar vMax = 0;
    const scalar me = -e;
    const scalar xLo = column_.xMin(), xHi = column_.xMax();

    // Parcels leaving the column this step: count, particles, mass
    DynamicList<label> gone;
    scalar goneParticles = 0, goneMass = 0;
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
            gas, m, &x[p0], &v[p0], parcels_.radii(p0, m, r), dt, seg, w, D
        );

        for (label j = 0; j < m; ++j)
        {
            const label p = p0 + j;
            const label k = seg[j];

            // The stress acceleration interpolated within the segment
            // (stressInterpolation sparse or linear)
            scalar ak = acc[k];
            if (interp)
            {
                ak +=
                    w[j] < 0.5
                  ? (0.5 - w[j])*forcing.accLo[k]
                  : (w[j] - 0.5)*forcing.accHi[k];
            }

            // [35]
            scalar vn;
            if (drag)
            {
                vn =
                    parcelMotion::draggedVelocity
                    (
                        scalar(1), dt, D[j], v[p], ak, uGas[k]
                    );
            }
            else
            {
                vn = v[p] + dt*ak;
            }

            // [19] from x^n, reflected at the walls (and at the ends the
            // parcels do not leave through)
            scalar xn = parcelMotion::advanced(x[p], vn, dt);
            parcelMotion::reflectMoved(me, reflectLo_, reflectHi_, xn, vn);
            x[p] = xn;
            v[p] = vn;
            vMax = max(vMax, mag(vn));

            kNew[j] = column_.segment(xn);
            wNew[j] = column_.upperWeight(kNew[j], xn);
            vol[j] = parcels_.volume(p);

            // Beyond an end it leaves through: out of theta^{n+1}, removed
            if (leaving_ && (xn < xLo || xn > xHi))
            {
                gone.append(p);
                goneParticles += parcels_.nParticle(p);
                goneMass += rhoS_*vol[j];
                vol[j] = 0;
            }
        }

        // theta^{n+1} [23] for the next step
        thetaNew.add(m, kNew, wNew, vol);
    }
    thetaNew.finish();

    maxParcelSpeed_ = returnReduce(vMax, maxOp<scalar>());

    if (leaving_)
    {
        // Remove the parcels that left, keeping the order of the others
        if (gone.size())
        {
            label q = gone[0];
            label g = 0;
            for (label p = gone[0]; p < n; ++p)
            {
                if (g < gone.size() && gone[g] == p)
                {
                    ++g;
                    continue;
                }
                parcels_.copy(p, q++);
            }
            parcels_.setSize(q);
        }

        // Over all processors each step, so that every processor holds
        // the totals a restart continues
        vector left(gone.size(), goneParticles, goneMass);
        reduce(left, sumOp<vector>());
        leftParcels_ += left.x();
        leftParticles_ += left.y();
        leftMass_ += left.z();
    }
}


void Foam::mppic1D::parcelCloud::draggedMove
(
    const columnGas& gas,
    const scalar dt,
    const parcelForcing& forcing
)
{
    const label n = parcels_.size();
    scalar* x = parcels_.x().data();
    scalar* v = parcels_.v().data();
    const bool interp = forcing.interpolated;
    const simdKernels& kernels = simdKernels::active();
    const fusedParcelKernel kernel(column_);
    const bool formD = moveFormsDrag();
    const simdKernels::dragInputs law = kernelDrag(gas, dt);
    const simdKernels::draggedMove in
    {
        forcing.acc.cdata(),
        interp ? forcing.accLo.cdata() : nullptr,
        interp ? forcing.accHi.cdata() : nullptr,
        forcing.uGas.cdata(), dt, restitution_, drag_->active(),
        formD ? &law : nullptr, formD ? 0 : law.volumeNumber
    };

    // The D of draggedSums: kept, or formed again of the radii as stored
    // (those of the species, or the one all parcels share)
    const scalar* D = formD ? nullptr : parcelD_.cdata();
    float r[chunkSize];
    const bool radii = (formD && !law.oneRadius) || in.volumeNumber > 0;
    if (formD && law.oneRadius)
    {
        parcels_.radii(0, 1, r);
    }

    padTheta_ = 0;
    thetaRunSum thetaNew(padTheta_);
    label seg[chunkSize], kNew[chunkSize];
    scalar w[chunkSize], wNew[chunkSize], vol[chunkSize];
    scalar vMax[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    const bool oneVolume = oneParcelVolume();
    if (oneVolume)
    {
        parcelVolumes(0, chunkSize, vol);
    }

    // The segments of each chunk's x~ that draggedSums found: a chunk in
    // one, with D kept and the stress acceleration not interpolated, is
    // not located again
    const bool ranges =
        D && drag_->active() && !interp
     && chunkRange_.size() == 2*((n + chunkSize - 1)/chunkSize);

    for (label p0 = 0; p0 < n; p0 += chunkSize)
    {
        // Segment of x~, and the D of draggedSums
        const label m = min(label(chunkSize), n - p0);
        const label* kRange = chunkRange_.cdata() + 2*(p0/chunkSize);
        const bool one = ranges && kRange[0] == kRange[1];
        if (!one)
        {
            locateKept(kernel, m, x + p0, v + p0, dt, seg, w);
        }
        // The volumes of a chunk that differ (null: one), for a chunk in
        // one segment that the kernel sums for theta^{n+1} (with
        // in.volumeNumber: formed there, here only where it does not sum)
        bool same = oneVolume;
        const bool formVolumes = !oneVolume && in.volumeNumber == 0;
        if (formVolumes)
        {
            parcelVolumes(p0, m, vol);
            same = sameVolume(m, vol);
        }
        label kNewRange[2], summed;
        scalar theta[3][8];
        kernels.moveDragged
        (
            kernel.uniform(), m, x + p0, v + p0, one ? nullptr : seg, w,
            D ? D + p0 : nullptr, radii ? parcels_.radii(p0, m, r) : r, in,
            one ? kRange[0] : 0, same ? nullptr : vol, kNew, wNew, kNewRange,
            vMax, theta, summed
        );

        // theta^{n+1} [23] for the next step: the kernel's lanes, or from
        // the segments and weights of x^{n+1} (the range known: thetaRunSum
        // need not scan the chunk; thetaRunSum::add's choice)
        if (!oneVolume && !formVolumes && summed != 2)
        {
            parcelVolumes(p0, m, vol);
            same = sameVolume(m, vol);
        }
        if (summed == 1)
        {
            thetaNew.addSegmentLanes
            (
                m, kNewRange[0], kNewRange[1], vol[0], theta
            );
        }
        else if (summed == 2)
        {
            thetaNew.addVolumeLanes(kNewRange[0], theta);
        }
        else
        {
            thetaNew.add
            (
                m, kNew, wNew, vol, kNewRange[0], kNewRange[1],
                kNewRange[1] - kNewRange[0] <= 1 && same
            );
        }
    }
    thetaNew.finish();

    maxParcelSpeed_ =
        returnReduce(*std::max_element(vMax, vMax + 8), maxOp<scalar>());
}


// ************************************************************************* //
