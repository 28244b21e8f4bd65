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
    Output fields, parcels in lagrangian/<cloudName>/ and restart of
    mppicColumn.

    The parcels are written twice over: as a cloud in the "positions"
    layout that foamToVTK and the lagrangian tools read (position and cell
    per parcel, streamed: no particle objects are built), and as the exact
    axial state (axialPosition, U, d, nParticle, typeId) that a restart
    reads back, so that a restarted run continues the same run.

\*---------------------------------------------------------------------------*/

#include "mppicColumn.H"
#include "cloud.H"
#include "OFstream.H"
#include "IOdictionary.H"
#include "IOField.H"
#include "IFstream.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::mppic1D::mppicColumn::readRestart()
{
    const fvMesh& mesh = column_.mesh();
    const fileName local(cloud::prefix/cloudName_);

    auto io = [&](const word& name)
    {
        return IOobject
        (
            name, mesh.time().timeName(), local, mesh,
            IOobject::MUST_READ, IOobject::NO_WRITE, false
        );
    };

    const bool found = io("axialPosition").typeHeaderOk<IOField<scalar>>(true);
    if (!returnReduce(found, orOp<bool>()))
    {
        return false;
    }

    const IOField<scalar> x(io("axialPosition"));
    const IOField<vector> U(io("U"));
    const IOField<scalar> d(io("d"));
    const IOField<scalar> nParticle(io("nParticle"));
    const IOField<label> typeId(io("typeId"));

    const label n = x.size();
    auto sizeCheck = [&](const regIOobject& f, const label size)
    {
        if (size != n)
        {
            FatalIOErrorInFunction(IFstream(f.objectPath())())
                << "Restart file " << f.objectPath() << " holds " << size
                << " parcels, axialPosition holds " << n
                << ": the restart time is corrupt or truncated" << nl
                << exit(FatalIOError);
        }
    };
    sizeCheck(U, U.size());
    sizeCheck(d, d.size());
    sizeCheck(nParticle, nParticle.size());
    sizeCheck(typeId, typeId.size());

    parcels_.setSize(n);
    const vector& e = column_.axisDir();
    for (label p = 0; p < n; ++p)
    {
        if
        (
            !(x[p] >= column_.xMin() && x[p] <= column_.xMax())
         || !(d[p] > 0) || !(nParticle[p] > 0)
         || typeId[p] < 0 || typeId[p] >= species_.size()
        )
        {
            FatalIOErrorInFunction(IFstream(x.objectPath())())
                << "Parcel " << p << " of the restart time "
                << mesh.time().timeName() << " is invalid: x " << x[p]
                << ", d " << d[p] << ", nParticle " << nParticle[p]
                << ", typeId " << typeId[p] << nl
                << "    (column " << column_.xMin() << " to "
                << column_.xMax() << " m, " << species_.size()
                << " species)" << nl << exit(FatalIOError);
        }
        parcels_.x()[p] = x[p];
        parcels_.v()[p] = U[p] & e;
        parcels_.radius()[p] = 0.5*d[p];
        parcels_.nParticle()[p] = nParticle[p];
        parcels_.typeId()[p] = typeId[p];
    }

    // Gas state: exact conserved variables
    const label N = column_.nCells();
    a_.setSize(N, Zero);
    M_.setSize(N + 1, Zero);
    if (gas_->active())
    {
        const volScalarField aField
        (
            IOobject
            (
                "alphaRho.air", mesh.time().timeName(), mesh,
                IOobject::MUST_READ, IOobject::NO_WRITE, false
            ),
            mesh
        );
        const surfaceScalarField MField
        (
            IOobject
            (
                "alphaRhoUf.air", mesh.time().timeName(), mesh,
                IOobject::MUST_READ, IOobject::NO_WRITE, false
            ),
            mesh
        );
        // Each processor fills its cells and the faces whose upper cell it
        // holds; the sum over processors then has one term per entry
        forAll(a_, i)
        {
            const label c = column_.cellOrder()[i];
            if (c >= 0) a_[i] = aField[c];
        }
        for (label k = 1; k < N; ++k)
        {
            if (column_.faceOrder()[k] >= 0)
            {
                M_[k] = MField[column_.faceOrder()[k]];
            }
        }
        forAll(MField.boundaryField(), patchi)
        {
            const fvsPatchScalarField& pf = MField.boundaryField()[patchi];
            if (!pf.coupled()) continue;
            const label start = pf.patch().start();
            forAll(pf, j)
            {
                const label k = column_.columnFace(start + j);
                if (column_.cellOrder()[k] >= 0) M_[k] = pf[j];
            }
        }
        sumOverProcessors(a_);
        sumOverProcessors(M_);
    }

    return returnReduce(true, andOp<bool>());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::mppic1D::mppicColumn::updateFields()
{
    const label N = column_.nCells();
    const labelList& order = column_.cellOrder();

    // The gas state, kept for the next step (gridStateAtN)
    p_.setSize(N);
    pa_.setSize(N);
    pb_.setSize(N);
    gas_->correct(a_, theta_, p_, pa_, pb_);
    gasStateCurrent_ = true;

    forAll(order, i)
    {
        const label c = order[i];
        if (c < 0) continue;
        alpha_[c] = theta_[i];
        pField_[c] = p_[i];
        alphaRhoField_[c] = a_[i];
        rhoField_[c] = gas_->active() ? a_[i]/(1 - theta_[i]) : 0;

        scalar u = 0;
        if (gas_->active())
        {
            const scalar uLo =
                i > 0 ? 2*M_[i]/(a_[i - 1] + a_[i]) : 0;
            const scalar uHi =
                i < N - 1 ? 2*M_[i + 1]/(a_[i] + a_[i + 1]) : 0;
            u = 0.5*(uLo + uHi);
        }
        UField_[c] = u*column_.axisDir();
    }
    for (label k = 1; k < N; ++k)
    {
        if (column_.faceOrder()[k] >= 0)
        {
            alphaRhoUfField_[column_.faceOrder()[k]] = M_[k];
        }
    }
    forAll(alphaRhoUfField_.boundaryField(), patchi)
    {
        fvsPatchScalarField& pf =
            alphaRhoUfField_.boundaryFieldRef()[patchi];
        if (!pf.coupled()) continue;
        const label start = pf.patch().start();
        forAll(pf, j)
        {
            pf[j] = M_[column_.columnFace(start + j)];
        }
    }

    alpha_.correctBoundaryConditions();
    pField_.correctBoundaryConditions();
    alphaRhoField_.correctBoundaryConditions();
    rhoField_.correctBoundaryConditions();
    UField_.correctBoundaryConditions();
}


void Foam::mppic1D::mppicColumn::write()
{
    const labelList& order = column_.cellOrder();
    if (alphaSpecies_.size())
    {
        PtrList<scalarField> thetas;
        speciesVolumeFractions(thetas);
        forAll(alphaSpecies_, s)
        {
            volScalarField& f = alphaSpecies_[s];
            f.instance() = column_.mesh().time().timeName();
            forAll(order, i)
            {
                if (order[i] >= 0) f[order[i]] = thetas[s][i];
            }
            f.correctBoundaryConditions();
            f.write();
        }
    }
    writeParcels();
    warnStressGaps();
}


Foam::label Foam::mppic1D::mppicColumn::stressGaps() const
{
    // An empty segment between two occupied ones across which the stress
    // jumps by more than a tenth of the weight a segment of its cells'
    // mean theta would put on it: with the face force nothing couples the
    // two cells, and the jump holds parcels up that the physics would not
    const label N = column_.nCells();
    if (!stress_->active() || thetaF_.size() != N + 1) return 0;
    const scalarField& h = column_.h();
    label gaps = 0;
    for (label k = 2; k < N - 1; ++k)
    {
        if (thetaF_[k] > 0 || !(thetaF_[k - 1] > 0) || !(thetaF_[k + 1] > 0))
        {
            continue;
        }
        const scalar weight =
            rhoS_*mag(gx_)*0.5*(theta_[k - 1] + theta_[k])*h[k];
        if (mag(tauTilde_[k] - tauTilde_[k - 1]) > 0.1*weight) ++gaps;
    }
    return gaps;
}


void Foam::mppic1D::mppicColumn::warnStressGaps() const
{
    // One to a few gaps are the single parcels that levitate above a bed
    // top (doc/scheme.md section 7.2); a saw-tooth has many
    if (stressForce_ != stressForce::face) return;
    const label gaps = stressGaps();
    if (gaps >= 5)
    {
        WarningInFunction
            << "At time " << column_.mesh().time().timeName() << ", " << gaps
            << " empty segment(s) between occupied ones carry a solids-stress"
            << " jump: the paper's face force (stressInterpolation face in "
            << cloudDict_.objectPath() << ") leaves the cells either side"
            << " uncoupled, and the particles may rest on a saw-tooth stress"
            << " or cluster into every other segment." << nl
            << "    Set stressInterpolation sparse (or linear) there" << endl;
    }
}


namespace
{

//- Stream one per-parcel list in OpenFOAM's ascii List format (readable as
//  an IOField), without a copy of the parcel arrays
template<class Value>
void writeParcelList
(
    const Foam::IOobject& io,
    const Foam::word& className,
    const Foam::label n,
    const Value& value
)
{
    using namespace Foam;
    mkDir(io.path());
    OFstream os(io.objectPath());
    io.writeHeader(os, className);
    os  << n << nl << token::BEGIN_LIST << nl;
    for (label p = 0; p < n; ++p)
    {
        value(os, p);
        os  << nl;
    }
    os  << token::END_LIST << nl;
    IOobject::writeEndDivider(os);
}

} // End anonymous namespace


void Foam::mppic1D::mppicColumn::writeParcels() const
{
    const fvMesh& mesh = column_.mesh();
    const label n = parcels_.size();
    const scalarField& x = parcels_.x();
    const scalarField& v = parcels_.v();

    const fileName local(cloud::prefix/cloudName_);
    auto io = [&](const word& name)
    {
        return IOobject
        (
            name, mesh.time().timeName(), local, mesh,
            IOobject::NO_READ, IOobject::NO_WRITE, false
        );
    };

    // The cloud in the "positions" layout of passiveParticleCloud, which
    // foamToVTK, decomposePar and reconstructPar read: position and cell.
    // Its uniform properties name the layout (as Cloud::writeObject does)
    {
        labelList np(Pstream::nProcs(), Zero);
        np[Pstream::myProcNo()] = n;
        Pstream::listCombineGather(np, maxEqOp<label>());
        Pstream::listCombineScatter(np);

        IOdictionary props
        (
            IOobject
            (
                "cloudProperties", mesh.time().timeName(),
                "uniform"/cloud::prefix/cloudName_, mesh,
                IOobject::NO_READ, IOobject::NO_WRITE, false
            )
        );
        props.add("geometry", word("positions"));
        forAll(np, proci)
        {
            dictionary d;
            d.add("particleCount", np[proci]);
            props.add(word("processor" + Foam::name(proci)), d);
        }
        props.regIOobject::writeObject
        (
            IOstream::ASCII, IOstream::currentVersion,
            IOstream::UNCOMPRESSED, true
        );
    }
    writeParcelList
    (
        io("positions"), "Cloud<passiveParticle>", n,
        [&](Ostream& os, const label p)
        {
            os  << column_.position(x[p]) << token::SPACE
                << column_.cellOrder()[column_.cellOf(x[p])];
        }
    );

    // The exact axial state, read back by a restart
    const vector& e = column_.axisDir();
    writeParcelList
    (
        io("axialPosition"), "scalarField", n,
        [&](Ostream& os, const label p) { os << x[p]; }
    );
    writeParcelList
    (
        io("U"), "vectorField", n,
        [&](Ostream& os, const label p) { os << v[p]*e; }
    );
    writeParcelList
    (
        io("d"), "scalarField", n,
        [&](Ostream& os, const label p) { os << 2*parcels_.radius()[p]; }
    );
    writeParcelList
    (
        io("nParticle"), "scalarField", n,
        [&](Ostream& os, const label p) { os << parcels_.nParticle()[p]; }
    );
    writeParcelList
    (
        io("typeId"), "labelField", n,
        [&](Ostream& os, const label p) { os << parcels_.typeId()[p]; }
    );
}


// ************************************************************************* //
