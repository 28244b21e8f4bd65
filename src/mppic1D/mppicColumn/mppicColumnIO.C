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

#include <charconv>
#include <cstring>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::mppic1D::mppicColumn::readParcels
(
    const std::function<IOobject(const word&)>& io
)
{
    const fvMesh& mesh = column_.mesh();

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
        parcels_.set(p, x[p], U[p] & e, nParticle[p], 0.5*d[p], typeId[p]);
    }
}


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

    // A processor without parcels may have no lagrangian/<cloudName>/
    // folder at all (decomposePar writes none for it): it restarts empty.
    // A folder that holds other parcel files but no axialPosition is an
    // incomplete write
    const bool found = io("axialPosition").typeHeaderOk<IOField<scalar>>(true);
    if (!returnReduce(found, orOp<bool>()))
    {
        return false;
    }

    if (found)
    {
        readParcels(io);
    }
    else
    {
        for (const word name : {"positions", "coordinates", "U", "d"})
        {
            const fileName f(io(name).objectPath());
            if (isFile(f, true))
            {
                FatalIOErrorInFunction(IFstream(f)())
                    << "The restart time " << mesh.time().timeName()
                    << " holds " << f << " but no "
                    << io("axialPosition").objectPath()
                    << ": the restart time is incomplete" << nl
                    << exit(FatalIOError);
            }
        }
        parcels_.setSize(0);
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


void Foam::mppic1D::mppicColumn::writeGasState() const
{
    // In binary, OpenFOAM writes a field whose values are all equal (the
    // one face of a processor patch, a column of uniform gas) as the text
    // "uniform <value>" at writePrecision: the gas state a restart reads is
    // written with 17 digits there, so that binary restarts are exact at
    // any writePrecision. The fields' lists are raw bytes either way
    const unsigned precision = IOstream::defaultPrecision();
    if (column_.mesh().time().writeFormat() == IOstream::BINARY)
    {
        IOstream::defaultPrecision(max(precision, 17u));
    }
    alphaRhoField_.write();
    alphaRhoUfField_.write();
    IOstream::defaultPrecision(precision);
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
    writeGasState();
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

//- Writes the per-parcel lists of lagrangian/<cloudName>/ in OpenFOAM's
//  List layout, in the case's writeFormat and writeCompression, streamed
//  from the parcel arrays (no copy of them). ASCII numbers are formatted by
//  std::to_chars, which is specified as printf's %.*g: the same text as
//  OpenFOAM's Ostream writes at the stream's precision, without the
//  iostream's locale machinery per number
class parcelListWriter
{
    Foam::OFstream os_;

    //- Text or raw bytes not yet handed to the stream
    static const std::size_t bufSize_ = 1 << 16;
    char buf_[bufSize_];
    std::size_t used_;

    const int precision_;

    void flushBuffer(const bool raw)
    {
        if (raw) os_.writeRaw(buf_, used_);
        else os_.stdStream().write(buf_, used_);
        used_ = 0;
    }


public:

    //- Open the file of io and write its header
    parcelListWriter(const Foam::IOobject& io, const Foam::word& className)
    :
        os_
        (
            io.objectPath(),
            io.time().writeFormat(),
            Foam::IOstream::currentVersion,
            io.time().writeCompression()
        ),
        used_(0),
        precision_(os_.precision())
    {
        io.writeHeader(os_, className);
    }

    bool binary() const { return os_.format() == Foam::IOstream::BINARY; }

    //- The list of n values value(p): a scalar, vector or label each
    template<class Type, class Value>
    void writeList(const Foam::label n, const Value& value)
    {
        using namespace Foam;
        if (binary())
        {
            // UList::writeList's binary layout: size, then the contiguous
            // bytes between parentheses
            os_ << nl << n << nl;
            if (n)
            {
                os_.beginRawWrite(n*sizeof(Type));
                for (label p = 0; p < n; ++p)
                {
                    if (used_ + sizeof(Type) > bufSize_) flushBuffer(true);
                    const Type t = value(p);
                    std::memcpy(buf_ + used_, &t, sizeof(Type));
                    used_ += sizeof(Type);
                }
                flushBuffer(true);
                os_.endRawWrite();
            }
            os_ << nl;
        }
        else
        {
            os_ << n << nl << token::BEGIN_LIST << nl;
            for (label p = 0; p < n; ++p)
            {
                if (used_ + 128 > bufSize_) flushBuffer(false);
                append(value(p));
                buf_[used_++] = '\n';
            }
            flushBuffer(false);
            os_ << token::END_LIST << nl;
        }
        IOobject::writeEndDivider(os_);
    }

    //- The "positions" list of a passiveParticleCloud: position and cell
    //  per parcel, laid out as particle::writePosition does
    template<class Position>
    void writePositions(const Foam::label n, const Position& position)
    {
        using namespace Foam;
        os_ << n << nl << token::BEGIN_LIST << nl;
        for (label p = 0; p < n; ++p)
        {
            vector x;
            label cell;
            position(p, x, cell);
            if (binary())
            {
                // particle::positionsCompat1706 up to its facei
                char raw[sizeof(vector) + sizeof(label)];
                std::memcpy(raw, &x, sizeof(vector));
                std::memcpy(raw + sizeof(vector), &cell, sizeof(label));
                os_.write(raw, sizeof(raw));
                os_ << nl;
            }
            else
            {
                if (used_ + 192 > bufSize_) flushBuffer(false);
                append(x);
                buf_[used_++] = ' ';
                append(cell);
                buf_[used_++] = '\n';
            }
        }
        if (!binary()) flushBuffer(false);
        os_ << token::END_LIST << nl;
        IOobject::writeEndDivider(os_);
    }


private:

    void append(const Foam::scalar v)
    {
        used_ = std::to_chars
        (
            buf_ + used_, buf_ + bufSize_, v,
            std::chars_format::general, precision_
        ).ptr - buf_;
    }

    void append(const Foam::label v)
    {
        used_ = std::to_chars(buf_ + used_, buf_ + bufSize_, v).ptr - buf_;
    }

    void append(const Foam::vector& v)
    {
        buf_[used_++] = '(';
        append(v.x());
        buf_[used_++] = ' ';
        append(v.y());
        buf_[used_++] = ' ';
        append(v.z());
        buf_[used_++] = ')';
    }
};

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
        IOobject io
        (
            name, mesh.time().timeName(), local, mesh,
            IOobject::NO_READ, IOobject::NO_WRITE, false
        );
        mkDir(io.path());
        return io;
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
    parcelListWriter(io("positions"), "Cloud<passiveParticle>")
        .writePositions
        (
            n,
            [&](const label p, vector& pos, label& cell)
            {
                pos = column_.position(x[p]);
                cell = column_.cellOrder()[column_.cellOf(x[p])];
            }
        );

    // The exact axial state, read back by a restart
    const vector& e = column_.axisDir();
    parcelListWriter(io("axialPosition"), "scalarField")
        .writeList<scalar>(n, [&](const label p) { return x[p]; });
    parcelListWriter(io("U"), "vectorField")
        .writeList<vector>(n, [&](const label p) { return vector(v[p]*e); });
    parcelListWriter(io("d"), "scalarField")
        .writeList<scalar>
        (
            n,
            [&](const label p) { return scalar(2*parcels_.radius(p)); }
        );
    parcelListWriter(io("nParticle"), "scalarField")
        .writeList<scalar>
        (
            n, [&](const label p) { return parcels_.nParticle(p); }
        );
    parcelListWriter(io("typeId"), "labelField")
        .writeList<label>
        (
            n, [&](const label p) { return label(parcels_.typeId()[p]); }
        );
}


// ************************************************************************* //
