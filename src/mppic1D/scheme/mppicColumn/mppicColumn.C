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
    The MP-PIC column (mppicColumn.H): its parts, their initial state, and
    one time step as the paper's sequence of stages (doc/scheme.md section
    3). Equation numbers [n] are those of Andrews & O'Rourke (1996).

\*---------------------------------------------------------------------------*/

#include "mppicColumn.H"
#include "checkedRead.H"
#include "uniformDimensionedFields.H"
#include "cloud.H"
#include "logLine.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace mppic1D
{
    defineTypeNameAndDebug(mppicColumn, 0);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::IOobject Foam::mppic1D::mppicColumn::constantDict
(
    const fvMesh& mesh,
    const word& name
)
{
    return IOobject
    (
        name,
        mesh.time().constant(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE
    );
}


Foam::scalar Foam::mppic1D::mppicColumn::axialGravity
(
    const columnMesh& column
)
{
    const uniformDimensionedVectorField g
    (
        IOobject
        (
            "g",
            column.mesh().time().constant(),
            column.mesh(),
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    );
    return g.value() & column.axisDir();
}


void Foam::mppic1D::mppicColumn::checkModels() const
{
    if (!gas_.active() && cloud_.drag().active())
    {
        FatalIOErrorInFunction(cloudDict_.subDict("drag"))
            << "Drag model '" << cloud_.drag().type() << "' needs a gas, but"
            << " equationOfState in " << gas_.dict().name() << " is 'none'"
            << nl << "    Use drag { type none; } in a vacuum" << nl
            << exit(FatalIOError);
    }

    const PtrList<particleSpecies>& species = cloud_.species();
    const word total(IOobject::groupName("alpha", cloud_.name()));
    forAll(species, s)
    {
        if (species[s].name() == cloud_.name() && species.size() > 1)
        {
            FatalIOErrorInFunction(cloudDict_.subDict("species"))
                << "Species '" << species[s].name() << "' has the name of"
                << " the cloud: its field would clash with the total "
                << total << nl << exit(FatalIOError);
        }
    }
}


void Foam::mppic1D::mppicColumn::initialise()
{
    const fvMesh& mesh = column_.mesh();

    restarted_ = cloud_.readRestart();
    if (restarted_)
    {
        gas_.readRestart();
    }
    if (!restarted_ && mesh.time().value() > 0)
    {
        // Initial parcels are placed at time 0 only: a later start time
        // without parcels is an incomplete write (a killed run), never a
        // reason to start the run afresh
        FatalErrorInFunction
            << "Start time " << mesh.time().timeName() << " holds no parcels"
            << " to restart from ("
            << mesh.time().timePath()/cloud::prefix/cloud_.name()
            << "/axialPosition is missing: an incomplete write, e.g. a"
            << " killed run?)" << nl
            << "    Delete " << mesh.time().timePath() << " to restart from"
            << " the previous written time, or set startTime there" << nl
            << exit(FatalError);
    }
    if (restarted_)
    {
        Info<< "Restart from time " << mesh.time().timeName() << ": "
            << cloud_.totalParcels() << " parcels" << nl << endl;
        cloud_.selectParcelPass();
        cloud_.updateTheta();
    }
    else
    {
        cloud_.inject();
        cloud_.selectParcelPass();
        cloud_.updateTheta();
        cloud_.checkInitialPacking();
        gas_.initialise(cloud_.theta());
        Info<< "Initialised " << cloud_.totalParcels() << " parcels from "
            << cloudDict_.name() << nl << endl;
    }

    Info<< "Column: " << column_.nCells() << " cells along "
        << vector::componentNames[column_.axis()] << " from "
        << column_.xMin() << " to " << column_.xMax() << " m"
        << (column_.uniform() ? " (uniform)" : " (graded)")
        << ", cross-section " << column_.area() << " m2" << nl
        << "    gravity along the column " << cloud_.gx() << " m/s2" << nl
        << "    particles: " << cloud_.totalParticles() << " in "
        << cloud_.totalParcels() << " parcels, volume "
        << returnReduce(cloud_.parcels().totalVolume(), sumOp<scalar>())
        << " m3"
        << nl
        << "    gas mass " << gas_.mass() << " kg" << nl;
    gas_.ends().report();
    Info<< endl;

    cloud_.logParcelPass();
    if (cloud_.stress().active())
    {
        const bool paper =
            stressInterpolation_.type() == stressInterpolation::method::face
         && !cloud_.interpolatedEps();
        Info<< "Stress coupling: stressInterpolation "
            << stressInterpolation::methodNames[stressInterpolation_.type()]
            << ", dragVoidFraction "
            << (cloud_.interpolatedEps() ? "interpolated" : "upwind")
            << (paper ? " (the paper's scheme)" : "") << nl;
    }
}


Foam::Pair<Foam::scalar> Foam::mppic1D::mppicColumn::checkFinite() const
{
    // Finite, theta below 1 (the gas keeps a volume) and, with a gas, a
    // positive gas density: anything else is a step beyond what the
    // linearised scheme can take. The range of theta in the same pass, as
    // min and max of the field take it (cell by cell, the first of equals)
    const scalar residual = grid_.residual();
    const scalarField& a = gas_.alphaRho();
    const scalarField& theta = cloud_.theta();
    const solidsStressModel& stress = cloud_.stress();
    bool ok = std::isfinite(residual);
    const bool gas = gas_.active();
    scalar thetaMin = pTraits<scalar>::max, thetaMax = pTraits<scalar>::min;
    {
        // Two cells at a time into two running ranges, without branches
        // (the tests' && made a branch of each). theta >= +0 in every
        // cell, so the range is the same value in whatever order the cells
        // are taken (a NaN fails the test, whatever its range)
        const label n = a.size();
        const scalar* __restrict__ aP = a.cdata();
        const scalar* __restrict__ thetaP = theta.cdata();
        auto cellOk = [gas](const scalar ai, const scalar t)
        {
            return
                std::isfinite(ai) & std::isfinite(t) & (t < 1)
              & (!gas | (ai > 0));
        };
        scalar lo[2] = {thetaMin, thetaMin}, hi[2] = {thetaMax, thetaMax};
        bool cellsOk = true;
        label i = 0;
        for (; i + 2 <= n; i += 2)
        {
            for (label j = 0; j < 2; ++j)
            {
                const scalar t = thetaP[i + j];
                cellsOk &= cellOk(aP[i + j], t);
                lo[j] = min(t, lo[j]);
                hi[j] = max(t, hi[j]);
            }
        }
        for (; i < n; ++i)
        {
            const scalar t = thetaP[i];
            cellsOk &= cellOk(aP[i], t);
            lo[0] = min(t, lo[0]);
            hi[0] = max(t, hi[0]);
        }
        ok &= cellsOk;
        thetaMin = min(lo[1], lo[0]);
        thetaMax = max(hi[1], hi[0]);
    }
    // Past close packing by more than the tolerance: the step has pushed
    // parcels further than the linearised stress can hold them back
    const scalar thetaLimit = stress.alphaPacked()*(1 + packingTolerance_);
    if (ok && stress.active() && thetaMax > thetaLimit)
    {
        const label i = findMax(theta);
        // The grid solve's theta~ there tells which limit was passed: at
        // or above close packing, the stress that the step could not hold;
        // below it, the parcels' deposit, which [39] takes as linear about
        // x~ and which is not where the stress pushes parcels past a cell
        // centre within the step (doc/scheme.md 5.2.2)
        const scalar thetaGrid = grid_.solution()[i].y();
        FatalErrorInFunction
            << "The particle volume fraction " << thetaMax << " in cell " << i
            << " (x = " << column_.xc()[i] << " m) at time "
            << column_.mesh().time().timeName()
            << " exceeds close packing alphaPacked "
            << stress.alphaPacked() << " by more than packingTolerance "
            << packingTolerance_ << nl
            << "    The grid solve's theta~ there is " << thetaGrid
            << (
                   thetaGrid < stress.alphaPacked()
                 ? ": the parcels moved further than the grid's linear"
                   " deposit (cell centres crossed within the step)"
                 : ""
               ) << nl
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
            << max(theta) << ", min gas density eps rho_G " << min(a)
            << ", grid residual " << residual << nl
            << "    Nothing of this step is written; the time step "
            << column_.mesh().time().deltaTValue() << " s is too large"
            << " for the linearised scheme here." << nl
            << "    Reduce deltaT in system/controlDict" << nl
            << exit(FatalError);
    }
    return Pair<scalar>(thetaMin, thetaMax);
}


void Foam::mppic1D::mppicColumn::logStep
(
    const scalar dt,
    const Pair<scalar>& thetaRange
) const
{
    // Courant numbers, volume fraction range, grid solve
    const scalar dxMin = column_.dxMin();
    const scalar CoGas = gas_.maxFaceSpeed(), CoAc = gas_.soundSpeedMax();
    logLine line;
    line<< "Courant Number parcels max: " << cloud_.maxParcelSpeed()*dt/dxMin
        << " gas max: " << CoGas*dt/dxMin
        << " acoustic max: " << CoAc*dt/dxMin << "\n"
        << "alpha." << cloud_.name().c_str() << " min: " << thetaRange.first()
        << " max: " << thetaRange.second() << "\n"
        << grid_.solverName() << ":  Solving for (alphaRho.air alpha."
        << cloud_.name().c_str()
        << "), Initial residual = 1, Final residual = " << grid_.residual()
        << ", No Iterations 1\n";
    static_cast<OSstream&>(Info)<< line;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::mppic1D::mppicColumn::mppicColumn(const fvMesh& mesh)
:
    column_(mesh),
    cloudDict_(constantDict(mesh, "cloudProperties")),
    // The dictionary's keywords are checked before any is read
    packingTolerance_
    (
        getInRangeOrDefault
        (
            checkKeywords
            (
                cloudDict_,
                {
                    "cloudName", "rho", "restitution", "sortInterval",
                    "stressIterations", "packingIterations",
                    "packingTolerance",
                    "fusedParcelPass", "stressInterpolation", "filteredCoeffs",
                    "conservativeCoeffs",
                    "dragVoidFraction",
                    "species",
                    "drag", "solidsStress", "damping", "injection"
                }
            ),
            "packingTolerance", 0.02, 0, 1
        )
    ),
    gas_(column_, constantDict(mesh, "gasProperties")),
    stressInterpolation_(cloudDict_),
    cloud_
    (
        column_, cloudDict_, gas_.dict(), gas_.ends(), axialGravity(column_)
    ),
    grid_(column_, cloudDict_),
    fields_(column_, cloud_),
    restarted_(false)
{
    sums_.setSize(column_.nCells());
    checkModels();
    initialise();
    updateFields();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::mppic1D::mppicColumn::stressGaps() const
{
    if (!cloud_.stress().active()) return 0;
    return stressInterpolation::gaps
    (
        column_, grid_.thetaF(), cloud_.theta(), grid_.tauTilde(),
        cloud_.rhoS()*mag(cloud_.gx())
    );
}


void Foam::mppic1D::mppicColumn::evolve()
{
    const scalar dt = column_.mesh().time().deltaTValue();

    timers_.start();

    // Provisional positions [24], drag [6] and the parcel sums at x~, with
    // the gas state at n [22], [31]-[33]
    cloud_.prepareStep(dt);
    gas_.stateAtN(cloud_.theta());
    cloud_.formSums
    (
        gas_, dt, sums_,
        stressInterpolation_.perParcel(cloud_.stress().active()),
        stressInterpolation_.narrowWeight(),
        stressInterpolation_.denseAbove()
    );
    timers_.end(stageTimers::sums);

    // The grid system [14], [36], [39], [42]; the gas to n+1
    grid_.solve(dt, gas_, cloud_, sums_, stressInterpolation_, forcing_);
    gas_.advance(grid_.alphaRhoUfNew(), dt, grid_.dtDx());
    timers_.end(stageTimers::grid);

    // The parcel update [35], [19] and theta^{n+1} [23]
    const label nParcels = cloud_.parcels().size();
    cloud_.move(gas_, dt, forcing_);
    timers_.end(stageTimers::move);

    timers_.record(nParcels);
    logStep(dt, checkFinite());
}


void Foam::mppic1D::mppicColumn::updateFields()
{
    gas_.correctPressure(cloud_.theta());
    fields_.update(gas_, cloud_);
}


void Foam::mppic1D::mppicColumn::write()
{
    fields_.write(cloud_);
    cloud_.writeParcels();
    gas_.writeMassBalance();
    if (cloud_.stress().active())
    {
        stressInterpolation_.warnGaps
        (
            column_, grid_.thetaF(), cloud_.theta(), grid_.tauTilde(),
            cloud_.rhoS()*mag(cloud_.gx())
        );
    }
}


void Foam::mppic1D::mppicColumn::reportTiming() const
{
    timers_.report
    (
        column_.nCells(), cloud_.chunksMoved(), cloud_.chunksInLanes()
    );
    // Only where it happened: the paper's linearisation held elsewhere
    if (grid_.packingSteps())
    {
        Info<< "Steps re-linearised at close packing (packingIterations): "
            << grid_.packingSteps() << nl << endl;
    }
}


// ************************************************************************* //
