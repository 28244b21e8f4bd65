#!/usr/bin/python3
"""mppicDenseFoam and OpenFOAM's own MPPICFoam side by side.

Problems 7 (dispersed slug) and 8 (granular sedimentation) of Andrews &
O'Rourke (1996) on the same 1 m column, with the same particles (rho 1000,
d 2 mm), the same parcels (uniformly spaced over 0.5-1 m: 200 for the slug at
theta 5.22e-4, 500 x 47,746 for the granular slab), the same gas (rho 1,
mu 2e-2; MPPICFoam's gas is incompressible, nu 0.02), gravity 9, the same
grids (25 and 50 cells) and time steps (2e-3, 1e-3 s).

mppicDenseFoam runs tutorials/dispersedSlug and tutorials/granularSedimentation;
MPPICFoam (Debian's v1912, /usr/bin/MPPICFoam) runs the cases in
validation/peer/MPPICFoam/ (adapted from v1912's MPPICFoam/column tutorial):
WenYuDrag + gravity, no packing for the slug, explicit packing with
Harris-Crighton stress (pSolid 5, beta 1, alphaPacked 0.7) for the granular
slab. validation/results/peer.md lists what differs between the setups.

Measured, for both solvers, from the written fields only:
- slug: fall velocity = (mean parcel height at 2 s - at 4 s)/2 against
  driftflux.slug_fall_speed() (0.09966 m/s); also the same from the
  theta-weighted centroid of the grid profile (as validation/dispersedSlug.py)
  and the relative L1 error of the 4 s profile against the analytic profile
  (as validation/convergence.py: cell averages of the drift-flux slug, a
  shock on top and a 1.2 mm fan at the bottom, started from rest);
- granular: top edge A = the theta = 0.1 level coming down from the top,
  linear between cell centres, at 2 s and 5 s, against
  driftflux.sedimentation_fronts(t).x_a (0.929 / 0.823 m);
- wall and CPU time of each run and ns per parcel-step;
- cost: the same problems with 100x the parcels (10x in quick mode, same
  theta), run for n1 and n2 steps without output; the marginal cost per
  step (T(n2) - T(n1))/(n2 - n1) excludes start-up, injection and output.

A second analytic column gives the drift-flux values for MPPICFoam's own drag
law (Wen-Yu keeps a 0.15 (eps Re)^0.687 term that cannot be switched off),
to separate the drag-law difference from the numerical error.

Full mode (default, ~5 min) adds the implicit-packing variant of MPPICFoam
for the granular slab, both solvers' granular runs on 100 cells (same
parcels) and to 60 s (the bed).
--quick (~1 min) runs the accuracy cases and smaller cost runs (20x parcels)
only.

Writes validation/results/peer.md and peer.json and prints the tables.
Run: cd /work/main && . etc/bashrc && /usr/bin/python3 validation/peer/compare.py [--quick]
"""
import argparse
import json
import os
import re
import shutil
import sys
import time

import numpy as np
from scipy.optimize import brentq

HERE = os.path.dirname(os.path.abspath(__file__))
VALIDATION = os.path.dirname(HERE)
ROOT = os.path.dirname(VALIDATION)
sys.path.insert(0, VALIDATION)
import caselib  # noqa: E402
from caselib import timed  # noqa: E402
import convergence  # noqa: E402
import driftflux  # noqa: E402
import foamio  # noqa: E402
import snapshot  # noqa: E402

SCRATCH = os.path.join(ROOT, "build", "validation", "peer")
TEMPLATES = os.path.join(HERE, "MPPICFoam")
RESULTS = os.path.join(VALIDATION, "results")

RADIUS = 1e-3
VP = 4.0/3.0*np.pi*RADIUS**3
MEDIUM = driftflux.PROBLEMS_5_9

SLUG = dict(tutorial="dispersedSlug", nParcels=200, lo=0.5, hi=1.0,
            theta0=5.22e-4, dt=2e-3, endTime=4.0, nCells=25)
SLUG["nParticle"] = SLUG["theta0"]*(SLUG["hi"] - SLUG["lo"])/SLUG["nParcels"]/VP
GRAN = dict(tutorial="granularSedimentation", nParcels=500, nParticle=47746,
            lo=0.5, hi=1.0, theta0=0.2, dt=1e-3, endTime=5.0, nCells=50)
LEVEL_A = 0.1           # theta level of the top edge A (theta0/2)
REFINED = 100           # cells of the refined granular runs (full mode)
STIFF_GAS = 1e7         # pRef of the gas variant as incompressible as MPPICFoam's
STIFF_LABEL = "mppicDenseFoam, pRef 1e7"


# ---------------------------------------------------------------------------
# Analytic values for MPPICFoam's own drag law
# ---------------------------------------------------------------------------
def wenyu_slip(eps, m=MEDIUM, d=2*RADIUS):
    """Equilibrium slip of MPPICFoam's WenYuDrag + gravity, no grad p force.

    D = 18 mu/(rho_s d^2) (1 + 0.15 (eps Re)^0.687) eps^-3.65, Re = rho_G w
    d/mu; D w = g (1 - rho_G/rho_s). Without the Re term this is the paper's
    eps^3.65 g b/D_s (drift flux [53], driftflux.slip_velocity).
    """
    ds = 18*m.mu/(m.rho_s*d*d)
    rhs = m.g*m.buoyancy
    w0 = rhs/(ds*eps**-3.65)

    def f(w):
        return ds*eps**-3.65*(1 + 0.15*(eps*m.rho_g*w*d/m.mu)**0.687)*w - rhs
    return brentq(f, 0.0, w0, xtol=1e-15, rtol=1e-14)


def wenyu_particle_speed(theta):
    """Fall speed (positive) eps w of particles in a suspension at theta."""
    return (1 - theta)*wenyu_slip(1 - theta)


# ---------------------------------------------------------------------------
# Running
# ---------------------------------------------------------------------------
def write_positions(path, n, lo, hi):
    """manualInjection positions: x_j = lo + (j + 1/2)(hi - lo)/n, as
    mppicDenseFoam's injection places them, on the column axis."""
    with open(path, "w") as f:
        f.write("FoamFile\n{\n    version 2.0;\n    format ascii;\n"
                "    class vectorField;\n    object kinematicCloudPositions;\n}\n\n"
                "%d\n(\n" % n)
        for j in range(n):
            f.write("(0.5 %.15g 0.5)\n" % (lo + (j + 0.5)*(hi - lo)/n))
        f.write(")\n")


def mppic_case(prob, name, nParcels=None, endTime=None, packing=None,
               noOutput=False, cells=None):
    """Scratch copy of a validation/peer/MPPICFoam case, meshed."""
    dst = os.path.join(SCRATCH, name)
    shutil.rmtree(dst, ignore_errors=True)
    shutil.copytree(os.path.join(TEMPLATES, prob["tutorial"]), dst)
    if cells:
        caselib.set_entries(os.path.join(dst, "system", "blockMeshDict"),
                            {"nCells": cells})
    n = nParcels or prob["nParcels"]
    cp = os.path.join(dst, "constant", "kinematicCloudProperties")
    injection, = caselib.keywords(cp, "subModels/injectionModels")
    cloud = {"subModels/injectionModels/%s/nParticle" % injection:
             "%.10g" % (prob["nParticle"]*prob["nParcels"]/n)}
    if packing:
        cloud["subModels/packingModel"] = packing
    caselib.set_entries(cp, cloud)
    write_positions(os.path.join(dst, "constant", "kinematicCloudPositions"),
                    n, prob["lo"], prob["hi"])
    control = {"endTime": "%.10g" % (endTime or prob["endTime"])}
    if noOutput:
        control.update(writeControl="timeStep", writeInterval=100000000)
    elif (endTime or prob["endTime"]) > 10:
        control["writeInterval"] = 10
    caselib.set_entries(os.path.join(dst, "system", "controlDict"), control)
    timed(dst, "blockMesh")
    return dst


def ours_case(prob, name, nParcels=None, endTime=None, noOutput=False,
              cells=None, pRef=None):
    """Scratch copy of the mppicDenseFoam tutorial, meshed."""
    dst = caselib.copy_case(prob["tutorial"], os.path.join("peer", name))
    if cells:
        caselib.set_entries(os.path.join(dst, "system", "blockMeshDict"),
                            {"nCells": cells})
    if pRef:
        caselib.set_entries(os.path.join(dst, "constant", "gasProperties"),
                            {"equationOfState/pRef": pRef})
    cp = os.path.join(dst, "constant", "cloudProperties")
    if nParcels:
        cloud = {"injection/slug/nParcels": nParcels}
        # the slug's injection gives alpha: nothing else to set
        if "nParticle" in caselib.keywords(cp, "injection/slug"):
            cloud["injection/slug/nParticle"] = "%.10g" % (
                prob["nParticle"]*prob["nParcels"]/nParcels)
        caselib.set_entries(cp, cloud)
    control = {"endTime": "%.10g" % (endTime or prob["endTime"])}
    if noOutput:
        control["writeInterval"] = 100000000
    elif (endTime or prob["endTime"]) > 10:
        control["writeInterval"] = 10
    caselib.set_entries(os.path.join(dst, "system", "controlDict"), control)
    timed(dst, "blockMesh")
    return dst


# ---------------------------------------------------------------------------
# Measuring
# ---------------------------------------------------------------------------
def theta_profile(case, t, solver):
    if solver == "ours":
        return foamio.profile(case, t)
    x, a = foamio.profile(case, t, field="alpha.air")
    return x, 1 - a


def parcel_heights(case, t, solver):
    d = os.path.join(case, foamio.time_dir(case, t), "lagrangian")
    if solver == "ours":
        return foamio.read_field(os.path.join(d, "particles", "axialPosition"))
    return foamio.positions(os.path.join(d, "kinematicCloud", "positions"))[0][:, 1]


def max_parcel_speed(case, t, solver):
    d = os.path.join(case, foamio.time_dir(case, t), "lagrangian",
                     "particles" if solver == "ours" else "kinematicCloud")
    U = foamio.read_field(os.path.join(d, "U"))
    return float(np.abs(U).max())


def weighted(exact, x, solver, sub=100):
    """An exact profile exact(xs) seen through the solver's grid weighting:
    hat averages over the two neighbouring cells (mppicDenseFoam's linear
    weighting [23]) or cell averages (MPPICFoam's cell sums of parcel
    volumes), at the cell centres x (away from the walls)."""
    dx = x[1] - x[0]
    if solver == "ours":
        xi = (np.arange(2*sub) + 0.5)/sub - 1
        w = 1 - np.abs(xi)
    else:
        xi = (np.arange(sub) + 0.5)/sub - 0.5
        w = np.ones(sub)
    th = exact((x[:, None] + dx*xi[None, :]).ravel()).reshape(len(x), len(xi))
    return (th*w[None, :]).sum(axis=1)/w.sum()


def measure_slug(case, solver):
    h2, h4 = parcel_heights(case, 2, solver), parcel_heights(case, 4, solver)
    v = (h2.mean() - h4.mean())/2

    vGrid = (foamio.centroid(*theta_profile(case, 2, solver))
             - foamio.centroid(*theta_profile(case, 4, solver)))/2
    x, a = theta_profile(case, 4, solver)
    # the same reference as validation/convergence.py: cell averages of the
    # drift-flux profile (shock on top, 1.2 mm fan at the bottom), moved up
    # by the start-up lag v/D (1.1 mm) of a fall from rest
    slug = convergence.Slug()
    exact = slug.exact_profile(x, 4)
    l1 = np.abs(a - exact).sum()/exact.sum()
    # and in the solver's own weighting: the cell averages above are
    # MPPICFoam's; a hat-weighted profile is smoother by construction
    lag = slug.ref*4 - slug.travel(4)
    own = weighted(lambda xs: driftflux.sedimentation_profile(
        xs - lag, 4, theta0=slug.THETA0), x, solver)
    l1Own = np.abs(a - own).sum()/own.sum()
    return dict(v=v, vGrid=vGrid, L1=l1, L1own=l1Own)


def measure_granular(case, solver):
    """A at 2 and 5 s, and the same level of the exact profile seen through
    the solver's grid weighting (where the edge lies in its cell moves the
    level of a sharp edge by up to a tenth of a cell)."""
    out = {}
    for t in (2, 5):
        x, a = theta_profile(case, t, solver)
        out["A%d" % t] = foamio.level_from_top(x, a, LEVEL_A)
        own = weighted(lambda xs: driftflux.sedimentation_profile(
            xs, t, theta0=GRAN["theta0"]), x, solver)
        out["A%dweighted" % t] = foamio.level_from_top(x, own, LEVEL_A)
    return out


def measure_bed(case, solver, t=60):
    """Bed state at t. MPPICFoam's alpha.air is clipped at 1 - alphaMax
    (theta <= 0.99): its theta is recounted from the parcels, as the cell sum
    of parcel volumes (KinematicCloud::theta())."""
    x, a = theta_profile(case, t, solver)
    if solver != "ours":
        dx = x[1] - x[0]
        h = parcel_heights(case, t, solver)
        counts = np.histogram(h, bins=len(x), range=(0.0, len(x)*dx))[0]
        a = counts*GRAN["nParticle"]*VP/dx
    return dict(thetaWall=float(a[0]), thetaMax=float(a.max()),
                level035=foamio.level_from_top(x, a, 0.35),
                maxSpeed=max_parcel_speed(case, t, solver))


# ---------------------------------------------------------------------------
# Reporting
# ---------------------------------------------------------------------------
def f4(v, fmt="%.5g"):
    return "-" if v is None else fmt % v


def pct(v):
    return "-" if v is None else "%+.3f%%" % (100*v)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true",
                    help="accuracy runs and small cost runs only (~1 min)")
    args = ap.parse_args()
    quick = args.quick
    t_start = time.time()
    os.makedirs(SCRATCH, exist_ok=True)
    os.makedirs(RESULTS, exist_ok=True)
    snapshot.use()                  # the same mppicDenseFoam build throughout

    refSlug = driftflux.slug_fall_speed()
    refSlugWY = wenyu_particle_speed(SLUG["theta0"])
    vA = driftflux.mono_velocity(GRAN["theta0"])           # signed
    vAWY = -wenyu_particle_speed(GRAN["theta0"])
    fronts = {t: driftflux.sedimentation_fronts(t).x_a for t in (2, 5)}
    frontsWY = {t: GRAN["hi"] + vAWY*t for t in (2, 5)}

    acc = []        # accuracy rows
    runs = {}       # run info per (problem, solver)

    def add_run(prob, solver, label, case, wall, cpu, cells=None):
        steps = int(round(prob["endTime"]/prob["dt"]))
        runs[(prob["tutorial"], label, cells)] = dict(
            problem=prob["tutorial"], solver=solver, variant=label,
            case=os.path.relpath(case, ROOT), wallTime=wall, cpuTime=cpu,
            steps=steps, parcels=prob["nParcels"],
            cells=cells or prob["nCells"],
            nsPerParcelStepWall=1e9*wall/(steps*prob["nParcels"]),
            nsPerParcelStepCpu=1e9*cpu/(steps*prob["nParcels"]))

    # -- accuracy: dispersed slug ------------------------------------------
    print("== dispersed slug", flush=True)
    for solver, label in (("ours", "mppicDenseFoam"), ("MPPICFoam", "MPPICFoam")):
        if solver == "ours":
            case = ours_case(SLUG, "ours_dispersedSlug")
            wall, cpu = timed(case, "mppicDenseFoam")
        else:
            case = mppic_case(SLUG, "MPPICFoam_dispersedSlug")
            wall, cpu = timed(case, "MPPICFoam")
        add_run(SLUG, solver, label, case, wall, cpu)
        m = measure_slug(case, solver)
        acc.append(dict(problem="7 dispersed slug", solver=label,
                        quantity="fall velocity, parcels 2-4 s [m/s]",
                        analytic=refSlug, analyticOwnLaw=refSlugWY if solver != "ours" else refSlug,
                        value=m["v"], error=m["v"]/refSlug - 1,
                        errorOwnLaw=m["v"]/(refSlugWY if solver != "ours" else refSlug) - 1))
        acc.append(dict(problem="7 dispersed slug", solver=label,
                        quantity="fall velocity, grid centroid 2-4 s [m/s]",
                        analytic=refSlug, analyticOwnLaw=refSlugWY if solver != "ours" else refSlug,
                        value=m["vGrid"], error=m["vGrid"]/refSlug - 1,
                        errorOwnLaw=m["vGrid"]/(refSlugWY if solver != "ours" else refSlug) - 1))
        acc.append(dict(problem="7 dispersed slug", solver=label,
                        quantity="profile at 4 s vs drift-flux profile (rel. L1)",
                        analytic=0.0, analyticOwnLaw=None, value=m["L1"],
                        error=m["L1"], errorOwnLaw=None))
        acc.append(dict(problem="7 dispersed slug", solver=label,
                        quantity="profile at 4 s vs drift-flux profile in the "
                        "solver's grid weighting (rel. L1)",
                        analytic=0.0, analyticOwnLaw=None, value=m["L1own"],
                        error=m["L1own"], errorOwnLaw=None))
        print("  %-15s v = %.5f m/s (%+.3f%%), wall %.2f s" % (
            label, m["v"], 100*(m["v"]/refSlug - 1), wall), flush=True)

    # -- accuracy: granular sedimentation -----------------------------------
    print("== granular sedimentation", flush=True)
    # The paper's grid, and (full mode) both solvers on twice as many cells
    # with the same parcels: the top edge's error at 50 cells is a tenth of
    # a cell either way, and depends on where the edge lies in its cell.
    # The paper's gas (pRef 1e5) is compressible enough to speed the slab's
    # fall by 0.3% (its pressure carries the slab's weight, 900 Pa): the
    # pRef 1e7 variant has the incompressible gas of MPPICFoam and of the
    # drift-flux solution
    variants = [("ours", "mppicDenseFoam", None, None),
                ("ours", STIFF_LABEL, STIFF_GAS, None),
                ("MPPICFoam", "MPPICFoam", None, None)]
    if not quick:
        variants += [("MPPICFoam", "MPPICFoam implicit packing", "implicit", None),
                     ("ours", "mppicDenseFoam", None, REFINED),
                     ("ours", STIFF_LABEL, STIFF_GAS, REFINED),
                     ("MPPICFoam", "MPPICFoam", None, REFINED)]
    for solver, label, option, cells in variants:
        # option: MPPICFoam's packing model, or mppicDenseFoam's gas pRef
        suffix = ("_%s" % option if option else "") + \
            ("_%dcells" % cells if cells else "")
        if solver == "ours":
            case = ours_case(GRAN, "ours_granularSedimentation" + suffix,
                             cells=cells, pRef=option)
            wall, cpu = timed(case, "mppicDenseFoam")
        else:
            case = mppic_case(GRAN, "MPPICFoam_granularSedimentation" + suffix,
                              packing=option, cells=cells)
            wall, cpu = timed(case, "MPPICFoam")
        add_run(GRAN, solver, label, case, wall, cpu, cells)
        m = measure_granular(case, solver)
        for t in (2, 5):
            x = m["A%d" % t]
            own = frontsWY[t] if solver != "ours" else fronts[t]
            acc.append(dict(
                problem="8 granular sedimentation"
                + (", %d cells" % cells if cells else ""), solver=label,
                quantity="top edge A (theta 0.1) at %d s [m]" % t,
                analytic=fronts[t], analyticOwnLaw=own, value=x,
                error=None if x is None else (x - GRAN["hi"])/(fronts[t] - GRAN["hi"]) - 1,
                errorOwnLaw=None if x is None else (x - GRAN["hi"])/(own - GRAN["hi"]) - 1,
                errorMm=None if x is None else 1e3*(x - fronts[t]),
                weighted=m["A%dweighted" % t],
                errorWeightedMm=None if x is None else
                1e3*(x - m["A%dweighted" % t])))
        print("  %-27s A(2 s) = %s, A(5 s) = %s m, wall %.2f s" % (
            label + (" %d cells" % cells if cells else ""), f4(m["A2"]),
            f4(m["A5"]), wall), flush=True)

    # -- the bed at 60 s (full mode) ------------------------------------------
    bed = []
    if not quick:
        print("== granular sedimentation to 60 s (the bed)", flush=True)
        for solver, label in (("ours", "mppicDenseFoam"), ("MPPICFoam", "MPPICFoam")):
            try:
                if solver == "ours":
                    case = ours_case(GRAN, "ours_granularBed", endTime=60)
                    wall, cpu = timed(case, "mppicDenseFoam")
                else:
                    case = mppic_case(GRAN, "MPPICFoam_granularBed", endTime=60)
                    wall, cpu = timed(case, "MPPICFoam")
                b = measure_bed(case, solver)
                b.update(solver=label, wallTime=wall, cpuTime=cpu)
            except RuntimeError as e:
                b = dict(solver=label, failed=str(e).splitlines()[0])
            bed.append(b)
            print("  %s: %s" % (label, b), flush=True)

    # -- cost: more parcels, two run lengths --------------------------------
    # Marginal cost from two run lengths per solver (more steps for
    # mppicDenseFoam, whose runs are otherwise too short to time); full mode
    # takes the fastest of five (mppicDenseFoam) or two (MPPICFoam)
    # repetitions of each run.
    print("== cost", flush=True)
    factor = 20 if quick else 100
    steps = {"ours": (200, 2200) if quick else (200, 2000),
             "MPPICFoam": (20, 120) if quick else (50, 250)}
    # mppicDenseFoam's runs differ by tens of ms, near its start-up
    # jitter: the fastest of five
    repeats = {"ours": 1 if quick else 5, "MPPICFoam": 1 if quick else 2}
    cost = []
    for prob in (SLUG, GRAN):
        N = prob["nParcels"]*factor
        for solver, label in (("ours", "mppicDenseFoam"), ("MPPICFoam", "MPPICFoam")):
            n1, n2 = steps[solver]
            t, own = {}, None
            cases = {}
            for n in (n1, n2):
                name = "%s_cost_%s_%d" % (solver, prob["tutorial"], n)
                if solver == "ours":
                    cases[n] = ours_case(prob, name, nParcels=N,
                                         endTime=n*prob["dt"], noOutput=True)
                else:
                    cases[n] = mppic_case(prob, name, nParcels=N,
                                          endTime=n*prob["dt"], noOutput=True)
            # the two lengths in turn, so that a spell of load on the
            # shared machine falls on both
            app = "mppicDenseFoam" if solver == "ours" else "MPPICFoam"
            for _ in range(repeats[solver]):
                for n in (n1, n2):
                    wc = timed(cases[n], app)
                    t[n] = min(t.get(n, wc), wc, key=lambda w: w[1])
            if solver == "ours":
                with open(os.path.join(cases[n2], "log.mppicDenseFoam")) as f:
                    m = re.search(r"parcel work\s+(\S+) ns per parcel-step",
                                  f.read())
                own = float(m.group(1)) if m else None
            wStep = (t[n2][0] - t[n1][0])/(n2 - n1)
            cStep = (t[n2][1] - t[n1][1])/(n2 - n1)
            cost.append(dict(problem=prob["tutorial"], solver=label,
                             parcels=N, cells=prob["nCells"], steps=[n1, n2],
                             wallTimes=[t[n1][0], t[n2][0]],
                             cpuTimes=[t[n1][1], t[n2][1]],
                             nsPerParcelStepWall=1e9*wStep/N,
                             nsPerParcelStepCpu=1e9*cStep/N,
                             ownTimerParcelWork=own))
            print("  %-22s %-15s %7d parcels: %.1f ns/parcel-step (cpu)" % (
                prob["tutorial"], label, N, 1e9*cStep/N), flush=True)

    total = time.time() - t_start
    snapshot.cleanup()
    report(quick, acc, list(runs.values()), bed, cost, total,
           dict(slug=refSlug, slugOwnLaw=refSlugWY, A=fronts, AOwnLaw=frontsWY,
                vA=vA, vAOwnLaw=vAWY))


DIFFERENCES = """\
## What differs between the two setups

Same: 1 m column along y, one cell in x and z (1 m2 cross-section), 25 cells
(slug) / 50 cells (granular), walls at both ends with e = 0, the same parcel
positions (x_j = 0.5 + (j + 1/2) 0.5/n) and particles per parcel, rho_s 1000,
d 2 mm, gas rho 1 and mu 2e-2, g 9, dt 2e-3 / 1e-3 s, end times 4 s / 5 s.

| | mppicDenseFoam (paper's scheme) | MPPICFoam v1912 (validation/peer/MPPICFoam/) |
|---|---|---|
| dimensions | 1D column grid | 3D solver on a (1 N 1) blockMesh with `empty` sides: 1-D gas and cloud ("Solving 1-D cloud"); `symmetry` sides (as v1912's column tutorial) give the same slug velocity to 8 digits |
| gas | adiabatic perfect gas, p_ref 1e5, gamma 1.4; no gas viscous stress. Compressible enough to matter for the granular slab: the gas pressure carries the slab's weight (900 Pa), and the slab falls 0.3% faster than with an incompressible gas (200 cells, 1-2 s). The rows 'pRef 1e7' take a gas incompressible to 1e-4, as MPPICFoam's and the drift-flux solution's | incompressible, rho 1, nu 0.02 (laminar viscous stress kept, negligible in 1D); PIMPLE, 1 outer, 2 pressure correctors |
| pressure on particles | particles feel -grad p/rho_s ([15], [35]) | no pressure-gradient force: the gas takes the whole grad p; buoyancy through the gravity force m g (1 - rho_G/rho_s) |
| drag | [6] without the Re term: D = D_s eps^-2.65 | `WenYuDrag`: D = D_s (1 + 0.15 (eps Re)^0.687) eps^-3.65. On particles without a grad p force the extra eps^-1 gives the same equilibrium slip, eps^3.65 g b/D_s, as the paper's law with grad p: the same drift flux. The 0.15 (eps Re)^0.687 term (+0.6% drag at Re = rho_G w d/mu = 0.01) cannot be switched off; the column "analytic, own law" gives the drift-flux values with it. `ErgunWenYuDrag` switches to Ergun below eps 0.8, i.e. exactly at the slab's theta 0.2; `PlessisMasliyahDrag` has a different voidage function |
| drag coupling | implicit, gas and particles solved together ([34]-[36], [A1]-[A6]) | particle velocity implicit (Euler) with the gas velocity of the last step; semi-implicit momentum source in the gas |
| gas values at parcels | u_G T-weighted (linear between faces), eps from the upwind cell ([33]) | `U.air cellPoint` (linear), `alpha.air` cell value of the parcel's cell |
| theta on the grid | hat functions S_i [23] (linear weighting) | cell sum of parcel volumes (nearest grid point) for the gas and the drag; the `dual` averaging (linear, on the points) only inside the packing model |
| solids stress | Harris-Crighton [7] tau = P_s theta/(theta_cp - theta), P_s 5, theta_cp 0.7, implicit through [26] in the particle continuity solve [39]/[42], on every parcel | `HarrisCrighton` tau = pSolid theta^beta/max(alphaPacked - theta, eps (1 - theta)) with pSolid 5, beta 1, alphaPacked 0.7, eps 1e-7: the same tau below close packing. `explicit` packing: dU = -dt grad(tau)/(rho_s theta) from the dual-averaged theta, applied only to parcels moving up the theta gradient relative to the mean velocity, limited (`absolute`, e 0.9, as v1912's tutorials). The `implicit` model (run as a variant) solves a theta diffusion equation with tau'(theta) dt/rho_s on the cell theta |
| walls | hat folded into the wall cell, reflection v -> -e v, e = 0 | `localInteraction` rebound, e = 0, mu = 0 |
| slug | no solids stress | `packingModel none` |
"""


def machine_line():
    """The processor and the parcel-loop path mppicDenseFoam's runs took
    (from the log of one of them)."""
    import glob
    import benchmark
    model, ext = benchmark.cpu_model()
    path = "?"
    for log in sorted(glob.glob(os.path.join(SCRATCH, "ours_*",
                                             "log.mppicDenseFoam"))):
        with open(log) as f:
            path = benchmark.loop_path(f.read())
        break
    return ("Processor: %s (%s); mppicDenseFoam's parcel loops: %s."
            % (model, ", ".join(ext), path))


def report(quick, acc, runs, bed, cost, total, refs):
    lines = ["# mppicDenseFoam vs MPPICFoam (OpenFOAM v1912) on the same column",
             "",
             ("Generated by `validation/peer/compare.py%s` in %.0f s (wall). "
              "mppicDenseFoam: a copy of the build taken at the start (commit "
              "%s%s, binary of %s); MPPICFoam: Debian's OpenFOAM v1912 "
              "(/usr/bin/MPPICFoam). Serial runs on a shared 2-core machine. "
              % (" --quick" if quick else "", total,
                 snapshot.info().get("commit", "?")[:10],
                 ", with uncommitted changes in src/ or applications/"
                 if snapshot.info().get("sourceModified") else "",
                 snapshot.info().get("binaryTime", "?")))
             + machine_line(),
             "Error = value/analytic - 1 for the slug velocity; for the top edge A "
             "the relative error of its displacement from 1 m (i.e. of its mean "
             "speed), and the position error in mm. \"own law\": against the "
             "drift flux of the solver's own drag law (for MPPICFoam Wen-Yu with "
             "its 0.15 (eps Re)^0.687 term: slug %.5f m/s, top edge speed %.5f m/s "
             "vs the paper's law %.5f and %.5f m/s)."
             % (refs["slugOwnLaw"], -refs["vAOwnLaw"], refs["slug"], -refs["vA"]),
             "",
             "The two solvers put the parcels on the grid differently: "
             "mppicDenseFoam by hat functions over two cells ([23]), MPPICFoam "
             "as cell sums. Seen through either weighting, the exact profile "
             "changes: a sharp edge's theta = 0.1 level moves by up to a tenth "
             "of a cell with the edge's place in its cell, and a hat-weighted "
             "profile is smoother than cell averages. The rows and columns "
             "\"in the solver's grid weighting\" compare each solver with the "
             "exact profile weighted as it weights its parcels (the paper's "
             "drag law), which leaves the error of where the parcels are. The "
             "100-cell rows run both solvers on twice the paper's cells with "
             "the same parcels.",
             "",
             "## Accuracy", "",
             "| problem | quantity | solver | analytic | analytic, own drag law | value | error | error vs own law | error [mm] | exact edge in the solver's weighting | error vs it [mm] |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in acc:
        lines.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            r["problem"], r["quantity"], r["solver"], f4(r["analytic"]),
            f4(r["analyticOwnLaw"]), f4(r["value"], "%.6g"),
            pct(r["error"]) if "L1" not in r["quantity"] else f4(r["error"], "%.4f"),
            pct(r["errorOwnLaw"]), f4(r.get("errorMm"), "%+.2f"),
            f4(r.get("weighted"), "%.6g"), f4(r.get("errorWeightedMm"), "%+.2f")))

    # error ratios
    lines += ["", "Error ratios |MPPICFoam| / |mppicDenseFoam| (same quantity; "
              "in brackets against each solver's own drag law):", ""]
    byq = {}
    for r in acc:
        byq.setdefault((r["problem"], r["quantity"]), {})[r["solver"]] = r
    for (p, q), d in byq.items():
        for so, o in d.items():
            if not so.startswith("mppicDenseFoam") or not o["error"]:
                continue
            for s, r in d.items():
                if s.startswith("mppicDenseFoam") or r["error"] is None:
                    continue
                own = ""
                if r.get("errorOwnLaw") is not None and o.get("errorOwnLaw"):
                    own = " (%.2f)" % (abs(r["errorOwnLaw"])/abs(o["errorOwnLaw"]))
                weighted = ""
                if r.get("errorWeightedMm") is not None and \
                        o.get("errorWeightedMm") is not None:
                    weighted = ("; against the exact edge in each solver's "
                                "weighting %+.2f vs %+.2f mm" % (
                                    r["errorWeightedMm"], o["errorWeightedMm"]))
                lines.append("- %s, %s, %s vs %s: %.2f%s%s" % (
                    p, q, s, so, abs(r["error"])/abs(o["error"]), own, weighted))

    lines += ["", "## Run time of the accuracy runs", "",
              "Wall and CPU time of the solver (start-up and output included); "
              "ns per parcel-step = time/(steps x parcels). The machine was shared "
              "with other jobs: CPU time is the steadier figure.", "",
              "| problem | solver | cells | parcels | steps | wall [s] | CPU [s] | ns/parcel-step (wall) | ns/parcel-step (CPU) |",
              "|---|---|---|---|---|---|---|---|---|"]
    for r in runs:
        lines.append("| %s | %s | %d | %d | %d | %.2f | %.2f | %.0f | %.0f |" % (
            r["problem"], r["variant"], r["cells"], r["parcels"], r["steps"],
            r["wallTime"], r["cpuTime"], r["nsPerParcelStepWall"],
            r["nsPerParcelStepCpu"]))
    lines += ["", "Time ratios MPPICFoam / mppicDenseFoam:", ""]
    for p in ("dispersedSlug", "granularSedimentation"):
        for r in runs:
            o = [q for q in runs if q["problem"] == p and q["solver"] == "ours"
                 and q["variant"] == "mppicDenseFoam" and q["cells"] == r["cells"]]
            if r["problem"] == p and r["solver"] != "ours" and o:
                lines.append("- %s, %s, %d cells: wall %.1fx, CPU %.1fx" % (
                    p, r["variant"], r["cells"], r["wallTime"]/o[0]["wallTime"],
                    r["cpuTime"]/max(o[0]["cpuTime"], 1e-9)))

    lines += ["", "## Cost per parcel-step", "",
              "Same problems with %dx the parcels (same theta), each run for n1 and n2 "
              "steps without output; marginal cost (T(n2) - T(n1))/((n2 - n1) N), "
              "so start-up, injection and output cancel. The cost includes the gas "
              "(grid) work per step; \"own timer\" is mppicDenseFoam's parcel-work "
              "figure from its log (parcel sums and moves only)." % (
                  cost[0]["parcels"]//SLUG["nParcels"]),
              "",
              "| problem | solver | cells | parcels | steps n1, n2 | wall n1, n2 [s] | CPU n1, n2 [s] | ns/parcel-step (wall) | ns/parcel-step (CPU) | own timer, parcel work [ns] |",
              "|---|---|---|---|---|---|---|---|---|---|"]
    for r in cost:
        lines.append("| %s | %s | %d | %d | %d, %d | %.3f, %.3f | %.3f, %.3f | %.3g | %.3g | %s |" % (
            r["problem"], r["solver"], r["cells"], r["parcels"], r["steps"][0],
            r["steps"][1], r["wallTimes"][0], r["wallTimes"][1], r["cpuTimes"][0],
            r["cpuTimes"][1], r["nsPerParcelStepWall"], r["nsPerParcelStepCpu"],
            f4(r["ownTimerParcelWork"], "%.1f")))
    lines += ["", "Cost ratios MPPICFoam / mppicDenseFoam:", ""]
    for p in ("dispersedSlug", "granularSedimentation"):
        d = {r["solver"]: r for r in cost if r["problem"] == p}
        if len(d) == 2:
            o, m = d["mppicDenseFoam"], d["MPPICFoam"]
            lines.append("- %s (%d parcels): wall %.1fx, CPU %.1fx" % (
                p, o["parcels"], m["nsPerParcelStepWall"]/o["nsPerParcelStepWall"],
                m["nsPerParcelStepCpu"]/o["nsPerParcelStepCpu"]))

    if bed:
        lines += ["", "## The bed at 60 s (granular sedimentation)", "",
                  "Static bed of the solids stress (driftflux): theta %.3f at the "
                  "wall, its theta = 0.35 level at %.4f m; at rest means every "
                  "parcel below 1e-4 m/s." % (driftflux.static_bed_wall_theta(),
                                              driftflux.static_bed_level_height()),
                  "",
                  "| solver | theta wall cell | max theta | theta 0.35 level [m] | max parcel speed [m/s] | wall [s] | CPU [s] |",
                  "|---|---|---|---|---|---|---|"]
        for b in bed:
            if "failed" in b:
                lines.append("| %s | failed: %s | | | | | |" % (b["solver"], b["failed"]))
            else:
                lines.append("| %s | %.3f | %.3f | %s | %.2e | %.1f | %.1f |" % (
                    b["solver"], b["thetaWall"], b["thetaMax"],
                    f4(b["level035"], "%.4f"), b["maxSpeed"], b["wallTime"],
                    b["cpuTime"]))

    lines += ["", DIFFERENCES]
    text = "\n".join(lines) + "\n"
    with open(os.path.join(RESULTS, "peer.md"), "w") as f:
        f.write(text)
    with open(os.path.join(RESULTS, "peer.json"), "w") as f:
        json.dump(dict(mode="quick" if quick else "full", totalWallTime=total,
                       solver=snapshot.info(),
                       references=refs, accuracy=acc, runs=runs, bed=bed,
                       cost=cost), f, indent=1, default=str)
    print()
    print(text)


if __name__ == "__main__":
    try:
        main()
    finally:
        snapshot.cleanup()
