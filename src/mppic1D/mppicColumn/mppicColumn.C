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

\*---------------------------------------------------------------------------*/

#include "mppicColumn.H"
#include "checkedRead.H"
#include "uniformDimensionedFields.H"
#include "emptyPolyPatch.H"
#include "wallPolyPatch.H"
#include "cloud.H"
#include "thetaRunSum.H"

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


Foam::wordList Foam::mppic1D::mppicColumn::scalarPatchTypes() const
{
    const polyBoundaryMesh& bm = column_.mesh().boundaryMesh();
    wordList types(bm.size(), "zeroGradient");
    forAll(bm, patchi)
    {
        if (isA<emptyPolyPatch>(bm[patchi])) types[patchi] = "empty";
    }
    return types;
}


Foam::wordList Foam::mppic1D::mppicColumn::vectorPatchTypes() const
{
    const polyBoundaryMesh& bm = column_.mesh().boundaryMesh();
    wordList types(scalarPatchTypes());
    forAll(bm, patchi)
    {
        if (isA<wallPolyPatch>(bm[patchi])) types[patchi] = "noSlip";
    }
    return types;
}


void Foam::mppic1D::mppicColumn::checkModels() const
{
    if (!gas_->active() && drag_->active())
    {
        FatalIOErrorInFunction(cloudDict_.subDict("drag"))
            << "Drag model '" << drag_->type() << "' needs a gas, but"
            << " equationOfState in " << gasDict_.name() << " is 'none'"
            << nl << "    Use drag { type none; } in a vacuum" << nl
            << exit(FatalIOError);
    }

    const word total(IOobject::groupName("alpha", cloudName_));
    forAll(species_, s)
    {
        if (species_[s].name() == cloudName_ && species_.size() > 1)
        {
            FatalIOErrorInFunction(cloudDict_.subDict("species"))
                << "Species '" << species_[s].name() << "' has the name of"
                << " the cloud: its field would clash with the total "
                << total << nl << exit(FatalIOError);
        }
    }
}


void Foam::mppic1D::mppicColumn::sumOverProcessors(scalarField& f)
{
    if (Pstream::parRun())
    {
        Pstream::listCombineGather(f, plusEqOp<scalar>());
        Pstream::listCombineScatter(f);
    }
}


Foam::scalar Foam::mppic1D::mppicColumn::totalParticles() const
{
    return returnReduce(parcels_.totalParticles(), sumOp<scalar>());
}


Foam::label Foam::mppic1D::mppicColumn::totalParcels() const
{
    return returnReduce(parcels_.size(), sumOp<label>());
}


Foam::scalar Foam::mppic1D::mppicColumn::gasMass() const
{
    scalar m = 0;
    forAll(a_, i) m += a_[i]*column_.dx()[i];
    return m*column_.area();
}


void Foam::mppic1D::mppicColumn::volumeFraction(scalarField& theta) const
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
    for (label p0 = 0; p0 < n; p0 += chunkSize)
    {
        const label m = min(label(chunkSize), n - p0);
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


void Foam::mppic1D::mppicColumn::speciesVolumeFractions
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


void Foam::mppic1D::mppicColumn::updateTheta()
{
    volumeFraction(theta_);
    nextSumsValid_ = false;
    chunkCodesValid_ = false;
    gasStateCurrent_ = false;
}


// * * * * * * * * * * * * * * * Static Data  * * * * * * * * * * * * * * * //

const Foam::Enum<Foam::mppic1D::mppicColumn::stressForce>
Foam::mppic1D::mppicColumn::stressForceNames_
({
    { stressForce::face, "face" },
    { stressForce::sparse, "sparse" },
    { stressForce::linear, "linear" },
});


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::mppic1D::mppicColumn::stressForce
Foam::mppic1D::mppicColumn::readStressForce(const dictionary& dict)
{
    const word name =
        dict.getOrDefault<word>("stressInterpolation", "face");
    if (!stressForceNames_.found(name))
    {
        FatalIOErrorInFunction(dict)
            << "stressInterpolation " << name << " in " << dict.name()
            << " is not one of " << stressForceNames_.sortedToc() << nl
            << exit(FatalIOError);
    }
    return stressForceNames_.get(name);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::mppic1D::mppicColumn::mppicColumn(const fvMesh& mesh)
:
    column_(mesh),
    cloudDict_(constantDict(mesh, "cloudProperties")),
    gasDict_(constantDict(mesh, "gasProperties")),
    // Each dictionary's keywords are checked before any is read
    cloudName_
    (
        checkKeywords
        (
            cloudDict_,
            {
                "cloudName", "rho", "restitution", "sortInterval",
                "stressIterations", "packingTolerance", "fusedParcelPass",
                "stressInterpolation", "species", "drag", "solidsStress",
                "injection"
            }
        ).getOrDefault<word>("cloudName", "particles")
    ),
    rhoS_(getPositive(cloudDict_, "rho")),
    restitution_
    (
        getInRangeOrDefault(cloudDict_, "restitution", 0, 0, 1)
    ),
    sortInterval_
    (
        getLabelInRangeOrDefault(cloudDict_, "sortInterval", 20, 0, labelMax)
    ),
    stressIterations_
    (
        getLabelInRangeOrDefault(cloudDict_, "stressIterations", 0, 0, 100)
    ),
    packingTolerance_
    (
        getInRangeOrDefault(cloudDict_, "packingTolerance", 0.02, 0, 1)
    ),
    fusedRequested_
    (
        cloudDict_.getOrDefault<Switch>("fusedParcelPass", true)
    ),
    stressForce_(readStressForce(cloudDict_)),
    gx_(0),
    species_(particleSpecies::readAll(cloudDict_)),
    gas_
    (
        gasStateModel::New
        (
            checkKeywords
            (
                gasDict_, {"equationOfState", "mu"}, {"initialVelocity"}
            ).subDict("equationOfState")
        )
    ),
    drag_(dragModel::New(cloudDict_.subDict("drag"), gasDict_, rhoS_)),
    stress_(solidsStressModel::New(cloudDict_.subDict("solidsStress"))),
    parcels_(species_.size()),
    residual_(0),
    maxParcelSpeed_(GREAT),
    restarted_(false),
    gasStateCurrent_(false),
    timeSums_(0),
    timeGrid_(0),
    timeMove_(0),
    parcelSteps_(0),
    steps_(0),
    fastestStep_(0),
    chunksMoved_(0),
    chunksInLanes_(0),
    timing_(false),
    dt_(0),
    soundSpeedMax_(0),
    alpha_
    (
        IOobject
        (
            IOobject::groupName("alpha", cloudName_),
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedScalar(dimless, Zero),
        scalarPatchTypes()
    ),
    pField_
    (
        IOobject
        (
            "p",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedScalar(dimPressure, Zero),
        scalarPatchTypes()
    ),
    rhoField_
    (
        IOobject
        (
            "rho.air",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedScalar(dimDensity, Zero),
        scalarPatchTypes()
    ),
    alphaRhoField_
    (
        IOobject
        (
            "alphaRho.air",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE     // written by write(): the restart state
        ),
        mesh,
        dimensionedScalar(dimDensity, Zero),
        scalarPatchTypes()
    ),
    UField_
    (
        IOobject
        (
            "U.air",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedVector(dimVelocity, Zero),
        vectorPatchTypes()
    ),
    alphaRhoUfField_
    (
        IOobject
        (
            "alphaRhoUf.air",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE     // written by write(): the restart state
        ),
        mesh,
        dimensionedScalar(dimDensity*dimVelocity, Zero)
    )
{
    fused_ = false;
    nextSumsValid_ = false;
    chunkCodesValid_ = false;
    nextSumsDt_ = 0;
    checkModels();

    uniformDimensionedVectorField g
    (
        IOobject
        (
            "g",
            mesh.time().constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    );
    gx_ = g.value() & column_.axisDir();

    if (species_.size() > 1 || species_[0].name() != cloudName_)
    {
        alphaSpecies_.setSize(species_.size());
        forAll(species_, s)
        {
            alphaSpecies_.set
            (
                s,
                new volScalarField
                (
                    IOobject
                    (
                        IOobject::groupName("alpha", species_[s].name()),
                        mesh.time().timeName(),
                        mesh,
                        IOobject::NO_READ,
                        IOobject::NO_WRITE
                    ),
                    mesh,
                    dimensionedScalar(dimless, Zero),
                    scalarPatchTypes()
                )
            );
        }
    }

    const label N = column_.nCells();
    M_.setSize(N + 1, Zero);
    Q_.setSize(N + 1, Zero);

    restarted_ = readRestart();
    if (!restarted_ && mesh.time().value() > 0)
    {
        // Initial parcels are placed at time 0 only: a later start time
        // without parcels is an incomplete write (a killed run), never a
        // reason to start the run afresh
        FatalErrorInFunction
            << "Start time " << mesh.time().timeName() << " holds no parcels"
            << " to restart from ("
            << mesh.time().timePath()/cloud::prefix/cloudName_
            << "/axialPosition is missing: an incomplete write, e.g. a"
            << " killed run?)" << nl
            << "    Delete " << mesh.time().timePath() << " to restart from"
            << " the previous written time, or set startTime there" << nl
            << exit(FatalError);
    }
    if (restarted_)
    {
        Info<< "Restart from time " << mesh.time().timeName() << ": "
            << totalParcels() << " parcels" << nl << endl;
        updateTheta();
    }
    else
    {
        inject();
        updateTheta();
        checkInitialPacking();
        initialiseGas();
        Info<< "Initialised " << totalParcels() << " parcels from "
            << cloudDict_.name() << nl << endl;
    }

    Info<< "Column: " << N << " cells along "
        << vector::componentNames[column_.axis()] << " from "
        << column_.xMin() << " to " << column_.xMax() << " m"
        << (column_.uniform() ? " (uniform)" : " (graded)")
        << ", cross-section " << column_.area() << " m2" << nl
        << "    gravity along the column " << gx_ << " m/s2" << nl
        << "    particles: " << totalParticles() << " in "
        << totalParcels() << " parcels, volume "
        << returnReduce(parcels_.totalVolume(), sumOp<scalar>()) << " m3"
        << nl
        << "    gas mass " << gasMass() << " kg" << nl << endl;

    selectParcelPass();
    updateFields();
}


// ************************************************************************* //
