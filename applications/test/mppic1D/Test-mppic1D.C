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

Application
    Test-mppic1D

Description
    Unit tests of the mppic1D kernels on the column of the given case
    (uniform or graded): hat and face weights, the block-tridiagonal solve
    against a dense solve, the drag laws against hand-computed values,
    conservation of particles and gas mass over a run, the discrete
    identities of the scheme ([34] with [36], [41] with [42], [28]-[29]),
    and the Stokes relaxation of a single particle.

    Each check prints "PASS: <name>" or "FAIL: <name>"; the exit code is
    the number of failures (0: all passed).

    The dictionaries of each configuration are written into the case's
    constant/ before the model reads them.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "mppicColumn.H"
#include "OFstream.H"
#include "Random.H"
#include "SquareMatrix.H"
#include "logLine.H"
#include "numberFormat.H"
#include "columnTime.H"
#include <cstdio>
#include <cstring>
#include <iomanip>
#include <limits>
#include <sstream>

using namespace Foam;
using namespace Foam::mppic1D;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

static label nFail = 0;
static label nPass = 0;

static void check(const std::string& name, bool ok, const std::string& detail)
{
    Info<< (ok ? "PASS: " : "FAIL: ") << name.c_str() << " "
        << detail.c_str() << endl;
    (ok ? nPass : nFail)++;
}

static std::string num(const scalar x)
{
    std::ostringstream os;
    os.precision(3);
    os << x;
    return os.str();
}


//- Texts against their reference (printf's, Time's): how many differ and
//  the first that does
struct textComparison
{
    label n = 0, differ = 0;
    std::string first;

    void operator()(const std::string& a, const std::string& b)
    {
        ++n;
        if (a != b)
        {
            if (!differ) first = a + " vs " + b;
            ++differ;
        }
    }

    //- Check that none differ; what names the texts and the reference
    void check(const std::string& name, const std::string& what) const
    {
        ::check(name, differ == 0,
            "(" + std::to_string(differ) + " of " + std::to_string(n) + " "
          + what + (differ ? ": " + first : "") + ")");
    }
};


//- Write the dictionaries of one configuration into constant/
static void writeCase
(
    const Time& runTime,
    const string& gas,
    const string& cloud,
    const vector& g
)
{
    const fileName dir(runTime.path()/runTime.constant());
    {
        OFstream os(dir/"gasProperties");
        os  << "FoamFile { version 2.0; format ascii; class dictionary;"
            << " object gasProperties; }" << nl << gas.c_str() << nl;
    }
    {
        OFstream os(dir/"cloudProperties");
        os  << "FoamFile { version 2.0; format ascii; class dictionary;"
            << " object cloudProperties; }" << nl << cloud.c_str() << nl;
    }
    {
        OFstream os(dir/"g");
        os  << "FoamFile { version 2.0; format ascii;"
            << " class uniformDimensionedVectorField; object g; }" << nl
            << "dimensions [0 1 -2 0 0 0 0]; value " << g << ";" << nl;
    }
}


static const char* airGas =
    "equationOfState { type adiabaticPerfectGas; pRef 1e5; rhoRef 1; }\n"
    "mu 2e-2;\n";


//- A dense slug with drag and solids stress, over the top half, in the
//  paper's scheme (the identities of testIdentities are its [28], [34],
//  [36] and [41]-[42] with the face force and the upwind void fraction)
static string denseCloud(const word& drag, const label nParcels)
{
    return
        "rho 1000;\n"
        "sortInterval 0;\n"    // parcel order fixed: v^n and v^{n+1} pair up
        "stressInterpolation face;\n"
        "species { particles { radius 1e-3; } }\n"
        "drag { type " + drag + "; ReynoldsTerm false; }\n"
        "solidsStress { type HarrisCrighton; Ps 5; alphaPacked 0.7; }\n"
        "injection { slug { species particles; nParcels "
      + Foam::name(nParcels) + "; start 0.5; end 1; alpha 0.2; } }\n";
}


// * * * * * * * * * * * * * * * * Tests * * * * * * * * * * * * * * * * * * //

static void testWeights(const columnMesh& col)
{
    Random rnd(1234);
    const label N = col.nCells();
    scalar sumErr = 0, linErr = 0;
    label segErr = 0;

    for (label j = 0; j < 10000; ++j)
    {
        const scalar x =
            col.xMin() + rnd.sample01<scalar>()*col.length();
        const label k = col.segment(x);
        const scalar w = col.upperWeight(k, x);

        // Brute force segment: number of centres at or below x
        label kb = 0;
        forAll(col.xc(), i) if (col.xc()[i] <= x) ++kb;
        if (kb != k) ++segErr;

        // Padded weights: cells k-1, k with (1 - w), w
        scalarField S(N + 2, Zero);
        S[k] += 1 - w;
        S[k + 1] += w;
        sumErr = max(sumErr, mag(sum(S) - 1));

        // Linear fields are reproduced off the wall half cells
        if (k > 0 && k < N)
        {
            const scalar xi = (1 - w)*col.xc()[k - 1] + w*col.xc()[k];
            linErr = max(linErr, mag(xi - x)/col.length());
        }
        if (w < -1e-12 || w > 1 + 1e-12) ++segErr;
    }

    check("weights.segment", segErr == 0,
        "(10000 random positions, " + num(segErr) + " wrong)");
    check("weights.sumToOne", sumErr < 1e-14, "(max |sum S - 1| "
        + num(sumErr) + ")");
    check("weights.linear", linErr < 1e-14, "(max |sum S_i x_i - x|/L "
        + num(linErr) + ")");
}


static void testBlockSolver()
{
    const label n = 9;
    Random rnd(42);
    blockTridiagonal2 sys(n);
    for (label i = 0; i < n; ++i)
    {
        for (direction c = 0; c < 4; ++c)
        {
            sys.lower()[i][c] = i > 0 ? rnd.sample01<scalar>() - 0.5 : 0;
            sys.upper()[i][c] = i < n - 1 ? rnd.sample01<scalar>() - 0.5 : 0;
            sys.diag()[i][c] = rnd.sample01<scalar>() - 0.5;
        }
        sys.diag()[i].xx() += 3;
        sys.diag()[i].yy() += 3;
        sys.source()[i] = vector2D(rnd.sample01<scalar>(), rnd.sample01<scalar>());
    }

    Field<vector2D> x;
    sys.solve(x);

    // Dense system, Gaussian elimination with partial pivoting
    const label m = 2*n;
    SquareMatrix<scalar> A(m, Zero);
    scalarField b(m);
    for (label i = 0; i < n; ++i)
    {
        for (label r = 0; r < 2; ++r)
        {
            b[2*i + r] = sys.source()[i][r];
            for (label c = 0; c < 2; ++c)
            {
                A(2*i + r, 2*i + c) = sys.diag()[i][2*r + c];
                if (i > 0) A(2*i + r, 2*(i - 1) + c) = sys.lower()[i][2*r + c];
                if (i < n - 1)
                {
                    A(2*i + r, 2*(i + 1) + c) = sys.upper()[i][2*r + c];
                }
            }
        }
    }
    for (label k = 0; k < m; ++k)
    {
        label piv = k;
        for (label i = k + 1; i < m; ++i)
        {
            if (mag(A(i, k)) > mag(A(piv, k))) piv = i;
        }
        for (label c = 0; c < m; ++c) Swap(A(k, c), A(piv, c));
        Swap(b[k], b[piv]);
        for (label i = k + 1; i < m; ++i)
        {
            const scalar f = A(i, k)/A(k, k);
            for (label c = k; c < m; ++c) A(i, c) -= f*A(k, c);
            b[i] -= f*b[k];
        }
    }
    scalarField xd(m);
    for (label i = m - 1; i >= 0; --i)
    {
        scalar s = b[i];
        for (label c = i + 1; c < m; ++c) s -= A(i, c)*xd[c];
        xd[i] = s/A(i, i);
    }

    scalar err = 0;
    for (label i = 0; i < n; ++i)
    {
        for (label r = 0; r < 2; ++r)
        {
            err = max(err, mag(x[i][r] - xd[2*i + r])/max(mag(xd[2*i + r]), 1e-300));
        }
    }
    check("blockSolver.dense", err < 1e-12,
        "(max relative difference to a dense solve " + num(err) + ")");
    const scalar res = sys.relativeResidual(x);
    check("blockSolver.residual", res < 1e-14,
        "(relative residual " + num(res) + ")");
}


// The vector of Re^(2/3) in testDrag is inlined: no ABI of a vector
// argument or result applies (GCC warns at the end of the unit)
#pragma GCC diagnostic ignored "-Wpsabi"

static void testDrag()
{
    const scalar mu = 2e-2, rhoS = 1000;
    dictionary gasDict;
    gasDict.add("mu", mu);

    // r = 2^-10 m: exact in the parcels' single-precision radii
    const float r = 0.0009765625f;
    const scalar slip = 2.0, rhoG = 1.2, eps = 0.8;
    const scalar Re = 2*rhoG*slip*r/mu;

    // [6] as printed: D = Cd 3/8 rhoG/rhoS |u - v|/r
    auto paperD = [&](const bool withRe)
    {
        const scalar Cd =
            24/Re*(std::pow(eps, -2.65)
          + (withRe ? std::pow(Re, 2.0/3.0)/6*std::pow(eps, -1.78) : 0));
        return Cd*3.0/8.0*rhoG/rhoS*slip/r;
    };

    for (const bool withRe : {true, false})
    {
        dictionary d;
        d.add("type", "ORourke");
        d.add("ReynoldsTerm", withRe);
        autoPtr<dragModel> drag(dragModel::New(d, gasDict, rhoS));
        scalar D;
        const label cell = 1;
        drag->correct(scalarField({0.5, eps, 0.9}));
        drag->D(1, &r, &slip, &rhoG, &cell, nullptr, &D);
        const scalar ref = paperD(withRe);
        check
        (
            withRe ? "drag.ORourke.Re" : "drag.ORourke.noRe",
            mag(D - ref) < 1e-12*ref,
            "(D " + num(D) + " vs [6] " + num(ref) + " 1/s)"
        );
    }
    {
        dictionary d;
        d.add("type", "Stokes");
        autoPtr<dragModel> drag(dragModel::New(d, gasDict, rhoS));
        scalar D;
        const label cell = 0;
        drag->correct(scalarField(1, eps));
        drag->D(1, &r, &slip, &rhoG, &cell, nullptr, &D);
        // D_s = 9 mu/(2 rho_s r^2) (90 1/s for table 1's 1 mm)
        const scalar Ds = 9*mu/(2*rhoS*sqr(scalar(r)));
        check("drag.Stokes", mag(D - Ds) < 1e-12*Ds,
            "(D " + num(D) + " vs 9 mu/(2 rho_s r^2) = " + num(Ds) + " 1/s)");
    }
    {
        dictionary d;
        d.add("type", "constant");
        d.add("D", 1e20);
        autoPtr<dragModel> drag(dragModel::New(d, gasDict, rhoS));
        scalar D;
        const label cell = 0;
        drag->correct(scalarField(1, eps));
        drag->D(1, &r, &slip, &rhoG, &cell, nullptr, &D);
        check("drag.constant", D == 1e20, "(D " + num(D) + ")");
        check("drag.none", !dragModel::New
        (
            dictionary(IStringStream("type none;")()), gasDict, rhoS
        )->active(), "(inactive)");
    }

    // Re^(2/3) of the kernels: a vector of Re (the vector kernels' form)
    // gives the scalar's bits, within 1e-11 of cbrt(Re^2) from 1e-6 up
    // (0 and below 1e-300: a term below 1e-200 of D_s), and over a sweep
    // of the Re that occur, 1e-8 to 1e4 (dragLaw.H: 8.1e-12)
    {
        typedef scalar V __attribute__((vector_size(8*sizeof(scalar))));
        typedef uint64_t U __attribute__((vector_size(8*sizeof(uint64_t))));
        const scalar Re[16] =
        {
            0, 1e-310, 1e-300, 1e-6, 0.37, 1, 2, 3, 7.5, 10, 123.456, 1e3,
            2.5e4, 1e6, 3.3e7, 1e12
        };
        bool same = true;
        scalar err = 0;
        for (label h = 0; h < 16; h += 8)
        {
            V x;
            std::memcpy(&x, Re + h, sizeof(x));
            const V y = dragLaw::twoThirdsPowerOf<V, U>(x);
            for (label l = 0; l < 8; ++l)
            {
                const scalar s = dragLaw::twoThirdsPower(Re[h + l]);
                same = same && std::memcmp(&s, &y[l], sizeof(s)) == 0;
                if (Re[h + l] >= 1e-6)
                {
                    const scalar ref = std::cbrt(sqr(Re[h + l]));
                    err = max(err, mag(s - ref)/ref);
                }
            }
        }
        const label nSweep = 400000;
        scalar sweepErr = 0;
        for (label h = 0; h < nSweep; h += 8)
        {
            V x;
            for (label l = 0; l < 8; ++l)
            {
                x[l] = 1e-8*std::pow(1e12, scalar(h + l)/(nSweep - 1));
            }
            const V y = dragLaw::twoThirdsPowerOf<V, U>(x);
            for (label l = 0; l < 8 && h + l < nSweep; ++l)
            {
                const scalar s = dragLaw::twoThirdsPower(x[l]);
                same = same && std::memcmp(&s, &y[l], sizeof(s)) == 0;
                const scalar ref = std::cbrt(sqr(x[l]));
                sweepErr = max(sweepErr, mag(s - ref)/ref);
            }
        }
        check("drag.twoThirdsPower.vector", same, "(the scalar's bits)");
        check("drag.twoThirdsPower.cbrt", err < 1e-11,
            "(largest relative difference to cbrt(Re^2) " + num(err) + ")");
        check("drag.twoThirdsPower.sweep", sweepErr < 1e-11,
            "(Re 1e-8 to 1e4: largest relative difference to cbrt(Re^2) "
          + num(sweepErr) + ")");
    }
}


//- One step of a dense slug: the scheme's discrete identities
static void testIdentities(const Time& runTime, mppicColumn& model)
{
    const gridSystem& grid = model.grid();
    const scalarField& uGas = model.forcing().uGas;
    const columnMesh& col = model.column();
    const label N = col.nCells();
    const scalar A = col.area();
    const scalar rhoS = model.cloud().rhoS();

    // A few steps first, so that the gas moves and the bed forms
    for (label i = 0; i < 20; ++i) model.evolve();

    const scalarField x0(model.cloud().parcels().x());
    const scalarField v0(model.cloud().parcels().v());
    model.evolve();
    const parcelArrays& pa = model.cloud().parcels();
    labelList seg;
    scalarField Dp;
    model.cloud().provisional(model.gas(), x0, v0, seg, Dp);

    // Face sums over the parcels of each interior segment
    scalarField Q41(N + 1, Zero), F34(N + 1, Zero), tau28(N + 1, Zero);
    for (label p = 0; p < pa.size(); ++p)
    {
        const label k = seg[p];
        if (k == 0 || k == N) continue;
        const scalar vol = pa.volume(p);
        const scalar gradP = (grid.pTilde()[k] - grid.pTilde()[k - 1])/col.h()[k];
        const scalar gradTau =
            (grid.tauTilde()[k] - grid.tauTilde()[k - 1])/col.h()[k];
        Q41[k] += vol*(pa.v()[p] - v0[p]);
        F34[k] += rhoS*vol*(Dp[p]*(uGas[k] - pa.v()[p]) - gradP/rhoS);
        tau28[k] += vol/grid.thetaF()[k]*gradTau;
    }

    scalar errQ = 0, maxQ = 0, errF = 0, maxF = 0, lhs = 0, rhs = 0;
    for (label k = 1; k < N; ++k)
    {
        const scalar Ah = A*col.h()[k];
        Q41[k] /= Ah;
        F34[k] /= Ah;
        errQ = max(errQ, mag(Q41[k] - grid.Q()[k]));
        maxQ = max(maxQ, mag(grid.Q()[k]));

        const scalar gradP = (grid.pTilde()[k] - grid.pTilde()[k - 1])/col.h()[k];
        const scalar gradTau =
            (grid.tauTilde()[k] - grid.tauTilde()[k - 1])/col.h()[k];
        const scalar Fgrid =
            grid.coeffA()[k]*model.gas().alphaRhoUf()[k] - grid.coeffB()[k]
          - grid.coeffC()[k]*gradP + grid.coeffD()[k]*gradTau;
        errF = max(errF, mag(F34[k] - Fgrid));
        maxF = max(maxF, mag(F34[k]));

        // [29]: faces without parcels carry no stress force
        lhs += tau28[k];
        if (grid.thetaF()[k] > 0)
        {
            rhs += A*(grid.tauTilde()[k] - grid.tauTilde()[k - 1]);
        }

        if (grid.thetaF()[k] > 0)
        {
            // Identities of the coefficients (doc/scheme.md section 3.4):
            // E = C/theta_f, D + E = 1
            const scalar c = grid.coeffC()[k], e = grid.coeffE()[k];
            if (mag(e - c/grid.thetaF()[k]) > 1e-12*max(e, 1e-30)
             || mag(grid.coeffD()[k] + e - 1) > 1e-12)
            {
                errF = GREAT;
            }
        }
    }

    check("identity.Q41vs42", errQ <= 1e-10*maxQ,
        "(max |[41] - [42]| " + num(errQ) + ", max |Q| " + num(maxQ) + ")");
    check("identity.F34vs36", errF <= 1e-10*maxF,
        "(max |[34] - A M + B + C dp - D dtau| " + num(errF)
      + ", max |F| " + num(maxF) + ")");
    check("identity.stress28", mag(lhs - rhs) <= 1e-10*mag(rhs) + 1e-30,
        "(sum_p vol/theta_p dtau/dx " + num(lhs) + " vs sum_f A dtau "
      + num(rhs) + ")");
    check("gridSolve.residual", grid.residual() < 1e-8,
        "(relative residual " + num(grid.residual()) + ")");
}


static void testConservation(mppicColumn& model, const label nSteps)
{
    const scalar n0 = model.cloud().parcels().totalParticles();
    const scalar m0 = model.gas().mass();
    for (label i = 0; i < nSteps; ++i) model.evolve();
    const scalar n1 = model.cloud().parcels().totalParticles();
    const scalar m1 = model.gas().mass();
    const scalarField& x = model.cloud().parcels().x();
    const bool inside =
        min(x) >= model.column().xMin() && max(x) <= model.column().xMax();

    check("conservation.particles", n1 == n0 && model.cloud().parcels().size() > 0,
        "(real particles " + num(n0) + " -> " + num(n1) + " after "
      + num(nSteps) + " steps)");
    check("conservation.gasMass", mag(m1 - m0) < 1e-12*m0,
        "(relative change " + num((m1 - m0)/m0) + ")");
    check("conservation.inside", inside, "(all parcels inside the column)");
    check("conservation.packing", max(model.cloud().theta()) < 0.7,
        "(max theta " + num(max(model.cloud().theta())) + " < alphaPacked 0.7)");
}


static void testStokesRelaxation(Time& runTime, const fvMesh& mesh)
{
    writeCase
    (
        runTime, airGas,
        "rho 1000;\n"
        "species { particles { radius 1e-3; } }\n"
        "drag { type Stokes; }\n"
        "solidsStress { type none; }\n"
        "injection { one { species particles; nParcels 1; start 0.85;"
        " end 0.95; nParticle 1; } }\n",
        vector(0, -9, 0)
    );
    mppicColumn model(mesh);
    const scalar dt = runTime.deltaTValue();
    const scalar Ds = 90, g = 9;

    // Terminal velocity with the buoyancy of the (hydrostatic) gas
    const scalar vt = -g/Ds*(1 - 1.0/1000);
    const label n1 = label(1.0/(Ds*dt) + 0.5);
    const label n2 = 10*n1;
    scalar v1 = 0;
    for (label n = 1; n <= n2; ++n)
    {
        model.evolve();
        if (n == n1) v1 = model.cloud().parcels().v()[0];
    }
    const scalar v2 = model.cloud().parcels().v()[0];

    // Backward Euler relaxes as (1 + dt D)^-n; the gas adds pressure
    // gradients of order rho_G g/rho_s = 1e-3 of gravity, hence 2e-3
    const scalar ref1 = vt*(1 - std::pow(1 + dt*Ds, -n1));
    const scalar ref2 = vt*(1 - std::pow(1 + dt*Ds, -n2));
    check("stokes.timeConstant", mag(v1/ref1 - 1) < 2e-3,
        "(v(1/D_s) " + num(v1) + " vs " + num(ref1) + " m/s)");
    check("stokes.terminal", mag(v2/ref2 - 1) < 2e-3,
        "(v(10/D_s) " + num(v2) + " vs " + num(ref2) + " m/s)");
}


// The log's numbers against printf's %g: random mantissas at every decimal
// exponent of the log's range, the numbers printf rounds at a tie of the
// last digit (exact binary fractions), and the edges
static void testLogNumbers()
{
    Random rnd(1234);
    textComparison texts;
    auto compare = [&](const double x)
    {
        char a[32], b[32];
        const int na = logLine::formatG(a, x);
        std::snprintf(b, sizeof(b), "%g", x);
        texts(std::string(a, na), b);
    };
    for (label i = 0; i < 400000; ++i)
    {
        const double m = 1 + 9*rnd.sample01<scalar>();
        const int e = int(rnd.position<scalar>(-22, 22));
        compare((i % 2 ? -1 : 1)*m*std::pow(10.0, e));
    }
    for (int k = -70; k <= 70; ++k)
    {
        compare(std::ldexp(1.0, k));
        compare(std::ldexp(3.0, k));
        compare(-std::ldexp(5.0, k));
    }
    for (const double x : {0.0, -0.0, 1.0, 9.999995, 9.9999949, 999999.5,
        999999.4, 1e-5, 9.9999995e-5, 1e-4, 123456.0, 1234567.0, 1e20, 1e21,
        1e-20, 1e-21, 0.1, 0.7, 2.5e-7, 1.0/3})
    {
        compare(x);
    }
    texts.check("logLine.printfG", "numbers differ from printf's %g");
}


// The files' numbers (numberFormat) against printf's %.*g, %.*f and %.*e
// at the precisions of a log, a time name and a restart (6, 10, 17):
// random mantissas over the whole range of doubles, exact binary
// fractions (ties of the last digit), the edges; and a stream whose
// flags are num_put's own (showpos, width) as num_put writes them
static void testNumberFormat()
{
    std::ostringstream os;
    os.imbue(std::locale(std::locale::classic(), new numberFormat));
    std::ostringstream ref;
    ref.imbue(std::locale::classic());
    Random rnd(4321);
    textComparison texts;
    auto compare = [&](const double x)
    {
        typedef std::ios_base ios;
        const char* conv[3] = {"g", "f", "e"};
        const ios::fmtflags fields[3] = {ios::fmtflags(0), ios::fixed,
            ios::scientific};
        for (const int precision : {6, 10, 17})
        {
            for (int f = 0; f < 3; ++f)
            {
                // (fixed only where printf's text is short)
                if (f == 1 && !std::isless(std::fabs(x), 1e30)) continue;
                char b[512];
                const std::string spec = std::string("%.*") + conv[f];
                std::snprintf(b, sizeof(b), spec.c_str(), precision, x);
                os.str("");
                os.flags(fields[f]);
                os.precision(precision);
                os<< x;
                texts(os.str(), b);
            }
        }
        // num_put's own flags
        os.str("");
        ref.str("");
        os.flags(std::ios_base::showpos);
        ref.flags(std::ios_base::showpos);
        os.precision(17);
        ref.precision(17);
        os<< std::setw(30) << x;
        ref<< std::setw(30) << x;
        texts(os.str(), ref.str());
    };
    for (label i = 0; i < 20000; ++i)
    {
        const double m = 1 + 9*rnd.sample01<scalar>();
        const int e = int(rnd.position<scalar>(-307, 307));
        compare((i % 2 ? -1 : 1)*m*std::pow(10.0, e));
    }
    for (int k = -1074; k <= 1022; k += 7)
    {
        compare(std::ldexp(1.0, k));
        compare(-std::ldexp(3.0, k));
    }
    for (const double x : {0.0, -0.0, 1.0, 0.5, 2.5, 9.999995, 999999.5,
        1e-5, 0.001, 59.999, 60.0, 0.1, 1.0/3, 1e300, 4.9e-324,
        std::numeric_limits<double>::max(),
        std::numeric_limits<double>::infinity(),
        -std::numeric_limits<double>::infinity(),
        std::numeric_limits<double>::quiet_NaN()})
    {
        compare(x);
    }
    texts.check("numberFormat.printf", "numbers differ from printf's");
}


// The step's time names (columnTime) against Time::timeName's
static void testTimeNames()
{
    textComparison texts;
    for (label i = 0; i <= 100000; ++i)
    {
        for (const double t : {i*1e-3, i*1e-5, i*0.1 + 1e-12, i*7.3e-4})
        {
            char buf[64];
            const int nc = columnTime::formatName(buf, sizeof(buf), t);
            texts(std::string(buf, nc > 0 ? nc : 0), Time::timeName(t));
        }
    }
    texts.check("columnTime.names", "names differ from Time::timeName's");
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const columnMesh col(mesh);
    Info<< "Column of " << col.nCells() << " cells, "
        << (col.uniform() ? "uniform" : "graded") << nl << endl;

    testWeights(col);
    testBlockSolver();
    testLogNumbers();
    testNumberFormat();
    testTimeNames();
    testDrag();

    runTime.setDeltaT(1e-3);
    {
        writeCase(runTime, airGas, denseCloud("ORourke", 400), vector(0, -9, 0));
        mppicColumn model(mesh);
        testIdentities(runTime, model);
        testConservation(model, 2000);
    }

    runTime.setDeltaT(1e-4);
    testStokesRelaxation(runTime, mesh);

    Info<< nl << nPass << " passed, " << nFail << " failed" << endl;
    return nFail;
}


// ************************************************************************* //
