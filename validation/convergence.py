#!/usr/bin/python3
"""Speed against error: convergence of mppicDenseFoam in cells, parcels per
cell and time step, for the paper's problems with an analytic reference.

Problems and error measures (all from the written files):
- 7 dispersed slug (tutorials/dispersedSlug, to 4 s): fall velocity error,
  v/0.09966 - 1 with v = (mean parcel height at 2 s - at 4 s)/2 (primary);
  the relative L1 error of the 4 s profile against the analytic moving step
  (cell averages of the drift-flux profile, driftflux.sedimentation_profile
  with theta0 5.22e-4: a shock at the top edge, a fan 1.2 mm wide at the
  bottom edge, moved up by the start-up lag v/D = 1.1 mm of a fall from rest
  with the drag function D [6]; without these two the reference's own error
  would dominate on fine grids).
- 8 granular sedimentation (tutorials/granularSedimentation, to 2 s): the
  top edge A (theta = 0.1 level from the top, linear between cell centres)
  at 2 s against driftflux.sedimentation_fronts(2).x_a, position error [m]
  (primary); the L1 error [m] of the lower profile (cell centres below the
  fan corner B) against driftflux.sedimentation_profile at 2 s, as in
  validation/granularSedimentation.py.
- 5 sound wave (tutorials/soundWave, if present; measured with
  validation/soundWave.py): mixture sound speed 2L/T against the continuous
  c_m = 29.52 m/s (gas inertia kept); the backward-Euler scheme converges to
  it as dt -> 0.
- 6 stress wave (tutorials/stressWave, if present; measured with
  validation/stressWave.py): stress wave speed against c_c = 0.1183 m/s.

Sweeps (parcels per cell, ppc = parcels per cell of the initially occupied
part: the 0.5 m slab for problems 7/8, the whole column for 5/6):
- grid: cells x ppc at the paper's time step;
- dx: cells 25..800 (20..320 sound, 40..640 stress) at a small time step
  and fixed ppc (the dx order);
- diag: cells and dt refined together (constant Courant number);
- dt: from 1/8-1/16 of the paper's up to Courant numbers above 1 (particle
  Courant 0.1 dt/dx for 7/8, acoustic c_m dt/dx for 5, c_c dt/dx for 6);
- ppc: 2..1000 parcels per cell at the paper's cells and dt;
- fine (problem 8): 50..1600 cells (3200 with --fine-max 3200) at 10
  parcels per cell of the column, dt = 1e-3*50/cells (constant parcel
  Courant number), to 5 s, for each coupling of SCHEMES (the paper's
  scheme, stressInterpolation linear, linear with relaxation damping):
  std theta over the uniform part of the slab (0.62-0.85 m) at 1 s, the
  points A, B, C at 2 s and 5 s against the drift flux as
  validation/granularSedimentation.py defines them, the lower-profile L1
  error at 2 s (C also on the profile's 1 cm means); observed orders
  over the smooth runs;
- fineppc (problem 8): 800, 1600, 3200 cells (up to --fine-max) with 4
  times the parcels, the default coupling, measured as fine (at 5 s C lies
  where a cell of fine holds about 2 parcels);
- bed (problem 8): the same runs to 60 s on 50..200 cells: the fastest
  parcel, the parcels still moving, and the static bed (wall theta, the
  theta = 0.35 level) against the hat-sampled stress balance.

Observed orders: least-squares slopes of log|E| against log dx (dx sweep)
and of log|E(dt) - E(dt_min)| against log dt (dt sweep, Courant <= 1; the
difference removes the dx part of the error). Wall time = the solver's
(blockMesh excluded); CPU time is recorded too.

Total run time about 5 min on 2 cores (serial runs) for the sweeps grid to
ppc, and about 25 min more for fine and bed (the 1600-cell runs to 5 s take
2 min each, 7 min with damping; 3200 cells 8 and 28 min); --quick runs a
reduced set (~2 min; fine on 50 and 100 cells, no bed); --sweeps runs only the
sweeps named and keeps the other rows of results/convergence.json;
--replot and --remeasure redo the tables and plots from
results/convergence.json (and the kept run directories) without running.
Writes validation/results/convergence.md, convergence.json,
convergence_<problem>.png (error against wall time, Pareto front marked)
and convergence_granularSedimentation_fine.png (the fine grids).
Run: cd /work/main && . etc/bashrc && /usr/bin/python3 validation/convergence.py [--quick]
     [--sweeps fine bed] [--fine-max 3200]
"""
import argparse
import json
import math
import os
import shutil
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
import caselib  # noqa: E402
from caselib import timed  # noqa: E402
import driftflux  # noqa: E402
import foamio  # noqa: E402
import snapshot  # noqa: E402

SCRATCH = os.path.join(ROOT, "build", "validation", "convergence")
RESULTS = os.path.join(HERE, "results")
V_T = 0.1           # terminal velocity, for the particle Courant number

# Couplings compared on the fine grids of problem 8 (sweeps "fine" and
# "bed"): name, description, cloudProperties entries set (or added) on the
# tutorial's.  The paper's scheme is stated in full, so that it stays the
# paper's whatever the tutorial's defaults are; a new default is one more
# entry here, e.g. ("default", "the tutorial's settings", {}).
SCHEMES = [
    ("default", "the default: stressInterpolation conservative (filter "
     "response 0.9, 0.1 where the parcels stream), dragVoidFraction upwind, "
     "damping none", {"damping": {"type": "none"}}),
    ("paper", "the paper's scheme: stressInterpolation face, damping none",
     {"stressInterpolation": "face", "damping": {"type": "none"}}),
    ("linear", "stressInterpolation linear, damping none",
     {"stressInterpolation": "linear", "damping": {"type": "none"}}),
    ("linearRelaxation", "stressInterpolation linear, damping relaxation "
     "(timeScale nonEquilibrium, e 0.9)",
     {"stressInterpolation": "linear",
      "damping": {"type": "relaxation",
                  "timeScale": {"type": "nonEquilibrium", "e": 0.9}}}),
    ("filtered", "stressInterpolation filtered (filterResponse 0.1, "
     "selfForceCap 0.9), damping none",
     {"stressInterpolation": "filtered", "damping": {"type": "none"}}),
    ("conservative", "stressInterpolation conservative with one filter "
     "response 0.1 and denseAbove 0.05, dragVoidFraction interpolated, "
     "damping none",
     {"stressInterpolation": "conservative", "dragVoidFraction": "interpolated",
      "conservativeCoeffs": {"filterResponse": 0.1, "streamingResponse": 0.1,
                             "denseAbove": 0.05},
      "damping": {"type": "none"}}),
]
#: couplings run by the fine and bed sweeps (--schemes; None: all)
RUN_SCHEMES = None
SCHEME_TEXT = {k: t for k, t, _ in SCHEMES}
# smooth slab: the bound on std theta over 0.62-0.85 m at 1 s
SMOOTH = 0.02


def clean(case):
    """Remove the written times and postProcessing/ of a run."""
    for d in foamio.times(case) + ["postProcessing"]:
        shutil.rmtree(os.path.join(case, d), ignore_errors=True)


def exact_time(case, t):
    d = foamio.time_dir(case, t)
    if abs(float(d) - t) > 1e-6:
        raise ValueError("no time directory at %g s (nearest %s)" % (t, d))
    return d


def set_or_add(path, entries):
    """Set the entries of a dictionary that are there, add the others."""
    known = caselib.keywords(path)
    old = dict((k, v) for k, v in entries.items() if k in known)
    new = dict((k, v) for k, v in entries.items() if k not in known)
    if old:
        caselib.set_entries(path, old)
    if new:
        caselib.add_entries(path, new)


# ---------------------------------------------------------------------------
# Problems: make a case, measure it
# ---------------------------------------------------------------------------
class Slug:
    key, title, tutorial = "dispersedSlug", "7 dispersed slug", "dispersedSlug"
    cells0, dt0, ppc0 = 25, 2e-3, 16          # the paper's: 200 parcels
    speed = V_T
    primary = ("fall velocity error", "relative")
    secondary = ("profile L1 error at 4 s", "relative")
    ref = driftflux.slug_fall_speed()
    THETA0 = 5.22e-4

    def travel(self, t):
        """Distance fallen by t from rest: v (t - (1 - exp(-D t))/D), with the
        drag function D [6] in the slug (the start-up lag v/D is 1.1 mm)."""
        d = driftflux.drag_function(driftflux.R_SMALL_5_9, 1 - self.THETA0,
                                    self.ref, driftflux.PROBLEMS_5_9)
        return self.ref*(t - (1 - math.exp(-d*t))/d)

    def exact_profile(self, x, t, sub=40):
        """Cell averages of the drift-flux slug profile at t (top edge a shock,
        bottom edge the rarefaction fan, 1.2 mm wide at 4 s;
        driftflux.sedimentation_profile with theta0 5.22e-4), shifted up by
        the start-up lag v/D."""
        dx = x[1] - x[0]
        lag = self.ref*t - self.travel(t)
        xs = (x[:, None] + dx*((np.arange(sub) + 0.5)/sub - 0.5)[None, :]).ravel()
        th = driftflux.sedimentation_profile(xs - lag, t, theta0=self.THETA0)
        return th.reshape(len(x), sub).mean(axis=1)

    def make(self, cells, ppc, dt, name):
        case = caselib.copy_case(self.tutorial, os.path.join("convergence", name))
        caselib.set_entries(os.path.join(case, "system", "blockMeshDict"),
                            {"nCells": cells})
        caselib.set_entries(os.path.join(case, "constant", "cloudProperties"),
                            {"injection/slug/nParcels": self.nparcels(cells, ppc)})
        caselib.set_entries(os.path.join(case, "system", "controlDict"),
                            {"deltaT": "%.12g" % dt, "writeInterval": 2,
                             "writeControl": "runTime"})
        return case

    def nparcels(self, cells, ppc):
        return max(1, int(round(ppc*cells*0.5)))

    def measure(self, case):
        h = {}
        for t in (2, 4):
            d = os.path.join(case, exact_time(case, t), "lagrangian", "particles",
                             "axialPosition")
            h[t] = foamio.read_field(d).mean()
        v = (h[2] - h[4])/2
        x, a = foamio.profile(case, 4)
        exact = self.exact_profile(x, 4)
        return dict(value=v, primary=v/self.ref - 1,
                    secondary=float(np.abs(a - exact).sum()/exact.sum()))


class Granular:
    key, title, tutorial = "granularSedimentation", "8 granular sedimentation", "granularSedimentation"
    cells0, dt0, ppc0 = 50, 1e-3, 20          # the paper's: 500 parcels
    speed = V_T
    primary = ("top edge A at 2 s, position error [m]", "absolute")
    secondary = ("lower profile L1 error at 2 s [m]", "absolute")
    fr = driftflux.sedimentation_fronts(2.0)
    ref = fr.x_a

    def nparcels(self, cells, ppc):
        return max(1, int(round(ppc*cells*0.5)))

    def make(self, cells, ppc, dt, name):
        case = caselib.copy_case(self.tutorial, os.path.join("convergence", name))
        caselib.set_entries(os.path.join(case, "system", "blockMeshDict"),
                            {"nCells": cells})
        n = self.nparcels(cells, ppc)
        caselib.set_entries(os.path.join(case, "constant", "cloudProperties"),
                            {"injection/slug/nParcels": n,
                             "injection/slug/nParticle": "%.12g" % (47746*500/n)})
        caselib.set_entries(os.path.join(case, "system", "controlDict"),
                            {"deltaT": "%.12g" % dt, "endTime": 2,
                             "writeInterval": 2, "writeControl": "runTime"})
        return case

    def measure(self, case):
        exact_time(case, 2)
        x, a = foamio.profile(case, 2)
        xa = foamio.level_from_top(x, a, 0.1)
        dx = x[1] - x[0]
        fan = x < self.fr.x_b
        ref = driftflux.sedimentation_profile(x, 2.0)
        l1 = float(np.abs(a[fan] - ref[fan]).sum()*dx)
        # the slab between B (0.512) and A (0.929) is uniform (theta0) in [54]
        slab = (x > 0.62) & (x < 0.85)
        return dict(value=xa, primary=None if xa is None else xa - self.ref,
                    secondary=l1, slabStd=float(a[slab].std()))

    # -- fine grids (sweeps "fine", to 5 s, and "bed", to 60 s) -------------
    # 10 parcels per cell of the column (ppc 20 in the slab), dt scaled with
    # dx (constant parcel Courant number), for each coupling of SCHEMES.
    FINE = ("fine", "bed", "fineppc")
    FINE_END = {"fine": 5, "bed": 60, "fineppc": 5}
    FINE_WRITE = {"fine": 1, "bed": 20, "fineppc": 1}

    def make_fine(self, sweep, cells, ppc, dt, name, scheme):
        case = self.make(cells, ppc, dt, name)
        caselib.set_entries(os.path.join(case, "system", "controlDict"),
                            {"endTime": self.FINE_END[sweep],
                             "writeInterval": self.FINE_WRITE[sweep]})
        set_or_add(os.path.join(case, "constant", "cloudProperties"),
                   dict((k, e) for k, _, e in SCHEMES)[scheme])
        return case

    def measure_fine(self, sweep, case):
        """fine: std theta over the uniform part of the slab (0.62-0.85 m,
        theta0 in [54]) at 1 s; at 2 and 5 s the points of
        validation/granularSedimentation.py against the drift flux: A (the
        theta0/2 level from the top) against [53], B and C by the theta =
        0.75 theta0 and 0.1 theta0 levels of the fan against the same
        levels of [54]; the L1 error of the lower profile at 2 s.
        bed: at 60 s, the fastest parcel, the parcels at 1e-4 m/s or more,
        and the static bed as validation/stability.py measures it (wall
        theta and the theta = 0.35 level against the hat-sampled stress
        balance)."""
        import granularSedimentation as gs
        import stability
        out = {}
        if sweep == "bed":
            exact_time(case, 60)
            p = foamio.parcels(case, 60)
            v = np.abs(p["U"][:, 1])
            out.update(vmax=float(v.max()), moving=int(np.sum(v >= 1e-4)))
            bed = stability.static_bed(case, {"stress": {"Ps": 5,
                                                          "alphaPacked": 0.7}})
            for c in bed:
                key = {"bedWall": "wall", "level0.35": "level"}[c["label"]]
                out[key] = c["ours"]
                out[key + "Ref"] = c["ref"]
            out["wallError"] = (None if out.get("wall") is None
                                else out["wall"]/out["wallRef"] - 1)
            out["levelError"] = (None if out.get("level") is None
                                 else out["level"] - out["levelRef"])
            return out
        # a run that stopped is measured at the times it wrote
        written = [t for t in (1, 2, 5)
                   if any(abs(float(d) - t) < 1e-6 for d in foamio.times(case))]
        if 1 not in written:
            raise ValueError("no time directory at 1 s")
        x, a = foamio.profile(case, 1.0)
        slab = (x > 0.62) & (x < 0.85)
        out["slabStd"] = float(a[slab].std())
        for t in (2, 5):
            if t not in written:
                continue
            fr = driftflux.sedimentation_fronts(t)
            x, a = foamio.profile(case, float(t))
            # the uniform part of the slab at t, 0.03 m inside B and A
            slab = (x > fr.x_b + 0.03) & (x < fr.x_a - 0.03)
            out["slabStd%d" % t] = float(a[slab].std())
            xa = foamio.level_from_top(x, a, 0.1)
            out["A%d" % t] = None if xa is None else xa - fr.x_a
            for pt, frac in (("B", 0.75), ("C", 0.1)):
                got = None if xa is None else fan_level(x, a, frac*0.2,
                                                        xa - 0.05)
                ref = gs.analytic_level(t, frac*0.2)
                out["%s%d" % (pt, t)] = None if got is None else got - ref
            # C again on the profile's 1 cm means: at theta 0.02 a fine
            # grid's cell holds a few parcels, and the lowest rise through
            # the level in single cells follows their sampling noise
            got = None if xa is None else fan_level(
                x, window_mean(x, a, C_WINDOW), 0.02, xa - 0.05)
            out["C%dw" % t] = (None if got is None
                               else got - gs.analytic_level(t, 0.02))
            if t == 2:
                fan = x < fr.x_b
                ref = driftflux.sedimentation_profile(x, 2.0)
                out["L1"] = float(np.abs(a[fan] - ref[fan]).sum()*(x[1] - x[0]))
        return out


class Sound:
    key, title, tutorial = "soundWave", "5 sound wave", "soundWave"
    cells0, dt0, ppc0 = 40, 3e-3, 12.5        # the paper's: 500 parcels
    primary = ("sound speed 2L/T error (vs continuous c_m)", "relative")
    secondary = ("damping per period (vs continuous: 1)", "relative")

    def __init__(self):
        import soundWave
        self.mod = soundWave
        self.ref = soundWave.C_M
        self.speed = soundWave.C_M

    def nparcels(self, cells, ppc):
        return max(1, int(round(ppc*cells)))

    def make(self, cells, ppc, dt, name):
        case = self.mod.make_case(cells, dt, root=SCRATCH, name=name)
        n = self.nparcels(cells, ppc)
        caselib.set_entries(os.path.join(case, "constant", "cloudProperties"),
                            {"injection/mixture/nParcels": n,
                             "injection/mixture/nParticle": "%.12g" % (95500*500/n)})
        # only the probes are measured: write fields at the end only
        cd = os.path.join(case, "system", "controlDict")
        caselib.set_entries(cd, {"writeInterval": caselib.get_entry(cd, "endTime")})
        return case

    def measure(self, case):
        m = self.mod.measure(case)
        return dict(value=m["speed"], primary=m["speed"]/self.ref - 1,
                    secondary=m["damping"] - 1)


class Stress:
    key, title, tutorial = "stressWave", "6 stress wave", "stressWave"
    cells0, dt0, ppc0 = 40, 2e-3, 5           # the paper's: 200 parcels
    primary = ("stress wave speed error", "relative")
    secondary = None

    def __init__(self):
        import stressWave
        self.mod = stressWave
        self.ref = stressWave.C_C
        self.speed = stressWave.C_C

    def factor(self, cells, ppc):
        return max(1, int(round(ppc*cells/200.0)))

    def nparcels(self, cells, ppc):
        return 200*self.factor(cells, ppc)

    def make(self, cells, ppc, dt, name):
        return self.mod.make_case(cells, dt, "gas", self.factor(cells, ppc),
                                  root=SCRATCH, name=name)

    def measure(self, case):
        m = self.mod.measure(case)
        return dict(value=m["speed"], primary=m["speed"]/self.ref - 1,
                    secondary=None)


# ---------------------------------------------------------------------------
# Sweeps
# ---------------------------------------------------------------------------
# fine grids of problem 8 (10 parcels per cell of the column), to 5 s; the
# static bed at 60 s on the coarser ones
FINE_CELLS = [50, 100, 200, 400, 800, 1600, 3200]
FINE_CELLS_QUICK = [50, 100]
FINE_PPC_CELLS = [800, 1600, 3200]
FINE_PPC_FACTOR = 4
BED_CELLS = [50, 100, 200]     # 400: about 5 min with damping


def sweeps(p, quick, fine_max=FINE_CELLS[-1]):
    """List of (sweep, cells, ppc, dt, scheme) for problem p; scheme None:
    the tutorial's settings, else a name in SCHEMES."""
    c0, d0, n0 = p.cells0, p.dt0, p.ppc0
    out = []
    if p.key == "dispersedSlug":
        cells = [25, 50, 100, 200] if quick else [25, 50, 100, 200, 400, 800]
        grid_ppc = [4, 16] if quick else [4, 16, 64]
        dts = ([2.5e-4, 1e-3, 2e-3, 1e-2, 5e-2, 0.2, 0.5, 1.0] if quick else
               [2.5e-4, 5e-4, 1e-3, 2e-3, 5e-3, 1e-2, 2e-2, 5e-2, 0.1, 0.2, 0.4, 0.5, 1.0])
        dt_cells = [25] if quick else [25, 200]
        ppcs = [2, 8, 16, 100, 1000] if quick else [2, 4, 8, 16, 32, 100, 300, 1000]
        dt_small = 2.5e-4
    elif p.key == "granularSedimentation":
        cells = [25, 50, 100, 200] if quick else [25, 50, 100, 200, 400, 800]
        grid_ppc = [5, 20] if quick else [5, 20, 80]
        dts = ([1.25e-4, 5e-4, 1e-3, 5e-3, 2e-2, 0.1, 0.4, 1.0] if quick else
               [1.25e-4, 2.5e-4, 5e-4, 1e-3, 2e-3, 5e-3, 1e-2, 2e-2, 5e-2, 0.1,
                0.2, 0.4, 1.0])
        dt_cells = [50] if quick else [50, 200]
        ppcs = [2, 10, 20, 100, 1000] if quick else [2, 5, 10, 20, 50, 100, 200, 500, 1000]
        dt_small = 2.5e-4
    elif p.key == "soundWave":
        cells = [20, 40, 80, 160] if quick else [20, 40, 80, 160, 320]
        grid_ppc = [n0]
        dts = ([1.875e-4, 7.5e-4, 3e-3, 6e-3] if quick else
               [1.875e-4, 3.75e-4, 7.5e-4, 1.5e-3, 3e-3, 6e-3])
        dt_cells = [40]
        ppcs = [2, 12.5, 50] if quick else [2, 5, 12.5, 50, 200]
        dt_small = 1.875e-4
    else:  # stressWave
        cells = [40, 80, 160] if quick else [40, 80, 160, 320, 640]
        grid_ppc = [n0]
        dts = ([5e-4, 2e-3, 2e-2, 0.1] if quick else
               [5e-4, 1e-3, 2e-3, 5e-3, 1e-2, 2e-2, 5e-2, 0.1, 0.2])
        dt_cells = [80]
        ppcs = [5, 20] if quick else [5, 10, 20, 40, 80]
        dt_small = 5e-4
    for c in cells:
        for n in grid_ppc:
            out.append(("grid", c, n, d0))
    for c in cells:
        out.append(("dx", c, n0, dt_small))
    if not quick:
        for c in cells:
            out.append(("diag", c, n0, d0*c0/c))
    for c in dt_cells:
        for d in dts:
            out.append(("dt", c, n0, d))
    for n in ppcs:
        out.append(("ppc", c0, n, d0))
    out = [o + (None,) for o in out]
    if p.key == "granularSedimentation":
        # fine grids: dt d0 c0/cells keeps the parcel Courant number
        fine = FINE_CELLS_QUICK if quick else [c for c in FINE_CELLS
                                               if c <= fine_max]
        bed = [] if quick else [c for c in BED_CELLS if c <= fine_max]
        for sweep, cs in (("fine", fine), ("bed", bed)):
            for c in cs:
                for k, _, _ in SCHEMES:
                    if RUN_SCHEMES is None or k in RUN_SCHEMES:
                        out.append((sweep, c, n0, d0*c0/c, k))
        # the finest grids again with FINE_PPC_FACTOR times the parcels,
        # the default coupling: the tail's levels with more parcels a cell
        if not quick:
            for c in FINE_PPC_CELLS:
                if c <= fine_max:
                    out.append(("fineppc", c, FINE_PPC_FACTOR*n0, d0*c0/c,
                                "default"))
    return out


def stopped(row, case):
    """A fine-grid run that stopped with FOAM FATAL is measured at the
    times it wrote: row["stopped"] the time and the message's first line."""
    try:
        with open(os.path.join(case, "log.mppicDenseFoam")) as f:
            log = f.read()
    except OSError:
        return
    i = log.find("FOAM FATAL")
    if i < 0:
        return
    msg = " ".join(log[i:].splitlines()[1:2]).strip()
    t, clock = None, None
    for line in log[:i].splitlines():
        if line.startswith("Time = "):
            t = line[7:].strip()
        elif line.startswith("ExecutionTime = "):
            clock = float(line.split()[2])
    row["stopped"] = "stops (FOAM FATAL) at %s s: %s" % (t, msg[:200])
    row.pop("failed", None)
    if clock is not None:       # the solver's CPU time to the stop
        row.setdefault("wallTime", clock)
        row.setdefault("cpuTime", clock)


def fan_level(x, a, level, below):
    """The theta = level position on the rarefaction fan: the lowest rise
    through level among the cells under 'below' (a point under A) above
    the pile at the wall, linear between cell centres.  At 2 s no parcel
    has reached the wall and this is validation/granularSedimentation's
    fan_level; at 5 s the foot C has reached it and the first parcels pile
    up there: the cells from the wall up at or above level are the pile,
    not the fan."""
    m = x <= below
    xs, v = x[m], a[m]
    below_level = np.nonzero(v < level)[0]
    if below_level.size == 0:
        return None
    up = np.nonzero(v[below_level[0]:] >= level)[0]
    if up.size == 0:
        return None
    i = below_level[0] + up[0]
    return float(xs[i - 1] + (xs[i] - xs[i - 1])*(level - v[i - 1])/(v[i] - v[i - 1]))


#: width [m] of the profile means on which C is measured again (C 2 s w, C 5 s w)
C_WINDOW = 0.01


def window_mean(x, v, width):
    """The mean of v over a window of the given width centred on each cell
    of a uniform grid x (cells that the window covers in part count by the
    part; at the ends the window is cut to the column): a box filter of
    that physical width whatever the cell size, without a shift."""
    dx = x[1] - x[0]
    half = 0.5*width
    n = int(math.ceil(half/dx - 0.5))
    offs = np.arange(-n, n + 1)
    w = np.clip(np.minimum(offs*dx + 0.5*dx, half)
                - np.maximum(offs*dx - 0.5*dx, -half), 0, None)
    num = np.convolve(v, w[::-1], mode="same")
    den = np.convolve(np.ones_like(v), w[::-1], mode="same")
    return num/den


def smooth(r):
    """A fine-grid run whose slab is smooth at 1, 2 and 5 s (std theta at
    most SMOOTH) and that ran to 5 s: its errors are fitted."""
    return "stopped" not in r and all(
        r.get(k) is None or r[k] <= SMOOTH for k in ("slabStd", "slabStd2", "slabStd5"))


def run_name(p, sweep, cells, ppc, dt, scheme):
    name = "%s/c%d_ppc%g_dt%g" % (p.key, cells, ppc, dt)
    return name if scheme is None else "%s_%s_%s" % (name, sweep, scheme)


def courant(p, cells, dt):
    return p.speed*dt*cells      # column length 1 m


def run_problem(p, quick, done, only=None, fine_max=FINE_CELLS[-1]):
    rows = []
    for sweep, cells, ppc, dt, scheme in sweeps(p, quick, fine_max):
        if only and sweep not in only:
            continue
        name = run_name(p, sweep, cells, ppc, dt, scheme)
        row = dict(problem=p.title, key=p.key, sweep=sweep, cells=cells, ppc=ppc,
                   parcels=p.nparcels(cells, ppc), dt=dt,
                   courant=courant(p, cells, dt))
        if scheme is not None:
            row["scheme"] = scheme
        if name in done:                 # the same run in another sweep
            row = dict(done[name], sweep=sweep)
            rows.append(row)
            continue
        fine = scheme is not None
        try:
            if fine:
                case = p.make_fine(sweep, cells, ppc, dt, name, scheme)
            else:
                case = p.make(cells, ppc, dt, name)
            timed(case, "blockMesh")
            wall, cpu = timed(case, "mppicDenseFoam")
            if wall < 2.0:              # short runs: the faster of two
                clean(case)             # (the cases start from latestTime)
                w2, c2 = timed(case, "mppicDenseFoam")
                wall, cpu = min(wall, w2), min(cpu, c2)
            row.update(wallTime=wall, cpuTime=cpu)
        except Exception as e:          # a failed run is a result too
            row["failed"] = str(e).splitlines()[0][:200]
            if fine:
                stopped(row, case)
        if "failed" not in row:
            try:
                row.update(p.measure_fine(sweep, case) if fine
                           else p.measure(case))
            except Exception as e:
                row["failed"] = "measurement: %s" % str(e).splitlines()[0][:160]
        done[name] = row
        rows.append(row)
        print("  %-5s %4d cells %6g ppc dt %-8g C %-8.3g %s%s" % (
            sweep, cells, ppc, dt, row["courant"],
            row.get("failed") or "E %s, wall %.2f s" % (
                fmt(row.get("A2" if fine else "primary")), row["wallTime"]),
            "" if not fine else " (%s; std %s, vmax %s)" % (
                scheme, fmt(row.get("slabStd"), "%.4f"),
                fmt(row.get("vmax"), "%.2e"))), flush=True)
    return rows


# ---------------------------------------------------------------------------
# Analysis
# ---------------------------------------------------------------------------
def fmt(v, f="%.3e"):
    return "-" if v is None else f % v


def ok(r, key="primary"):
    return "failed" not in r and r.get(key) is not None


def fit_ok(r, key):
    """Runs used in the order fits: not those with a rippled slab."""
    return ok(r, key) and r.get("slabStd", 0) <= 0.005


def fit_order(xs, es):
    xs, es = np.asarray(xs, float), np.abs(np.asarray(es, float))
    m = es > 0
    if m.sum() < 2:
        return None
    return float(np.polyfit(np.log(xs[m]), np.log(es[m]), 1)[0])


def orders(p, rows, key):
    out = {}
    dx = sorted((r for r in rows if r["sweep"] == "dx" and fit_ok(r, key)),
                key=lambda r: r["cells"])
    if len(dx) >= 2:
        out["dx"] = dict(order=fit_order([1.0/r["cells"] for r in dx],
                                         [r[key] for r in dx]),
                         cells=[r["cells"] for r in dx],
                         how="log|E| vs log dx, dt %g" % dx[0]["dt"])
        # differenced against the finest grid (removes a dx-independent part)
        if len(dx) >= 3:
            fine = dx[-1][key]
            out["dx"]["orderDifferenced"] = fit_order(
                [1.0/r["cells"] for r in dx[:-1]], [r[key] - fine for r in dx[:-1]])
    diag = sorted((r for r in rows if r["sweep"] == "diag" and fit_ok(r, key)),
                  key=lambda r: r["cells"])
    if len(diag) >= 2:
        out["diag"] = dict(order=fit_order([1.0/r["cells"] for r in diag],
                                           [r[key] for r in diag]),
                           how="log|E| vs log dx, dt ~ dx")
    dts = {}
    for r in rows:
        if r["sweep"] == "dt" and fit_ok(r, key):
            dts.setdefault(r["cells"], []).append(r)
    for c, rs in dts.items():
        rs.sort(key=lambda r: r["dt"])
        base = rs[0]
        # fit range: up to Courant 1 or the paper's dt, whichever is larger
        dtmax = max(p.dt0, 1.0/(p.speed*c))
        fit = [r for r in rs[1:] if r["dt"] <= dtmax*(1 + 1e-9)]
        if len(fit) >= 2:
            out["dt, %d cells" % c] = dict(
                order=fit_order([r["dt"] for r in fit],
                                [r[key] - base[key] for r in fit]),
                how="log|E(dt) - E(%g)| vs log dt, dt %g..%g (Courant %.3g..%.3g)" % (
                    base["dt"], fit[0]["dt"], fit[-1]["dt"], fit[0]["courant"],
                    fit[-1]["courant"]),
                orderRaw=fit_order([r["dt"] for r in fit], [r[key] for r in fit]))
    pp = sorted((r for r in rows if r["sweep"] == "ppc" and fit_ok(r, key)),
                key=lambda r: r["ppc"])
    if len(pp) >= 3:
        best = pp[-1][key]
        spread = max(abs(r[key] - best) for r in pp)
        if spread <= 0.01*abs(best):
            out["ppc"] = dict(order=None, how="no dependence on ppc: E within "
                              "%.1e of E(ppc %g)" % (spread, pp[-1]["ppc"]))
        else:
            out["ppc"] = dict(order=fit_order([r["ppc"] for r in pp[:-1]],
                                              [r[key] - best for r in pp[:-1]]),
                              how="log|E(ppc) - E(ppc %g)| vs log ppc" % pp[-1]["ppc"])
    return out


def pareto(rows, key):
    pts = [r for r in rows if fit_ok(r, key)]   # rippled runs left out
    uniq = {}
    for r in pts:
        uniq[(r["cells"], r["ppc"], r["dt"])] = r
    pts = sorted(uniq.values(), key=lambda r: (r["wallTime"], abs(r[key])))
    front, best = [], math.inf
    for r in pts:
        if abs(r[key]) < best:
            front.append(r)
            best = abs(r[key])
    return front


# ---------------------------------------------------------------------------
# Fine grids of problem 8 (sweeps "fine" and "bed")
# ---------------------------------------------------------------------------
FINE_ERRORS = [("A2", "A 2 s"), ("A5", "A 5 s"), ("B2", "B 2 s"), ("B5", "B 5 s"),
               ("C2", "C 2 s"), ("C5", "C 5 s"), ("C2w", "C 2 s (1 cm)"),
               ("C5w", "C 5 s (1 cm)"), ("L1", "L1 2 s")]


def fine_rows(rows, sweep, scheme):
    return sorted((r for r in rows if r.get("scheme") == scheme
                   and r["sweep"] == sweep and "failed" not in r),
                  key=lambda r: r["cells"])


def fine_orders(rows):
    """Per scheme and error: the observed order over the smooth runs (std
    theta at most SMOOTH), the least-squares slope of log|E| against log dx,
    the same of log|E - E(finest)|, and the order of each successive pair
    log2(|E(N/2)|/|E(N)|)."""
    out = {}
    for k, _, _ in SCHEMES:
        rs = [r for r in fine_rows(rows, "fine", k) if smooth(r)]
        o = {}
        for q, _ in FINE_ERRORS:
            qs = [r for r in rs if r.get(q) is not None]
            if len(qs) < 2:
                continue
            h = [1.0/r["cells"] for r in qs]
            e = [r[q] for r in qs]
            pairs = [math.log2(abs(e[i])/abs(e[i + 1]))
                     if e[i] and e[i + 1] else None for i in range(len(e) - 1)]
            o[q] = dict(order=fit_order(h, e), cells=[r["cells"] for r in qs],
                        pairs=pairs,
                        differenced=fit_order(h[:-1], [v - e[-1] for v in e[:-1]])
                        if len(qs) >= 3 else None)
        out[k] = o
    return out


def plot_fine(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 4, figsize=(19, 4.6))
    marks = dict(A2="o", A5="s", B2="^", B5="v", C2="<", C5=">", L1="D")
    for i, (k, _, _) in enumerate(SCHEMES):
        rs = fine_rows(rows, "fine", k)
        if not rs:
            continue
        col = "C%d" % i
        n = [r["cells"] for r in rs]
        axes[0].loglog(n, [r["slabStd"] for r in rs], "o-", color=col, label=k)
        for q, mk in marks.items():
            if q == "L1":
                continue
            pts = [(r["cells"], r["wallTime"], abs(r[q])) for r in rs
                   if r.get(q) is not None]
            ax = axes[1] if q.startswith("A") else axes[2]
            ax.loglog([a for a, _, _ in pts], [max(c, 1e-7) for _, _, c in pts],
                      mk + "-", color=col, ms=5, mfc="none", lw=0.8,
                      label="%s %s" % (k, q))
        pts = [(r["wallTime"], abs(r["A2"])) for r in rs if r.get("A2") is not None]
        axes[3].loglog([a for a, _ in pts], [max(b, 1e-7) for _, b in pts], "o-",
                       color=col, label="%s A 2 s" % k)
        pts = [(r["wallTime"], r["L1"]) for r in rs if r.get("L1") is not None]
        axes[3].loglog([a for a, _ in pts], [b for _, b in pts], "D--", color=col,
                       mfc="none", label="%s L1 2 s" % k)
        for r in rs:
            axes[3].annotate("%d" % r["cells"], (r["wallTime"], max(abs(r["A2"] or 0), 1e-7)),
                             fontsize=6, xytext=(3, 3), textcoords="offset points")
    axes[0].axhline(SMOOTH, color="k", lw=0.8, ls=":", label="issue's bound %g" % SMOOTH)
    axes[0].set_ylabel("std theta, 0.62-0.85 m, 1 s")
    axes[1].set_ylabel("|A - A_ref| [m]")
    axes[2].set_ylabel("|level - level_ref| [m] (B: 0.15, C: 0.02)")
    axes[3].set_ylabel("|A(2 s) error| [m], L1 2 s [m]")
    for ax in axes[:3]:
        ax.set_xlabel("cells (10 parcels per cell, dt = 0.05/cells)")
    axes[3].set_xlabel("solver wall time [s] (labels: cells)")
    for ax in axes:
        ax.grid(True, which="both", lw=0.3)
        ax.legend(fontsize=6)
    fig.suptitle("8 granular sedimentation, fine grids: smoothness and error "
                 "against cells and wall time", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def markdown_fine(rows, fine_max):
    if not any("scheme" in r for r in rows):
        return []
    L = ["## 8 granular sedimentation: fine grids (sweeps fine and bed)", "",
         "Problem 8 at 10 parcels per cell of the column (ppc 20 in the slab, "
         "evenly spaced), dt = 1e-3*50/cells (parcel Courant number 0.005 at "
         "0.1 m/s), to 5 s (sweep fine) and to 60 s (sweep bed), for each "
         "coupling:", ""]
    L += ["- `%s`: %s" % (k, t) for k, t, _ in SCHEMES]
    L += ["", "std: standard deviation of theta over the uniform part of the "
          "slab, 0.62-0.85 m, at 1 s (the issue's bound %g), and at 2 and 5 s "
          "between B + 0.03 m and A - 0.03 m (0.54-0.90 m, 0.56-0.79 m). Errors [m] as "
          "validation/granularSedimentation.py measures them: A = theta0/2 "
          "level from the top against [53] (0.92921 m at 2 s, 0.82303 m at "
          "5 s); B and C = the theta = 0.15 and 0.02 levels of the fan against "
          "the same levels of [54] (0.48317/0.45791 m and 0.33538/0.08844 m "
          "at 2/5 s), each the lowest rise through its level below A - 0.05 m "
          "above the pile at the wall (at 5 s the foot has reached the wall, "
          "where the first parcels pile up); C (1 cm) = C on the profile's "
          "means over %g cm centred on each cell (a fine grid's cell at theta "
          "0.02 holds a few parcels: the level in single cells follows their "
          "sampling noise); L1 = lower-profile L1 error at 2 s (cells below B). "
          "Wall = the solver's run to 5 s." % (SMOOTH, 100*C_WINDOW), ""]
    L += ["Bold: std above %g (a rippled slab: the run is not fitted). A run "
          "that stops is measured at the times it wrote (- : not reached)." % SMOOTH, ""]
    L += ["| cells | dt [s] | scheme | std 1 s | std 2 s | std 5 s | "
          + " | ".join(label for _, label in FINE_ERRORS) + " | wall [s] |",
          "|---|---|---|---|---|---|" + "---|"*len(FINE_ERRORS) + "---|"]
    fine = sorted((r for r in rows if r.get("scheme") and r["sweep"] == "fine"),
                  key=lambda r: (r["cells"], [k for k, _, _ in SCHEMES].index(r["scheme"])))
    for r in fine:
        if "failed" in r:
            L.append("| %d | %.4g | %s | failed: %s |" % (
                r["cells"], r["dt"], r["scheme"], r["failed"])
                + " |"*(len(FINE_ERRORS) + 3))
            continue
        std = " | ".join("-" if r.get(k) is None else
                         ("**%.4f**" if r[k] > SMOOTH else "%.4f") % r[k]
                         for k in ("slabStd", "slabStd2", "slabStd5"))
        if "stopped" in r:
            std += " (%s)" % r["stopped"]
        L.append("| %d | %.4g | %s | %s | %s | %.1f |" % (
            r["cells"], r["dt"], r["scheme"], std,
            " | ".join(fmt(r.get(q), "%+.2e") for q, _ in FINE_ERRORS),
            r["wallTime"]))
    skipped = [c for c in FINE_CELLS if c > fine_max]
    if skipped and fine:
        L += ["", "Not run: %s cells (`--fine-max %d`; each run to 5 s would "
              "take more than 5 min: 3200 cells, 32000 parcels, 320,000 steps "
              "measured at 1.4 ms/step for `paper` and 5.3 ms/step with "
              "relaxation damping on this machine, i.e. about 7.5 and 28 min)."
              % (", ".join(map(str, skipped)), fine_max)]
    fo = fine_orders(rows)
    L += ["", "Observed orders in dx over the smooth runs (std <= %g at 1, 2 and 5 s, run to 5 s): "
          "least-squares slope of log|E| against log dx (cells used), in "
          "brackets the slope of log|E - E(finest)|, then the order of each "
          "successive pair log2|E(N/2)/E(N)|. A sign change of E inside the "
          "range makes the slope meaningless (see the table)." % SMOOTH, "",
          "| scheme | error | order | (differenced) | pairs | cells |",
          "|---|---|---|---|---|---|"]
    for k, _, _ in SCHEMES:
        for q, label in FINE_ERRORS:
            o = fo.get(k, {}).get(q)
            if not o:
                continue
            L.append("| %s | %s | %s | (%s) | %s | %s |" % (
                k, label, fmt(o["order"], "%.2f"), fmt(o["differenced"], "%.2f"),
                ", ".join(fmt(v, "%.2f") for v in o["pairs"]),
                "-".join(map(str, o["cells"]))))
    more = fine_rows(rows, "fineppc", "default")
    if more:
        L += ["", "The finest grids again with %d times the parcels (ppc %g in "
              "the slab; sweep fineppc, the default coupling): at 5 s C lies "
              "where a cell of the fine sweep holds about 2 parcels." % (
                  FINE_PPC_FACTOR, more[0]["ppc"]), "",
              "| cells | ppc | A 5 s | B 5 s | C 5 s | C 5 s (1 cm) | C 2 s "
              "(1 cm) | std 1 s | wall [s] |",
              "|---|---|---|---|---|---|---|---|---|"]
        for r in more:
            L.append("| %d | %g | %s | %.4f | %.1f |" % (
                r["cells"], r["ppc"], " | ".join(
                    fmt(r.get(q), "%+.2e") for q in ("A5", "B5", "C5", "C5w",
                                                    "C2w")),
                r["slabStd"], r["wallTime"]))
    bed = sorted((r for r in rows if r.get("scheme") and r["sweep"] == "bed"),
                 key=lambda r: (r["cells"], [k for k, _, _ in SCHEMES].index(r["scheme"])))
    if bed:
        L += ["", "Static bed at 60 s (sweep bed): fastest parcel and parcels "
              "at 1e-4 m/s or more (every parcel counted, no strays allowed), "
              "wall-cell theta against the hat-sampled stress balance (issue: "
              "0.5%), and the theta = 0.35 level against the same profile's "
              "(issue: 1 mm).", "",
              "| cells | scheme | max speed [m/s] | moving | wall theta (ref) | "
              "error | 0.35 level [m] (ref) | error [mm] | wall [s] |",
              "|---|---|---|---|---|---|---|---|---|"]
        for r in bed:
            if "failed" in r:
                L.append("| %d | %s | failed: %s | | | | | | |" % (
                    r["cells"], r["scheme"], r["failed"]))
                continue
            L.append("| %d | %s | %.2e | %d | %s (%s) | %s | %s (%s) | %s | %.1f |" % (
                r["cells"], r["scheme"], r["vmax"], r["moving"],
                fmt(r.get("wall"), "%.5f"), fmt(r.get("wallRef"), "%.5f"),
                fmt(None if r.get("wallError") is None else 100*r["wallError"], "%+.3f%%"),
                fmt(r.get("level"), "%.5f"), fmt(r.get("levelRef"), "%.5f"),
                fmt(None if r.get("levelError") is None else 1e3*r["levelError"], "%+.2f"),
                r["wallTime"]))
    L += ["", "![fine grids](convergence_granularSedimentation_fine.png)", ""]
    return L


def plot(p, rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    keys = [("primary", p.primary)] + ([("secondary", p.secondary)] if p.secondary else [])
    fig, axes = plt.subplots(1, len(keys), figsize=(6.2*len(keys), 4.6), squeeze=False)
    styles = {"grid": ("o", "C0"), "dx": ("s", "C1"), "diag": ("D", "C4"),
              "dt": ("^", "C2"), "ppc": ("v", "C3")}
    for ax, (key, (label, kind)) in zip(axes[0], keys):
        for sw, (mk, col) in styles.items():
            rs = [r for r in rows if r["sweep"] == sw and ok(r, key)]
            if not rs:
                continue
            big = [r for r in rs if r["courant"] > 1]
            ax.loglog([r["wallTime"] for r in rs], [max(abs(r[key]), 1e-12) for r in rs],
                      mk, color=col, ms=5, alpha=0.8, label=sw, mfc="none")
            if big:
                ax.loglog([r["wallTime"] for r in big],
                          [max(abs(r[key]), 1e-12) for r in big], mk, color=col,
                          ms=5, label="%s, Courant > 1" % sw)
        rip = [r for r in rows if ok(r, key) and not fit_ok(r, key)]
        if rip:
            ax.loglog([r["wallTime"] for r in rip], [abs(r[key]) for r in rip], "kx",
                      ms=7, label="rippled slab (not on the front)")
        fr = pareto(rows, key)
        ax.loglog([r["wallTime"] for r in fr], [abs(r[key]) for r in fr], "k-",
                  lw=1, drawstyle="steps-post", label="Pareto front")
        ax.loglog([r["wallTime"] for r in fr], [abs(r[key]) for r in fr], "ko",
                  ms=3)
        for r in fr:
            ax.annotate("%d/%g/%g" % (r["cells"], r["ppc"], r["dt"]),
                        (r["wallTime"], abs(r[key])), fontsize=6,
                        xytext=(3, 3), textcoords="offset points")
        paper = [r for r in rows if r["cells"] == p.cells0 and r["ppc"] == p.ppc0
                 and abs(r["dt"] - p.dt0) < 1e-12 and ok(r, key)]
        if paper:
            ax.loglog(paper[0]["wallTime"], abs(paper[0][key]), "r*", ms=12,
                      label="paper's case", zorder=5)
        from matplotlib.ticker import NullFormatter
        ax.xaxis.set_minor_formatter(NullFormatter())
        ax.set_xlabel("solver wall time [s]")
        ax.set_ylabel("|%s|%s" % (label, "" if kind == "absolute" else " (relative)"))
        ax.grid(True, which="both", lw=0.3)
        ax.legend(fontsize=7)
    fig.suptitle("%s: error against wall time (labels on the Pareto front: "
                 "cells/ppc/dt)" % p.title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def markdown(problems, allrows, fits, fronts, total, quick, solver, fine_max):
    L = ["# Convergence: error against wall time (mppicDenseFoam)", "",
         "Generated by `validation/convergence.py%s` in %.0f s (wall, %d runs, "
         "serial). ppc = parcels per cell of the initially occupied part "
         "(the 0.5 m slab for problems 7/8, the column for 5/6); Courant = "
         "speed dt/dx with the terminal velocity 0.1 m/s (7, 8), c_m (5), "
         "c_c (6). Wall time = the solver's run (start-up and output "
         "included). Sweeps: grid = cells x ppc at the paper's dt; dx = cells "
         "at a small dt; diag = cells and dt refined together; dt = time step "
         "at fixed cells and ppc; ppc = parcels per cell at the paper's cells "
         "and dt." % (" --quick" if quick else "", total, len(
             [r for r in allrows])),
         "",
         "Solver: a copy of the build taken at the start (commit %s%s, binary of "
         "%s)." % (solver.get("commit", "?")[:10],
                   ", with uncommitted changes in src/ or applications/"
                   if solver.get("sourceModified") else "",
                   solver.get("binaryTime", "?")),
         ""]
    other = {}
    for sw, so in sorted(solver.get("bySweep", {}).items()):
        if so.get("commit") != solver.get("commit"):
            other.setdefault((so.get("commit", "?")[:10], so.get("binaryTime", "?")),
                             []).append(sw)
    for (c, b), sws in sorted(other.items()):
        L[-1:-1] = ["Sweeps %s: kept from an earlier run (`--sweeps` re-runs some "
                    "sweeps only), commit %s, binary of %s." % (", ".join(sws), c, b), ""]
    L += ["## Observed orders of convergence (summary)", "",
          "dx: slope of log|E| against log dx over the dx sweep (small dt), in "
          "brackets the slope of log|E - E(finest)|; dt: slope of "
          "log|E(dt) - E(dt_min)| up to Courant 1 or the paper's dt; ppc: the "
          "same against parcels per cell, E - E(ppc_max). Sign changes of E "
          "inside a sweep make a slope meaningless: see the tables. Runs whose "
          "granular slab is rippled (uniform slab check below) are left out of "
          "the fits.", "",
          "| problem | error | order in dx | order in dt | ppc | paper's case: E, wall [s] |",
          "|---|---|---|---|---|---|"]
    for p in problems:
        rows = [r for r in allrows if r["key"] == p.key and "scheme" not in r]
        for key, q in (("primary", p.primary), ("secondary", p.secondary)):
            if not q:
                continue
            f = fits[p.key][key]
            dx = f.get("dx", {})
            dts = ", ".join("%s (%s)" % (fmt(v["order"], "%.2f"), k.split(", ")[1])
                            for k, v in f.items() if k.startswith("dt"))
            pp = f.get("ppc", {})
            paper = [r for r in rows if r["cells"] == p.cells0 and r["ppc"] == p.ppc0
                     and abs(r["dt"] - p.dt0) < 1e-12 and ok(r, key)]
            L.append("| %s | %s | %s (%s) | %s | %s | %s |" % (
                p.title, q[0], fmt(dx.get("order"), "%.2f"),
                fmt(dx.get("orderDifferenced"), "%.2f"), dts or "-",
                fmt(pp.get("order"), "%.2f") if pp.get("order") is not None else
                ("none" if pp else "-"),
                "%+.3e, %.2f" % (paper[0][key], paper[0]["wallTime"]) if paper else "-"))
    L.append("")
    for p in problems:
        rows = [r for r in allrows if r["key"] == p.key and "scheme" not in r]
        L += ["## %s" % p.title, "",
              "Reference: %s = %.6g%s. Primary error: %s; secondary: %s." % (
                  "fall velocity" if p.key == "dispersedSlug" else
                  "A(2 s)" if p.key == "granularSedimentation" else "speed",
                  p.ref, " m/s" if p.key != "granularSedimentation" else " m",
                  p.primary[0], p.secondary[0] if p.secondary else "-"),
              ""]
        for key in ("primary", "secondary"):
            if key == "secondary" and not p.secondary:
                continue
            f = fits[p.key][key]
            L.append("Observed orders, %s:" % (p.primary if key == "primary" else p.secondary)[0])
            L.append("")
            for k, v in f.items():
                extra = ""
                if "orderDifferenced" in v:
                    extra = "; differenced against the finest grid %s" % fmt(v["orderDifferenced"], "%.2f")
                if "orderRaw" in v:
                    extra = "; raw log|E| slope %s" % fmt(v["orderRaw"], "%.2f")
                L.append("- %s: %s (%s%s)" % (k, fmt(v["order"], "%.2f"), v["how"], extra))
            fr = fronts[p.key][key]
            L.append("- Pareto front (wall s: cells/ppc/dt -> |E|; rippled runs left out): " + ", ".join(
                "%.2f: %d/%g/%g -> %.2e" % (r["wallTime"], r["cells"], r["ppc"], r["dt"],
                                            abs(r[key])) for r in fr))
            L.append("")
        L += ["| sweep | cells | ppc | parcels | dt [s] | Courant | value | %s | %s | wall [s] | CPU [s] |"
              % (p.primary[0], p.secondary[0] if p.secondary else "-"),
              "|---|---|---|---|---|---|---|---|---|---|---|"]
        for r in rows:
            if "failed" in r:
                L.append("| %s | %d | %g | %d | %g | %.3g | failed: %s | | | | |" % (
                    r["sweep"], r["cells"], r["ppc"], r["parcels"], r["dt"],
                    r["courant"], r["failed"]))
                continue
            L.append("| %s | %d | %g | %d | %g | %.3g | %s | %s | %s | %.3f | %.3f |" % (
                r["sweep"], r["cells"], r["ppc"], r["parcels"], r["dt"], r["courant"],
                fmt(r.get("value"), "%.6g"), fmt(r.get("primary"), "%+.3e"),
                fmt(r.get("secondary"), "%+.3e"), r["wallTime"], r["cpuTime"]))
        if p.key == "granularSedimentation":
            rip = [r for r in rows if r.get("slabStd", 0) > 0.005]
            L += ["", "Uniform slab check: the standard deviation of theta over "
                  "0.62-0.85 m at 2 s (theta0 = 0.2 there in [54]) exceeds 0.005 in: "
                  + (", ".join(sorted(set("%d cells/%g ppc/dt %g (%.3f)" % (
                      r["cells"], r["ppc"], r["dt"], r["slabStd"]) for r in rip)))
                     or "no run") + "."]
        L += ["", "![%s](convergence_%s.png)" % (p.title, p.key), ""]
        if p.key == "granularSedimentation":
            L += markdown_fine([r for r in allrows if r["key"] == p.key], fine_max)
    return "\n".join(L) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="reduced sweeps (~1.5 min)")
    ap.add_argument("--replot", action="store_true",
                    help="no runs: tables, fits and plots from results/convergence.json")
    ap.add_argument("--remeasure", action="store_true",
                    help="as --replot, measuring the run directories kept in "
                    "build/validation/convergence again")
    ap.add_argument("--problems", nargs="*", default=None,
                    help="subset: dispersedSlug granularSedimentation soundWave stressWave")
    ap.add_argument("--sweeps", nargs="*", default=None,
                    help="run only these sweeps (grid dx diag dt ppc fine bed); "
                    "the other rows are kept from results/convergence.json")
    ap.add_argument("--schemes", nargs="*", default=None,
                    help="with --sweeps fine bed: run only these couplings "
                    "of SCHEMES; the others' rows are kept")
    ap.add_argument("--fine-max", type=int, default=1600,
                    help="largest grid of the fine and bed sweeps (default "
                    "1600; 3200 takes about 40 min)")
    args = ap.parse_args()
    global RUN_SCHEMES
    RUN_SCHEMES = args.schemes
    t0 = time.time()
    os.makedirs(SCRATCH, exist_ok=True)
    os.makedirs(RESULTS, exist_ok=True)
    problems = [Slug(), Granular()]
    for cls in (Sound, Stress):
        if os.path.isdir(os.path.join(ROOT, "tutorials", cls.tutorial)):
            try:
                problems.append(cls())
            except Exception as e:      # helper module missing or broken
                print("skipping %s: %s" % (cls.tutorial, e))
    selected = [p.key for p in problems if not args.problems or p.key in args.problems]
    if not args.sweeps:
        problems = [p for p in problems if p.key in selected]
    allrows, fits, fronts = [], {}, {}
    solver = {}
    if not args.replot:
        snapshot.use()              # the same solver build for every run
        solver = snapshot.info()
    args.replot = args.replot or args.remeasure
    kept = []
    if args.replot or args.sweeps:
        with open(os.path.join(RESULTS, "convergence.json")) as f:
            old = json.load(f)
        t0 -= old["totalWallTime"]
    if args.sweeps and not args.replot:      # (with --remeasure: those sweeps only)
        # keep the other rows; each sweep notes the solver it ran with
        if (old["mode"] == "quick") != args.quick:
            sys.exit("--sweeps: results/convergence.json is a %s run" % old["mode"])
        kept = [r for r in old["runs"]
                if not (r["key"] in selected and r["sweep"] in args.sweeps
                        and (args.schemes is None
                             or r.get("scheme") in args.schemes))]
        prev = old.get("solver", {})
        by = prev.pop("bySweep", {})
        for r in kept:
            by.setdefault(r["sweep"], by.get(r["sweep"], prev))
        for sw in args.sweeps:
            by[sw] = dict(solver)
        solver = dict(solver, bySweep=by)
    if args.replot:
        args.quick = old["mode"] == "quick"
        solver = old.get("solver", {})
        problems = [p for p in problems if any(r["key"] == p.key for r in old["runs"])]
    for p in problems:
        print("== %s" % p.title, flush=True)
        if args.replot:
            rows = [r for r in old["runs"] if r["key"] == p.key]
            if args.remeasure:
                for r in rows:
                    if args.sweeps and r["sweep"] not in args.sweeps:
                        continue
                    if "failed" in r and not r["failed"].startswith("measurement"):
                        continue
                    r.pop("failed", None)
                    case = os.path.join(SCRATCH, run_name(
                        p, r["sweep"], r["cells"], r["ppc"], r["dt"], r.get("scheme")))
                    try:
                        r.update(p.measure_fine(r["sweep"], case) if "scheme" in r
                                 else p.measure(case))
                    except Exception as e:
                        r["failed"] = "measurement: %s" % str(e).splitlines()[0][:160]
        else:
            rows = [r for r in kept if r["key"] == p.key]
            if p.key in selected:
                rows += run_problem(p, args.quick, {}, args.sweeps, args.fine_max)
        allrows += rows
        base = [r for r in rows if "scheme" not in r]
        fits[p.key] = {k: orders(p, base, k) for k in ("primary", "secondary")}
        fronts[p.key] = {k: pareto(base, k) for k in ("primary", "secondary")}
        plot(p, base, os.path.join(RESULTS, "convergence_%s.png" % p.key))
        if any("scheme" in r for r in rows):
            plot_fine(rows, os.path.join(RESULTS, "convergence_%s_fine.png" % p.key))
    total = time.time() - t0
    snapshot.cleanup()
    text = markdown(problems, allrows, fits, fronts, total, args.quick, solver,
                    args.fine_max)
    with open(os.path.join(RESULTS, "convergence.md"), "w") as f:
        f.write(text)
    with open(os.path.join(RESULTS, "convergence.json"), "w") as f:
        json.dump(dict(mode="quick" if args.quick else "full", totalWallTime=total,
                       solver=solver, runs=allrows, orders=fits,
                       pareto={k: {kk: [(r["cells"], r["ppc"], r["dt"]) for r in vv]
                                   for kk, vv in v.items()} for k, v in fronts.items()}),
                  f, indent=1)
    print()
    print(text)


if __name__ == "__main__":
    try:
        main()
    finally:
        snapshot.cleanup()
