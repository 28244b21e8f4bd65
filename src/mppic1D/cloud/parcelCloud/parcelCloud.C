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
    The particles of the column (parcelCloud.H): construction, volume
    fractions, and the parcel stages of a step, dispatched to the two
    passes (parcelCloudSums.C, parcelCloudMove.C) or the fused pass
    (parcelCloudFused.C).

\*---------------------------------------------------------------------------*/

#include "parcelCloud.H"
#include "checkedRead.H"
#include "thetaRunSum.H"
#include "simdKernels.H"
#include "processorSums.H"
#include "parcelTransfer.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::mppic1D::parcelCloud::readDragVoidFraction
(
    const dictionary& cloudDict
)
{
    // upwind: the paper's [33], the void fraction of the cell the parcel
    // moves into; interpolated: between the two cells of its segment with
    // the hat weights of x~ (doc/scheme.md 3.2)
    const word v = cloudDict.getOrDefault<word>("dragVoidFraction", "upwind");
    if (v != "upwind" && v != "interpolated")
    {
        FatalIOErrorInFunction(cloudDict)
            << "dragVoidFraction " << v << " in " << cloudDict.name()
            << " is not one of " << wordList({"upwind", "interpolated"})
            << nl
            << exit(FatalIOError);
    }
    return v == "interpolated";
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::mppic1D::parcelCloud::parcelCloud
(
    const columnMesh& column,
    const dictionary& cloudDict,
    const dictionary& gasDict,
    const columnEnds& ends,
    const scalar gx
)
:
    column_(column),
    dict_(cloudDict),
    name_(cloudDict.getOrDefault<word>("cloudName", "particles")),
    rhoS_(getPositive(cloudDict, "rho")),
    restitution_
    (
        getInRangeOrDefault(cloudDict, "restitution", 0, 0, 1)
    ),
    reflectLo_(ends[0].particlesLeave() ? -GREAT : column.xMin()),
    reflectHi_(ends[1].particlesLeave() ? GREAT : column.xMax()),
    leaving_(ends.particlesLeave()),
    leftParcels_(0),
    leftParticles_(0),
    leftMass_(0),
    sortInterval_
    (
        getLabelInRangeOrDefault(cloudDict, "sortInterval", 20, 0, labelMax)
    ),
    fusedRequested_
    (
        cloudDict.getOrDefault<Switch>("fusedParcelPass", true)
    ),
    gx_(gx),
    species_(particleSpecies::readAll(cloudDict)),
    drag_(dragModel::New(cloudDict.subDict("drag"), gasDict, rhoS_)),
    stress_(solidsStressModel::New(cloudDict.subDict("solidsStress"))),
    damping_(dampingModel::New(cloudDict)),
    interpolatedEps_(readDragVoidFraction(cloudDict)),
    parcels_(species_.size()),
    theta_(column.nCells(), Zero),
    maxParcelSpeed_(GREAT),
    dt_(0),
    padTheta_(column.nCells() + 2, Zero),
    padEps_(column.nCells() + 2, Zero),
    volumeDBV_(column.nCells() + 1, Zero),
    fused_(false),
    perParcelDrag_(false),
    perParcelNumber_(false),
    nextSumsValid_(false),
    nextSumsDt_(0),
    chunkCodesValid_(false),
    chunk_(chunkSize),
    chunksMoved_(0),
    chunksInLanes_(0)
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::mppic1D::parcelCloud::finishMove()
{
    if (transferDue() && transferParcels(column_, parcels_))
    {
        // theta^{n+1} from the parcels each processor holds after the
        // transfer, in their order: what a restart recomputes. The fused
        // pass's sums of the parcels that moved to another processor are
        // formed again there, in its order
        volumeFraction(theta_);
        nextSumsValid_ = false;
        chunkCodesValid_ = false;
        return;
    }
    sumOverProcessors(padTheta_);

    const scalar A = column_.area();
    forAll(theta_, i)
    {
        theta_[i] = padTheta_[i + 1]/(A*column_.dx()[i]);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::mppic1D::parcelCloud::totalParticles() const
{
    return returnReduce(parcels_.totalParticles(), sumOp<scalar>());
}


Foam::label Foam::mppic1D::parcelCloud::totalParcels() const
{
    return returnReduce(parcels_.size(), sumOp<label>());
}


void Foam::mppic1D::parcelCloud::volumeFraction(scalarField& theta) const
{
    const label N = column_.nCells();
    scalarField pad(N + 2, Zero);

    // Summed as the parcel move sums theta^{n+1} (the same chunks, the
    // same thetaRunSum), so that a restart recomputes theta^n to the last
    // bit
    const scalarField& x = parcels_.x();
    const label n = x.size();
    thetaRunSum sum(pad);
    label k[chunkSize];
    scalar w[chunkSize], vol[chunkSize];
    for (label p0 = 0; p0 < n; p0 += chunk_)
    {
        const label m = min(chunk_, n - p0);
        for (label j = 0; j < m; ++j)
        {
            k[j] = column_.segment(x[p0 + j]);
            w[j] = column_.upperWeight(k[j], x[p0 + j]);
            vol[j] = parcels_.volume(p0 + j);
        }
        sum.add(m, k, w, vol);
    }
    sum.finish();
    sumOverProcessors(pad);

    theta.setSize(N);
    const scalar A = column_.area();
    forAll(theta, i)
    {
        theta[i] = pad[i + 1]/(A*column_.dx()[i]);
    }
}


void Foam::mppic1D::parcelCloud::speciesVolumeFractions
(
    PtrList<scalarField>& thetas
) const
{
    const label N = column_.nCells();
    thetas.setSize(species_.size());
    forAll(thetas, s) thetas.set(s, new scalarField(N + 2, Zero));

    const scalarField& x = parcels_.x();
    const List<speciesIndex>& id = parcels_.typeId();
    forAll(x, p)
    {
        const label k = column_.segment(x[p]);
        const scalar w = column_.upperWeight(k, x[p]);
        const scalar vol = parcels_.volume(p);
        thetas[id[p]][k] += (1 - w)*vol;
        thetas[id[p]][k + 1] += w*vol;
    }

    const scalar A = column_.area();
    forAll(thetas, s)
    {
        sumOverProcessors(thetas[s]);
        scalarField t(N);
        forAll(t, i) t[i] = thetas[s][i + 1]/(A*column_.dx()[i]);
        thetas.set(s, new scalarField(t));
    }
}


void Foam::mppic1D::parcelCloud::updateTheta()
{
    volumeFraction(theta_);
    nextSumsValid_ = false;
    chunkCodesValid_ = false;
}


void Foam::mppic1D::parcelCloud::selectParcelPass()
{
    const label nS = species_.size();
    fused_ = false;
    perParcelDrag_ = false;
    perParcelNumber_ = false;
    nextSumsValid_ = false;
    chunkCodesValid_ = false;
    speciesRadius_.setSize(nS);
    speciesVolume_.setSize(nS);

    // Radius and nParticle range of each species over all processors
    scalarField rMin(nS, GREAT), rMax(nS, -GREAT);
    scalarField nMin(nS, GREAT), nMax(nS, -GREAT);
    const List<speciesIndex>& id = parcels_.typeId();
    forAll(id, p)
    {
        const label s = id[p];
        const scalar r = parcels_.radius(p), nP = parcels_.nParticle(p);
        rMin[s] = min(rMin[s], r);
        rMax[s] = max(rMax[s], r);
        nMin[s] = min(nMin[s], nP);
        nMax[s] = max(nMax[s], nP);
    }
    for (scalarField* f : {&rMin, &nMin})
    {
        Pstream::listCombineGather(*f, minEqOp<scalar>());
        Pstream::listCombineScatter(*f);
    }
    for (scalarField* f : {&rMax, &nMax})
    {
        Pstream::listCombineGather(*f, maxEqOp<scalar>());
        Pstream::listCombineScatter(*f);
    }

    bool oneRadius = true;
    forAll(species_, s)
    {
        // A species without parcels takes its own radius (never used)
        if (rMin[s] > rMax[s])
        {
            rMin[s] = rMax[s] = scalar(float(species_[s].radius()));
            nMin[s] = nMax[s] = 0;
        }
        oneRadius = oneRadius && rMin[s] == rMax[s];
        perParcelNumber_ = perParcelNumber_ || nMin[s] != nMax[s];
        speciesRadius_[s] = rMin[s];

        // As parcelArrays::volume evaluates it, to the last bit
        const scalar rs = speciesRadius_[s];
        speciesVolume_[s] = parcelArrays::volumeOf(nMin[s], rs);
    }

    // The fused pass reads nParticle per parcel on every processor
    if (perParcelNumber_)
    {
        parcels_.storeNumberPerParcel();
    }

    const bool cellwise =
        !drag_->active() || (drag_->cellwise() && !interpolatedEps_);
    const bool lawForm = !drag_->active() || drag_->law().available;
    fused_ = fusedRequested_ && cellwise && oneRadius && !leaving_;
    perParcelDrag_ =
        fusedRequested_ && !fused_ && !leaving_ && lawForm
     && column_.uniform();

    // Chunks of the fused pass: about the parcels of a cell (a power of
    // two, 16 to chunkSize), so that most chunks lie in one segment or two
    // and take the one loop of lanes (moveInLanes). The number of parcels
    // does not change in a fused run (no outlet), so a restart chooses the
    // chunks of the run, and theta is summed in those (volumeFraction)
    chunk_ = chunkSize;
    if (fused_)
    {
        const label perCell = totalParcels()/column_.nCells();
        while (chunk_ > 16 && chunk_ > perCell)
        {
            chunk_ /= 2;
        }
    }
}


void Foam::mppic1D::parcelCloud::logParcelPass() const
{
    const bool cellwise =
        !drag_->active() || (drag_->cellwise() && !interpolatedEps_);
    const bool lawForm = !drag_->active() || drag_->law().available;

    // Why the drag is not per species and cell
    const char* perParcelWhy =
        cellwise
      ? "radii vary within a species"
      : interpolatedEps_
      ? "dragVoidFraction interpolated"
      : "the drag depends on the slip velocity";

    Info<< "Parcel pass: ";
    if (fused_)
    {
        Info<< "fused (one pass a step; drag per species and cell"
            << (perParcelNumber_ ? ", nParticle per parcel" : "") << ")";
    }
    else if (perParcelDrag_)
    {
        Info<< "fused kernels, drag per parcel (" << perParcelWhy
            << ": sums, then move, each a vector loop a chunk)";
    }
    else
    {
        Info<< "two passes (sums, then move)";
        if (!fusedRequested_)
        {
            Info<< ": fusedParcelPass false";
        }
        else if (leaving_)
        {
            Info<< ": parcels leave through an outlet";
        }
        else if (!lawForm)
        {
            Info<< ": the drag model has no per-parcel form for the kernels";
        }
        else
        {
            Info<< ": " << perParcelWhy << " on a graded column";
        }
    }
    Info<< nl;

    // Storage: nParticle and radius per parcel where they vary within a
    // species (on any processor), and the drag per parcel's D (parcelD_)
    // where the move does not form it again
    const bool numberStored =
        returnReduce(parcels_.numberPerParcel(), orOp<bool>());
    const bool radiusStored =
        returnReduce(parcels_.radiusPerParcel(), orOp<bool>());
    const bool dragKept =
        returnReduce
        (
            perParcelDrag_ && drag_->active() && !moveFormsDrag(),
            orOp<bool>()
        );
    Info<< "Parcel storage: "
        << returnReduce(parcels_.bytesPerParcel(), maxOp<label>())
         + (dragKept ? label(sizeof(scalar)) : 0)
        << " bytes a parcel (nParticle per "
        << (numberStored ? "parcel" : "species") << ", radius per "
        << (radiusStored ? "parcel" : "species")
        << (dragKept ? ", the drag kept for the move" : "") << ")" << nl;

    // The instruction-set path of the parcel loops (chosen at load)
    simdKernels::check();
    const simdKernels& k = simdKernels::active();
    Info<< "Parcel loops: " << k.name << " (registers of " << k.width
        << (k.width > 1 ? " doubles; " : " double; ") << simdKernels::chosenBy()
        << ")" << nl << endl;
}


void Foam::mppic1D::parcelCloud::prepareStep(const scalar dt)
{
    dt_ = dt;

    // The fused pass sums the parcels at x~ during the last move; without
    // that move (first step, restart, transfer, new time step) one pass
    // of sums only, in the parcels' order before the sort below, as the
    // uninterrupted run had them: a restart then repeats it bit for bit
    if (fused_ && !(nextSumsValid_ && nextSumsDt_ == dt))
    {
        fusedPass(dt, nullptr);
    }

    // Keep the parcels sorted along the column: the run-length sums then
    // touch memory once per segment. Scheduled by the time index, so a
    // restart sorts at the same steps as the uninterrupted run
    const label timeIndex = column_.mesh().time().timeIndex();
    if (sortInterval_ > 0 && timeIndex % sortInterval_ == 0 && !sorted())
    {
        labelList key;
        sortKeys(key);
        parcels_.sort(key, (column_.nCells() + 1)*species_.size());
        chunkCodesValid_ = false;
    }
}


void Foam::mppic1D::parcelCloud::formSums
(
    const columnGas& gas,
    const scalar dt,
    parcelSums& sums,
    const bool weights,
    const scalar beta,
    const scalar weightsBelow
)
{
    // eps^n padded with a ghost at each end, which repeats the wall cell:
    // [33] takes it for the half cells
    const label N = column_.nCells();
    forAll(theta_, i)
    {
        padEps_[i + 1] = 1 - theta_[i];
    }
    padEps_[0] = padEps_[1];
    padEps_[N + 1] = padEps_[N];
    if (drag_->active())
    {
        drag_->correct(padEps_);
    }

    sums.setSize(N);
    if (fused_)
    {
        fusedSums(gas, dt, sums);
    }
    else if (perParcelDrag_)
    {
        // The weight sums in the lanes of the others
        draggedSums(gas, dt, weights, beta, sums);
        return;
    }
    else
    {
        twoPassSums(gas, dt, sums);
    }
    if (weights)
    {
        formWeightSums(gas, dt, beta, weightsBelow, sums);
    }
}


void Foam::mppic1D::parcelCloud::move
(
    const columnGas& gas,
    const scalar dt,
    const parcelForcing& forcing
)
{
    if (fused_)
    {
        fusedPass(dt, &forcing);
    }
    else if (perParcelDrag_)
    {
        draggedMove(gas, dt, forcing);
    }
    else
    {
        twoPassMove(gas, dt, forcing);
    }
    finishMove();

    // Collision damping changes v^{n+1}: the fused pass's sums at the next
    // x~ (formed from the undamped v) are formed again at the next step,
    // and the largest parcel speed (fusedParcelKernel's bound) is that of
    // the damped velocities
    if (damping_->active())
    {
        damping_->correct(column_, theta_, stress_(), dt, parcels_);
        nextSumsValid_ = false;

        scalar vMax = 0;
        for (const scalar vp : parcels_.v())
        {
            vMax = max(vMax, mag(vp));
        }
        maxParcelSpeed_ = returnReduce(vMax, maxOp<scalar>());
    }
}


// ************************************************************************* //
