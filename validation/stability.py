#!/usr/bin/python3
"""Numerical stability of mppicDenseFoam on hard cases: large time steps,
long runs, extreme coefficients, uneven parcel sampling and the tertiary
mixture; a matrix of runs, each checked from the written files.

Every run is built here from scratch (dictionaries written by this script,
mesh by blockMesh), so the matrix does not depend on the tutorials' current
state; the base settings are those of the paper's problems 5, 7, 8, 9, 10
(doc/scheme.md section 8).  Runs go to build/validation/stability/<name>/.

Checked for every run, at every written time (the invariants):

- finite: no nan/inf anywhere in the written fields and parcel files;
- inside: every parcel's axialPosition in [0, L];
- bounded: 0 <= theta < alphaPacked (1 + packingTolerance), the solver's
  own stop (theta < 1 without a solids stress), for alpha.particles and
  every alpha.<species>;
- particles: the parcels' nParticle lists, sorted (the solver may reorder
  its parcels), identical at every time (particle number conserved
  exactly: parcels carry fixed N_p); through an outlet whose particles
  leave, inside + left = initial (uniform/particlesLeft), the parcels
  exactly and the particles to 1e-12;
- gas mass: sum(alphaRho.air V) constant to 1e-11 relative (the flux
  form conserves it to round-off each step, plus the 17-digit ascii
  rounding ~1e-16); with open ends stored = initial + in - out
  (uniform/gasMassBalance) to 1e-11 of the larger of initial and in;
  gasPositive: eps rho_G > 0 in every cell;

and, where the problem has one, the analytic answer within its tolerance
(each tolerance is explained where the check is defined).  The solver must
either hold (run to the end, invariants true) or stop with a FOAM FATAL
message (it checks each step for non-finite results and theta >= 1); a
crash without FOAM FATAL, or a run that ends with an invariant broken, is a
solver failure and is reported as FAIL.

Outcome column: "holds" (ran to endTime, invariants true), "stops (FATAL)"
(clean stop, the times written before it pass the invariants), "stops
(FATAL); FAIL before: ..." (a clean stop, but earlier written times broke an
invariant), "FAIL: ..." (crash without FOAM FATAL, nan written, parcel
outside, theta out of range, conservation lost).  "analytic" lists each
analytic check with ours vs reference (bold FAIL outside its tolerance).

The group "open ends" runs the bed of the fluidizationCurve tutorial on a
distributor (issue 13): inlet velocity 0 against the closed column, just
below and above U_mf, time steps up to the largest that hold, sudden
starts, and above the terminal velocity against an outlet whose particles
reflect or leave.

The group "round-off" runs D = 0 (the rows D0 and D0_damped) again at
five time steps that differ from 1e-3 in the tenth significant digit.

The group "damping" repeats the hard cases with collision damping
(damped_rows, one set per entry of DAMPED): the largest time steps that hold
without it, free fall onto the wall (D = 0), a single parcel, and the
polydisperse problems 9 and 10 (fronts against the drift flux, the beds
separated and at rest), beside the undamped rows of the same cases (group
"polydisperse" for the fronts of 9 and the rest of 10). The group
"filtered coupling" repeats them with stressInterpolation filtered
(doc/scheme.md 5.2.1), which also has rows among the coefficients (P_s 50
and 500, problem 8 to 60 s), the sampling (1600 cells) and the open ends
(0.9 U_mf, 2 v_t against a reflecting outlet). The group "conservative
coupling" and the rows "*_conservative" do the same for
stressInterpolation conservative with dragVoidFraction interpolated
(doc/scheme.md 5.2.2).

Writes validation/results/stability.md and stability.json and prints the
table.  Run:

    cd /work/main && . etc/bashrc && /usr/bin/python3 validation/stability.py [-j 2] [name-filter ...]
"""
import argparse
import concurrent.futures
import copy
import json
import math
import os
import re
import shutil
import subprocess
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
import dispersedSlug  # noqa: E402
import driftflux  # noqa: E402
import fluidization as fz  # noqa: E402
import fluidizationCurve  # noqa: E402
import foamio  # noqa: E402

SCRATCH = os.path.join(ROOT, "build", "validation", "stability")
RESULTS = os.path.join(HERE, "results")
FV_FILES = os.path.join(ROOT, "tutorials", "granularSedimentation", "system")

L = 1.0             # column length [m]; 1 m2 cross-section
RHO_S = 1000.0
MED = driftflux.PROBLEMS_5_9
V1MM = 4.0/3.0*math.pi*1e-9     # volume of a 1 mm radius particle [m3]


# ---------------------------------------------------------------------------
# Case specification
# ---------------------------------------------------------------------------
def base_spec(**kw):
    """Problem 8 (granular sedimentation) settings; keywords override."""
    s = {
        "name": None, "group": None, "what": "",
        "cells": 50, "rho": RHO_S, "g": 9.0,
        "species": {"particles": 1e-3},
        "drag": {"type": "ORourke", "ReynoldsTerm": "false"},
        "stress": {"type": "HarrisCrighton", "Ps": 5, "alphaPacked": 0.7},
        "injection": [{"species": "particles", "nParcels": 500,
                       "start": 0.5, "end": 1.0, "nParticle": 47746}],
        "gas": {"equationOfState": {"type": "adiabaticPerfectGas",
                                    "pRef": 1e5, "rhoRef": 1, "gamma": 1.4},
                "mu": 2e-2},
        "dt": 1e-3, "endTime": 60, "writeInterval": 1, "probe": None,
        "checks": [],
    }
    s.update(kw)
    return s


def sound_spec(**kw):
    """Problem 5: g 0, theta 0.2 uniform (500 x 95,500), D 1e20, no stress,
    u_G = u_p = 0.02 sin(pi x) (Function1 sine), 40 cells, dt 3e-3."""
    sine = {"amplitude": 0.02, "frequency": 0.5, "scale": 1, "level": 0}
    s = base_spec(
        cells=40, g=0.0, drag={"type": "constant", "D": 1e20},
        stress={"type": "none"},
        injection=[{"species": "particles", "nParcels": 500, "start": 0,
                    "end": 1, "nParticle": 95500, "velocity": "sine",
                    "velocityCoeffs": sine}],
        dt=3e-3, endTime=0.42, writeInterval=0.03)
    s["gas"] = dict(s["gas"], initialVelocity="sine",
                    initialVelocityCoeffs=sine)
    s["probe"] = 0.5*L/s["cells"]
    s.update(kw)
    if "cells" in kw and "probe" not in kw:
        s["probe"] = 0.5*L/s["cells"]
    return s


def slug_spec(**kw):
    """Problem 7: theta 5.22e-4 over 0.5-1 m (200 parcels), 25 cells, no
    stress, run 4 s."""
    s = base_spec(cells=25, stress={"type": "none"},
                  injection=[{"species": "particles", "nParcels": 200,
                              "start": 0.5, "end": 1.0, "alpha": 5.22e-4}],
                  dt=2e-3, endTime=4)
    s.update(kw)
    return s


def binary_spec(**kw):
    """Problem 9: radii 1 and 2 mm, theta 0.1 each over 0.5-1 m (250
    parcels of 47,760 and 5,970), 50 cells, dt 5e-4."""
    s = base_spec(species={"small": 1e-3, "large": 2e-3},
                  injection=[{"species": "small", "nParcels": 250,
                              "start": 0.5, "end": 1.0, "nParticle": 47760},
                             {"species": "large", "nParcels": 250,
                              "start": 0.5, "end": 1.0, "nParticle": 5970}],
                  dt=5e-4)
    s.update(kw)
    return s


def tertiary_spec(**kw):
    """Problem 10 case A: kerosene (rho 800, mu 1.9e-3, gamma 1.4 'gas' at
    101325 Pa), glass 2930, g 9.81, ORourke with the Re term, radii
    55/110/210 um, 300 parcels each over 0-1 m, 100 cells."""
    s = base_spec(
        cells=100, rho=2930.0, g=9.81,
        species={"small": 55e-6, "mid": 110e-6, "large": 210e-6},
        drag={"type": "ORourke", "ReynoldsTerm": "true"},
        injection=[{"species": sp, "nParcels": 300, "start": 0, "end": 1,
                    "nParticle": n}
                   for sp, n in (("small", 2.8698e8), ("mid", 5.3809e7),
                                 ("large", 8.5928e6))],
        gas={"equationOfState": {"type": "adiabaticPerfectGas",
                                 "pRef": 101325, "rhoRef": 800,
                                 "gamma": 1.4},
             "mu": 1.9e-3},
        dt=0.01, endTime=100, writeInterval=5)
    s.update(kw)
    return s


U_MF = 4.338e-4     # U_mf of bed_spec's bed in the solver (fluidizationCurve)
V_T = 0.0999        # Stokes terminal velocity of its particles [m/s]


def bed_spec(U=8.5e-4, particles="reflect", **kw):
    """The bed of tutorials/fluidizationCurve: problem 8's particles and
    gas, 0.1 m3/m2 at theta 0.6 over 0-1/6 m (2000 parcels) on a
    distributor (bottom: inlet at superficial velocity U, a Function1
    string or a number); top: outlet at p 1e5 whose particles reflect or
    leave; 120 s (the tutorial's time to its steady bed)."""
    s = base_spec(
        injection=[{"species": "particles", "nParcels": 2000, "start": 0,
                    "end": 0.166666666666666667, "alpha": 0.6}],
        ends={"bottom": {"type": "inlet", "superficialVelocity":
                         U if isinstance(U, str) else "constant %.17g" % U},
              "top": {"type": "outlet", "p": "constant 1e5",
                      "particles": particles}},
        endTime=120, writeInterval=30, U=U)
    s.update(kw)
    return s


# ---------------------------------------------------------------------------
# Writing the case
# ---------------------------------------------------------------------------
HEADER = """/*--------------------------------*- C++ -*----------------------------------*\\
  mppicDenseFoam stability matrix (validation/stability.py)
\\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      ascii;
    class       %s;
    location    "%s";
    object      %s;
}

"""


def fval(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return "%.17g" % v
    if isinstance(v, (list, tuple)):
        return "(" + " ".join(fval(x) for x in v) + ")"
    return str(v)


def fdict(d, indent=0):
    pad = " "*indent
    out = []
    for k, v in d.items():
        if isinstance(v, dict):
            out.append("%s%s\n%s{\n%s%s}\n" % (pad, k, pad,
                                               fdict(v, indent + 4), pad))
        else:
            out.append("%s%-16s %s;\n" % (pad, k, fval(v)))
    return "".join(out)


def write_foam(path, cls, body):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    loc = os.path.basename(os.path.dirname(path))
    with open(path, "w") as f:
        f.write(HEADER % (cls, loc, os.path.basename(path)) + body)


def make_case(spec, root=SCRATCH):
    """Write the case directory of spec under root and mesh it."""
    case = os.path.join(root, spec["name"])
    shutil.rmtree(case, ignore_errors=True)
    os.makedirs(os.path.join(case, "system"))
    for f in ("fvSchemes", "fvSolution"):
        shutil.copy(os.path.join(FV_FILES, f), os.path.join(case, "system"))
    n = spec["cells"]
    # closed column: one wall patch; open ends (spec "ends", the columnEnds
    # entry of gasProperties): a patch at each end
    ends = spec.get("ends")
    patches = ("    walls { type wall; faces ((0 1 5 4) (3 7 6 2)); }"
               if ends is None else
               "    bottom { type patch; faces ((0 1 5 4)); }\n"
               "    top { type patch; faces ((3 7 6 2)); }")
    write_foam(os.path.join(case, "system", "blockMeshDict"), "dictionary",
               """scale 1;
vertices ((0 0 0) (1 0 0) (1 1 0) (0 1 0) (0 0 1) (1 0 1) (1 1 1) (0 1 1));
blocks (hex (0 1 2 3 4 5 6 7) (1 %d 1) simpleGrading (1 %s 1));
boundary
(
%s
    sides { type empty; faces ((0 4 7 3) (1 2 6 5) (0 3 2 1) (4 5 6 7)); }
);
""" % (n, fval(spec.get("grading", 1)), patches))
    functions = ""
    if spec["probe"] is not None:
        functions = """functions
{
    probes
    {
        type            probes;
        libs            ("libsampling.so");
        writeControl    timeStep;
        writeInterval   1;
        fields          (p);
        probeLocations  ((0.5 %.17g 0.5));
    }
}
""" % spec["probe"]
    write_foam(os.path.join(case, "system", "controlDict"), "dictionary",
               fdict({"application": "mppicDenseFoam",
                      "startFrom": "latestTime", "startTime": 0,
                      "stopAt": "endTime", "endTime": spec["endTime"],
                      "deltaT": spec["dt"], "writeControl": "runTime",
                      "writeInterval": spec["writeInterval"],
                      "purgeWrite": 0, "writeFormat": "ascii",
                      "writePrecision": 17, "writeCompression": "off",
                      "timeFormat": "general", "timePrecision": 10,
                      "runTimeModifiable": "false"}) + functions)
    inj = {}
    for i, s in enumerate(spec["injection"]):
        inj["set%d" % i] = s
    # A row without a coupling of its own runs the solver's default
    # (stressInterpolation conservative, dragVoidFraction upwind); the
    # paper's scheme has rows of its own (PAPER)
    cloud = {"cloudName": "particles", "rho": spec["rho"],
             "species": {k: {"radius": r} for k, r in spec["species"].items()},
             "drag": spec["drag"], "solidsStress": spec["stress"],
             "injection": inj}
    cloud.update(spec.get("cloud", {}))
    write_foam(os.path.join(case, "constant", "cloudProperties"),
               "dictionary", fdict(cloud))
    gas = dict(spec["gas"])
    if ends is not None:
        gas["columnEnds"] = ends
    write_foam(os.path.join(case, "constant", "gasProperties"),
               "dictionary", fdict(gas))
    write_foam(os.path.join(case, "constant", "g"),
               "uniformDimensionedVectorField",
               "dimensions [0 1 -2 0 0 0 0];\nvalue (0 %s 0);\n"
               % fval(-float(spec["g"])))
    p = subprocess.run(["blockMesh", "-case", case], stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, universal_newlines=True)
    with open(os.path.join(case, "log.blockMesh"), "w") as f:
        f.write(p.stdout)
    if p.returncode:
        raise RuntimeError("blockMesh failed in " + case)
    return case


def run_solver(case, log="log.mppicDenseFoam", args=(), env=None):
    """Run mppicDenseFoam; (return code, wall time, log text)."""
    t0 = time.time()
    p = subprocess.run(["mppicDenseFoam", "-case", case] + list(args),
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True,
                       env=dict(os.environ, **(env or {})))
    wall = time.time() - t0
    with open(os.path.join(case, log), "w") as f:
        f.write(p.stdout)
    return p.returncode, wall, p.stdout


# ---------------------------------------------------------------------------
# Reading a run
# ---------------------------------------------------------------------------


def fatal_message(log):
    """First lines of a FOAM FATAL message in the log, or None."""
    i = log.find("FOAM FATAL")
    if i < 0:
        return None
    lines = [s.strip() for s in log[i:].splitlines()[1:8] if s.strip()]
    return " ".join(lines[:4])


def log_stats(log):
    """Largest Courant numbers, residual, steps from the solver log."""
    num = r"([-+0-9.eE]+|nan|inf|-nan|-inf)"
    co = re.findall(r"Courant Number parcels max: %s gas max: %s acoustic max: %s"
                    % (num, num, num), log)
    res = re.findall(r"Final residual = %s" % num, log)

    def fmax(v):
        v = [float(x) for x in v]
        return max(v) if v else None
    return {"steps": len(co),
            "CoParcel": fmax(c[0] for c in co),
            "CoGas": fmax(c[1] for c in co),
            "CoAcoustic": fmax(c[2] for c in co),
            "residual": fmax(res)}


def alpha_limit(spec):
    """theta's bound: 1 without a solids stress; with one alphaPacked
    (1 + packingTolerance), beyond which the solver stops (the step is not
    written)."""
    st = spec["stress"]
    tol = float(spec.get("cloud", {}).get("packingTolerance", 0.02))
    return float(st["alphaPacked"])*(1 + tol) if st["type"] != "none" \
        else 1.0


def invariants(case, spec, times=None):
    """The invariant checks at every written time; dict name -> (ok, text)."""
    ts = times if times is not None else foamio.times(case)
    limit = alpha_limit(spec)
    out = {}
    bad = []
    for t in ts:
        for root, _, files in os.walk(os.path.join(case, t)):
            for f in files:
                if not foamio.finite(os.path.join(root, f)):
                    bad.append(os.path.relpath(os.path.join(root, f), case))
    out["finite"] = (not bad, "non-finite in %s" % bad[:3] if bad else
                     "no nan/inf in %d times" % len(ts))
    # the other checks read the times that parse (nan/inf does not)
    badt = set(b.split(os.sep)[0] for b in bad)
    ts = [t for t in ts if t not in badt]

    V = foamio.cell_volumes(case)
    gas = spec["gas"]["equationOfState"]["type"] != "none"
    n0 = None
    outside = 0
    dn = 0
    xmin, xmax = math.inf, -math.inf
    thmin, thmax = math.inf, -math.inf
    m0, dm = None, 0.0
    amin = math.inf
    species = list(spec["species"]) if len(spec["species"]) > 1 else []
    open_ends = spec.get("ends") is not None
    dN, left = 0.0, None
    for t in ts:
        p = foamio.parcels(case, float(t))
        x = p.get("axialPosition", np.zeros(0))
        if x.size:
            xmin, xmax = min(xmin, x.min()), max(xmax, x.max())
        outside += int(np.sum(~((x >= 0) & (x <= L))))
        # the solver may reorder its parcels (kept sorted along the
        # column): compare the sorted lists, i.e. the multisets of N_p;
        # through an outlet whose particles leave: inside + left = initial,
        # the parcels exactly, the particles to the round-off of the sums
        n = np.sort(p.get("nParticle", np.zeros(0)))
        left = foamio.uniform_entries(case, float(t), "particlesLeft") \
            if open_ends else None
        if n0 is None:
            n0 = n.copy()
        if left is None:
            dn = max(dn, abs(n.size - n0.size) if n.size != n0.size
                     else int(np.sum(n != n0)))
        else:
            dn = max(dn, abs(n.size + int(left["parcels"]) - n0.size))
            dN = max(dN, abs(n.sum() + left["particles"] - n0.sum())
                     / n0.sum())
        for fld in ["alpha.particles"] + ["alpha." + s for s in species]:
            a = foamio.read_field(os.path.join(case, t, fld), V.size)
            thmin, thmax = min(thmin, a.min()), max(thmax, a.max())
        if gas:
            a = foamio.read_field(os.path.join(case, t, "alphaRho.air"),
                                  V.size)
            amin = min(amin, a.min())
            m = float(np.sum(a*V))
            if m0 is None:
                m0 = m
            if open_ends:
                # stored = initial + in - out (the balance the solver
                # writes), the stored mass summed here from the field
                b = foamio.uniform_entries(case, float(t), "gasMassBalance")
                dm = max(dm, abs(m - (b["initial"] + b["in"] - b["out"]))
                         / max(b["initial"], b["in"]))
            else:
                dm = max(dm, abs(m/m0 - 1))
    out["inside"] = (outside == 0, "parcels in [%.6g, %.6g] m, %d outside"
                     % (xmin, xmax, outside))
    # theta >= 0 up to round-off: the hat weights of a parcel within
    # rounding of a cell centre can be 1 + 1e-16 (theta -1e-18 is written)
    out["bounded"] = (thmin >= -1e-15 and thmax < limit,
                      "theta in [%.4g, %.6g], limit %g" % (thmin, thmax, limit))
    if left is None:
        out["particles"] = (dn == 0, "sorted nParticle lists identical at %d "
                            "times" % len(ts) if dn == 0
                            else "%d parcels changed" % dn)
    else:
        # 1e-12: the particles of up to 1e4 parcels summed in another order
        out["particles"] = (dn == 0 and dN < 1e-12,
                            "inside + left = initial at %d times: parcels "
                            "off by %d, particles by %.1e relative (%d left)"
                            % (len(ts), dn, dN, int(left["parcels"])))
    # 1e-11: gas continuity in flux form conserves the gas mass to
    # round-off each step (~1e-16; 1e-13 per step when it was solved to the
    # grid residual); 1e5 steps and 17-digit ascii writing stay below 1e-11.
    # Open ends: the same of stored - (initial + in - out), relative to the
    # larger of initial and in (the in and out sums are compensated)
    out["gasMass"] = (dm < 1e-11 if gas else True,
                      ("max |M - (M0 + in - out)|/max(M0, in) %.2e" if open_ends
                       else "max |M/M0 - 1| %.2e") % dm if gas else "no gas")
    out["gasPositive"] = (amin > 0 if gas else True,
                          "min eps rho_G %.4g kg/m3" % amin if gas
                          else "no gas")
    out["_stats"] = {"thetaMax": thmax, "thetaMin": thmin, "xmin": xmin,
                     "xmax": xmax, "gasMassDrift": dm, "times": len(ts)}
    return out


# ---------------------------------------------------------------------------
# Measurements and analytic checks
# ---------------------------------------------------------------------------
def has_time(case, t):
    return any(abs(float(s) - t) < 1e-9*max(1, t) for s in foamio.times(case))


def cell_width_at(case, xq):
    x = foamio.cell_centres(case)
    xs = np.sort(x)
    faces = np.concatenate([[0.0], 0.5*(xs[1:] + xs[:-1]), [L]])
    i = int(np.clip(np.searchsorted(faces, xq) - 1, 0, xs.size - 1))
    return faces[i + 1] - faces[i]


def chk(label, ours, ref, tol, ok=None, unit="", rel=False):
    """One analytic check result."""
    if ours is None:
        return {"label": label, "ours": None, "ref": ref, "tol": tol,
                "ok": False, "text": "%s: not measurable" % label}
    if ok is None:
        err = abs(ours/ref - 1) if rel else abs(ours - ref)
        ok = bool(err <= tol)
    tt = ("%.3g%%" % (100*tol)) if rel else ("%.3g%s" % (tol, unit))
    return {"label": label, "ours": ours, "ref": ref, "tol": tol, "ok": ok,
            "text": "%s %.5g vs %.5g (tol %s)" % (label, ours, ref, tt)}


def top_edge(case, spec, t):
    """Problem 8: top edge A (theta = 0.1 level) at time t vs drift flux;
    tolerance one cell (the shock is captured over about one cell at the
    first-order [33]; doc/scheme.md 8.5)."""
    ref = driftflux.sedimentation_fronts(t).x_a
    if not has_time(case, t):
        return [chk("A(%gs)" % t, None, ref, None)]
    x, a = foamio.profile(case, t)
    return [chk("A(%gs)" % t, foamio.level_from_top(x, a, 0.1), ref,
                cell_width_at(case, ref), unit=" m")]


def hat_sampled(case, fn):
    """Cell values (1/dx_i) int S_i(x) f(x) dx of a continuous profile f
    with the solver's hat weights S_i [23] (folded into the wall cells):
    what the parcels of an exact theta(x) give on this grid."""
    xc = np.sort(foamio.cell_centres(case))
    n = xc.size
    faces = np.concatenate([[0.0], 0.5*(xc[1:] + xc[:-1]), [L]])
    x = np.linspace(0, L, 400001)
    f = fn(x)
    out = np.empty(n)
    for i in range(n):
        xs = [-1.0 if i == 0 else xc[i - 1], xc[i],
              2.0 if i == n - 1 else xc[i + 1]]
        ys = [1.0 if i == 0 else 0.0, 1.0, 1.0 if i == n - 1 else 0.0]
        out[i] = np.trapz(np.interp(x, xs, ys)*f, x)/(faces[i + 1] - faces[i])
    return xc, out


def bed_profile(x, total_volume, ps, ap):
    """driftflux.static_bed_profile, fast: its inverse x(theta) is explicit
    (static_bed_level_height), so tabulate it and interpolate."""
    tw = driftflux.static_bed_wall_theta(total_volume, ps, ap)
    th = np.concatenate([tw*(1 - np.geomspace(1e-12, 1, 3000)[::-1][1:-1])[::-1],
                         np.geomspace(1e-14, tw*(1 - 1e-12), 3000)[::-1]])
    th = np.unique(th)[::-1]
    th = th[(th > 0) & (th < tw)]
    xt = np.array([driftflux.static_bed_level_height(t, total_volume, ps, ap)
                   for t in th])
    xt = np.concatenate([[0.0], xt])
    th = np.concatenate([[tw], th])
    return np.interp(x, xt, th, right=0.0)


def static_bed(case, spec, total_volume=0.1):
    """Final bed vs the static bed under [7] (driftflux.static_bed_*),
    sampled on the grid with the solver's hat weights (hat_sampled): the
    wall-cell theta within 0.5% (tests/test_solver.py's tolerance; the
    sampled value differs from the point value at the wall by 0.05% for
    problem 8 but by 2.5% for a bed 1.5 cells thick), and the theta = 0.35
    level within one cell of the sampled profile's level (both interpolated
    between cell centres alike)."""
    st = spec["stress"]
    ps, ap = float(st["Ps"]), float(st["alphaPacked"])
    t = float(foamio.times(case)[-1])
    x, a = foamio.profile(case, t)
    xs, ref = hat_sampled(case, lambda z: bed_profile(z, total_volume, ps, ap))
    out = [chk("bedWall", a[0], ref[0], 5e-3, rel=True)]
    out[0]["text"] += " (point value %.5g)" % driftflux.static_bed_wall_theta(
        total_volume, ps, ap)
    lr = foamio.bed_top(xs, ref, 0.35)
    if lr is not None:
        out.append(chk("level0.35", foamio.bed_top(x, a, 0.35), lr,
                       cell_width_at(case, lr), unit=" m"))
    return out


def at_rest(case, spec, vmax=1e-4):
    """Bed at rest at the last time: max parcel speed < 1e-4 m/s (doc/scheme.md 8.5:
    holds from about 50 s in problem 8), except for stray parcels, at most
    1% of them (at least two allowed: a bed top has two segments beside a
    centre): the known artefact (doc/scheme.md 7.2) of
    P_s > 0, single parcels that levitate above a bed top (one parked on a
    cell centre flips between the two segments beside it). The strays are
    counted and listed; the bed itself must be still."""
    t = float(foamio.times(case)[-1])
    p = foamio.parcels(case, t)
    v = np.abs(p["U"][:, 1])
    moving = np.nonzero(v >= vmax)[0]
    allowed = max(2, int(0.01*v.size))
    still = np.sort(v)[:v.size - allowed] if v.size > allowed else v[:0]
    vbed = still.max() if still.size else 0.0
    r = chk("vmax(%gs)" % t, vbed, vmax, vmax,
            ok=bool(vbed < vmax and moving.size <= allowed), unit=" m/s")
    r["text"] += " (bed: all but %d stray parcel(s) allowed)" % allowed
    if moving.size:
        r["text"] += " [%d parcel(s) moving, fastest %.3g m/s at x = %.5g m]" % (
            moving.size, v.max(), p["axialPosition"][np.argmax(v)])
    return [r]


def max_speed(case, spec, vmax=1e-4):
    """Every parcel at rest at the last time, none allowed to stray: the
    fastest parcel below 1e-4 m/s (the issue's bound for a bed at rest)."""
    t = float(foamio.times(case)[-1])
    p = foamio.parcels(case, t)
    v = np.abs(p["U"][:, 1])
    i = int(np.argmax(v))
    r = chk("vmaxAll(%gs)" % t, float(v[i]), vmax, vmax,
            ok=bool(v[i] < vmax), unit=" m/s")
    r["text"] += " (fastest of %d parcels, at x = %.4g m)" % (
        v.size, p["axialPosition"][i])
    return [r]


def speed_history(case, spec):
    """(t, max parcel speed) of every step, from the solver log's parcel
    Courant number (Co dx_min/dt)."""
    with open(os.path.join(case, "log.mppicDenseFoam")) as f:
        log = f.read()
    ts, vs = [], []
    t = None
    dxmin = L/spec["cells"] if spec.get("grading", 1) == 1 else None
    for line in log.splitlines():
        if line.startswith("Time = "):
            t = float(line[7:])
        elif line.startswith("Courant Number parcels max:") and t is not None:
            co = float(line.split()[4])
            ts.append(t)
            vs.append(co*dxmin/spec["dt"])
    return np.array(ts), np.array(vs)


def no_growth(case, spec, span=10.0):
    """No growing oscillation over the last span seconds: the largest parcel
    speed of any step (from the log) in the second half of the span is at
    most 1.1 times that of the first half (10%: a bounded stationary
    chatter sampled over two windows), or below 1e-8 m/s; and the mean
    particle kinetic energy at the written times (one a second) of the
    second half at most twice that of the first (or below 1e-15 J): a
    few chattering bed-top parcels make the energy of single written
    times spread by a factor 3 (Ps 500 sparse: 8e-6 to 2.5e-5 J from 27 s
    on), so the largest of five samples cannot tell growth from chatter;
    the per-step speed above is the tight bound."""
    t, v = speed_history(case, spec)
    tend = t[-1]
    w1 = (t > tend - span) & (t <= tend - span/2)
    w2 = t > tend - span/2
    v1, v2 = v[w1].max(), v[w2].max()
    ts = [s for s in foamio.times(case) if float(s) >= tend - span - 1e-9]
    ke = []
    for s in ts:
        p = foamio.parcels(case, float(s))
        u = p["U"][:, 1]
        ke.append(0.5*np.sum(spec["rho"]*np.pi/6*p["d"]**3*p["nParticle"]*u*u))
    h = len(ts)//2
    k1, k2 = float(np.mean(ke[:h + 1])), float(np.mean(ke[h:]))
    okv = v2 <= 1.1*v1 or v2 < 1e-8
    okk = k2 <= 2*k1 or k2 < 1e-15
    return [{"label": "noGrowth", "ours": v2, "ref": v1, "tol": 0.1,
             "ok": bool(okv and okk),
             "text": "noGrowth: step max speed %.3g -> %.3g m/s, mean KE %.3g "
                     "-> %.3g J (last %g s, halves)" % (v1, v2, k1, k2, span)}]


def particle_energy(case, spec):
    """(written times, the particles' kinetic energy at each [J])."""
    ts = [float(t) for t in foamio.times(case)]
    ke = []
    for t in ts:
        p = foamio.parcels(case, t)
        u = p["U"][:, 1]
        ke.append(0.5*np.sum(spec["rho"]*np.pi/6*p["d"]**3*p["nParticle"]*u*u))
    return ts, np.array(ke)


def settling_energy(case, spec):
    """Check: the settling bed's kinetic energy decays without growing
    again from the moment the bed forms (issue 16): formed at the first
    written time after the peak at which the energy is below 1% of the
    peak, and never above its value then at a later write."""
    ts, ke = particle_energy(case, spec)
    peak = int(np.argmax(ke))
    formed = peak + int(np.argmax(ke[peak:] < 0.01*ke[peak]))
    ok = bool(ke[formed] < 0.01*ke[peak]) and formed + 1 < len(ke)
    grow = float(np.max(ke[formed + 1:])/ke[formed]) if ok else float("nan")
    return [{"label": "settlingEnergy", "ours": grow, "ref": 1.0, "tol": 0,
             "ok": ok and grow <= 1.0,
             "text": "kinetic energy peak %.3g J at %g s, bed formed at %g s "
                     "with %.3g J; largest later value / that %.4g; at %g s "
                     "%.3g J" % (ke[peak], ts[peak], ts[formed], ke[formed],
                                 grow, ts[-1], ke[-1])}]


def slug_velocity(case, spec, tol=5e-3):
    """Problem 7: the theta-weighted centroid falls at the drift-flux slug
    velocity 0.09966 m/s between 2 and 4 s; 0.5% (the issue's tolerance,
    tests/test_solver.py)."""
    if not (has_time(case, 2) and has_time(case, 4)):
        return [chk("vSlug", None, driftflux.slug_fall_speed(), tol)]
    return [chk("vSlug", dispersedSlug.fall_velocity(case),
                driftflux.slug_fall_speed(), tol, rel=True)]


def slug_velocity_high_courant(case, spec):
    """Problem 7 at parcel Courant about 10 (250 cells, dt 0.4): 1%. The
    slug edges cross ten cells per step; theta~ of [38]-[39] predicts
    theta^{n+1} to first order in the parcel displacement, so the error
    grows with the Courant number (0.01% at Courant 1, -0.75% at 10)."""
    return slug_velocity(case, spec, tol=1e-2)


def sound_mode(case, spec):
    """Problem 5: the probed wall-cell pressure follows the backward-Euler
    standing mode p' = -rho_m c U |z|^n sin(n atan a) cos(k x), a = 2 C
    sin(k dx/2), C = c_m dt/dx (doc/scheme.md 8.2; the scheme reproduces its period
    and damping to 1e-4, validation/soundWave.py).  Tolerance: 2% of the
    amplitude rho_m c U over the run, which allows the 1e-4 period error to
    accumulate over 6 periods (~0.4%) and the parcel-sampling and
    nonlinear terms (amplitude 0.02 m/s against c 29.5 m/s)."""
    t, p, _ = foamio.probes(case)
    p = p[:, 0]
    dt, n = spec["dt"], spec["cells"]
    dx = L/n
    c = driftflux.mixture_sound_speed(0.2, 1e5, 1.0, RHO_S, 1.4,
                                      gas_inertia=True)
    rho_m = 0.8*1.0 + 0.2*RHO_S
    a = 2*(c*dt/dx)*math.sin(math.pi*dx/2)
    k = np.rint(t/dt)
    z = 1/math.sqrt(1 + a*a)
    amp = rho_m*c*0.02
    ref = -amp*z**k*np.sin(k*math.atan(a))*math.cos(math.pi*spec["probe"])
    # p of the first probe line is that after the first step; p_ref from
    # the equation of state at the initial density
    err = np.abs((p - 1e5) - ref).max()/amp
    return [chk("p'(wall) vs BE mode", err, 0.0, 0.02, ok=bool(err < 0.02))
            | {"text": "p'(wall) max dev %.2e of amplitude (tol 2%%)" % err}]


def free_fall(case, spec, t=0.3):
    """D = 0: no drag, so before the slug reaches the wall (t < 0.333 s)
    the mean parcel velocity is -g (1 - rho_G/rho_s) t (the interior solids
    stress forces cancel over the slug, [28]-[29]); 1% allows for the gas
    pressure gradient of the displaced gas (gas/particle inertia 1e-3)."""
    ref = -MED.g*MED.buoyancy*t
    if not has_time(case, t):
        return [chk("vMean(%gs)" % t, None, ref, 1e-2)]
    p = foamio.parcels(case, t)
    v = np.average(p["U"][:, 1], weights=p["nParticle"])
    return [chk("vMean(%gs)" % t, v, ref, 1e-2, rel=True)]


def landed(case, spec, total_volume=0.1):
    """D = 0: the layer has landed on the wall: the centroid of the
    particle volume at the last written time within one cell of the static
    bed's (driftflux.static_bed_profile under [7], the bed the layer would
    rest as). Without drag nothing but the wall, the stress's implicit
    steps and the packing damp the bounces, so rest is a separate check
    (at_rest)."""
    st = spec["stress"]
    ps, ap = float(st["Ps"]), float(st["alphaPacked"])
    p = foamio.parcels(case, float(foamio.times(case)[-1]))
    xc = float(np.average(p["axialPosition"], weights=p["nParticle"]))
    x = np.linspace(0, L, 200001)
    th = bed_profile(x, total_volume, ps, ap)
    ref = float(np.trapz(x*th, x)/np.trapz(th, x))
    return [chk("centroid", xc, ref, L/spec["cells"], unit=" m")]


def locked_hydrostatic(spec):
    """D = 1e20 on problem 8: particles locked to the gas, so the mixture
    settles into hydrostatic balance: the gas below the slug and inside it
    compresses adiabatically.  Returns the drop [m] of the slug's particle
    centroid (Lagrangian march over the mixture mass)."""
    g, prf, rrf, gam = 9.0, 1e5, 1.0, 1.4
    x0 = np.linspace(0, L, 20001)
    xm = 0.5*(x0[1:] + x0[:-1])
    d0 = np.diff(x0)
    th0 = np.where(xm > 0.5, 0.2, 0.0)
    m = (th0*RHO_S + (1 - th0)*rrf)*d0       # mixture mass per element

    def lengths(ptop):
        w = np.cumsum(m[::-1])[::-1] - 0.5*m  # mass above each element
        p = ptop + g*w
        rho = rrf*(p/prf)**(1/gam)
        return d0*(th0 + (1 - th0)*rrf/rho)

    lo, hi = 0.9*prf, 1.1*prf
    for _ in range(200):
        mid = 0.5*(lo + hi)
        if lengths(mid).sum() > L:
            lo = mid
        else:
            hi = mid
    d = lengths(0.5*(lo + hi))
    x = np.cumsum(d) - 0.5*d
    w = th0*d0
    return (w*xm).sum()/w.sum() - (w*x).sum()/w.sum()


def locked_slug(case, spec):
    """D = 1e20 on problem 8: the slug cannot sediment (no slip); its
    centroid drops only by the adiabatic compression of the gas below and
    inside it (locked_hydrostatic, 4 mm).  At the last time the sound waves
    are damped (backward Euler); tolerance 10% of the drop (the slug's edge
    stress and the first-order interpolation shift it by far less than a
    cell, 20 mm)."""
    ts = foamio.times(case)
    drop = (foamio.parcel_centroid(foamio.parcels(case, float(ts[0])))
            - foamio.parcel_centroid(foamio.parcels(case, float(ts[-1]))))
    ref = locked_hydrostatic(spec)
    return [chk("drop", drop, ref, 0.1, rel=True)]


def uniform_rest(case, spec):
    """Uniform packing at theta within 1% of alphaPacked, no gravity: an
    exact equilibrium.  theta stays uniform to 1e-9 and the parcels at rest
    to 1e-9 m/s (round-off of the solve, scaled by the stiffness G)."""
    ts = foamio.times(case)
    t = float(ts[-1])
    _, a0 = foamio.profile(case, float(ts[0]))
    _, a = foamio.profile(case, t)
    v = np.abs(foamio.parcels(case, t)["U"][:, 1]).max()
    d = np.abs(a - a0).max()
    return [chk("dtheta", d, 0.0, 1e-9, ok=bool(d < 1e-9)),
            chk("vmax", v, 0.0, 1e-9, ok=bool(v < 1e-9), unit=" m/s")]


def single_parcel(case, spec):
    """One parcel of 1000 particles (cell theta ~2e-4): falls at the
    terminal velocity 0.0999 m/s (drift flux at that theta) at 3 s, within
    0.5%; rests on the wall at the end (in the half cell, |v| < 1e-4)."""
    p = foamio.parcels(case, 3.0)
    v = -p["U"][0, 1]
    th = V1MM*spec["injection"][0]["nParticle"]/(L/spec["cells"])
    ref = -driftflux.mono_velocity(th)
    out = [chk("v(3s)", v, ref, 5e-3, rel=True)]
    t = float(foamio.times(case)[-1])
    q = foamio.parcels(case, t)
    x, u = q["axialPosition"][0], abs(q["U"][0, 1])
    out.append({"label": "landed", "ours": x, "ref": 0.5*L/spec["cells"],
                "tol": 0, "ok": bool(x <= 0.5*L/spec["cells"] and u < 1e-4),
                "text": "landed x %.3g m, |v| %.2g m/s" % (x, u)})
    return out


def binary_order(case, spec):
    """Problem 9 at the end: separated, large below small: the large
    particles' centroid below the small ones' by at least a quarter of the
    bed (0.143 m bed: pure separation puts them 0.07 m apart)."""
    t = float(foamio.times(case)[-1])
    p = foamio.parcels(case, t)
    names = list(spec["species"])
    cs = {nm: foamio.parcel_centroid(p, p["typeId"] == i)
          for i, nm in enumerate(names)}
    gap = cs["small"] - cs["large"]
    return [{"label": "separated", "ours": gap, "ref": 0.036, "tol": 0,
             "ok": bool(gap > 0.036),
             "text": "small - large centroid %.4f m (> 0.036)" % gap}]


def binary_fronts(case, spec):
    """Problem 9, written every 0.05 s to 10 s: the large top edge
    (alpha.large = 0.05, half its mixture value; fitted over 0.3-2 s) and
    the clear/small interface (alpha.small at half the small-only zone's
    value; 1-10 s) fall at the drift-flux speeds of
    driftflux.binary_separation_reference, within 5% (as
    validation/binarySeparation.py measures them and
    tests/test_binarySeparation.py bounds them)."""
    import binarySeparation as bs
    ref = driftflux.binary_separation_reference()
    out = []
    for label, field, level, window, key in (
            ("sLargeTop", "alpha.large", 0.5*bs.THETA0[1], bs.TOP_WINDOW,
             "large_top_edge_speed"),
            ("sClearSmall", "alpha.small", 0.5*ref["small_zone_theta"],
             bs.CLEAR_WINDOW, "clear_small_speed")):
        ts, xs = bs.front_track(case, field, level, window)
        if ts.size < 3:
            out.append(chk(label, None, ref[key], 0.05))
            continue
        s, _ = bs.fit_speed(ts, xs)
        out.append(chk(label, -s, ref[key], 0.05, rel=True))
    return out


def species_order(case, spec):
    """Polydisperse beds at the end: the species' centroids in the order of
    their radii, the largest lowest (each at least 1 mm below the next
    smaller one: pure separation puts them a layer apart)."""
    t = float(foamio.times(case)[-1])
    p = foamio.parcels(case, t)
    names = sorted(spec["species"], key=lambda k: -spec["species"][k])
    cs = [foamio.parcel_centroid(p, p["typeId"] == list(spec["species"]).index(k))
          for k in names]
    gaps = [b - a for a, b in zip(cs[:-1], cs[1:])]
    return [{"label": "order", "ours": min(gaps), "ref": 1e-3, "tol": 0,
             "ok": bool(min(gaps) > 1e-3),
             "text": "centroids %s: %s m (gaps %s m, > 0.001)" % (
                 " < ".join(names), ", ".join("%.4f" % c for c in cs),
                 ", ".join("%.4f" % g for g in gaps))}]


def davies_clear_small(case, spec):
    """Problem 10 case A: the clear/small interface (top of the small
    particles, the 50% level of the small-only zone, theta_s 0.0677) falls
    at the drift-flux speed 4.32e-3 m/s, measured between 20 and 60 s;
    5% (a cell, 0.01 m, of smearing difference over the 0.17 m travelled)."""
    ref = driftflux.davies_interfaces("A")
    lvl = 0.5*ref["zone1_small"]
    pos = []
    for t in (20.0, 60.0):
        if not has_time(case, t):
            return [chk("sClearSmall", None, ref["clear_small"], 0.05)]
        x, a = foamio.profile(case, t, "alpha.small")
        pos.append(foamio.level_from_top(x, a, lvl))
    if None in pos:
        return [chk("sClearSmall", None, ref["clear_small"], 0.05)]
    s = (pos[0] - pos[1])/40.0
    return [chk("sClearSmall", s, ref["clear_small"], 0.05, rel=True)]


def smooth_slug(case, spec, t=1.0, x0=0.62, x1=0.85, tol=0.045):
    """The falling slug stays smooth: the standard deviation of theta over
    0.62-0.85 m (inside the slug, above the forming bed) at 1 s below
    0.045, the sampling noise of 20 randomly placed parcels per cell at
    theta 0.2 (0.2/sqrt(20)); the parcels start evenly spaced (no noise).
    Clustering into every other segment gives 0.1 and more."""
    import numpy as np
    x, a = foamio.profile(case, t)
    m = (x > x0) & (x < x1)
    sd = float(np.std(a[m]))
    return [chk("std theta(%g-%g m, %gs)" % (x0, x1, t), sd, tol, tol,
                ok=bool(sd < tol))]


def sediment_checks(early=True, final=True, total_volume=0.1):
    cs = []
    if early:
        cs += [lambda c, s: top_edge(c, s, 2.0), lambda c, s: top_edge(c, s, 5.0)]
    if final:
        cs += [lambda c, s: static_bed(c, s, total_volume), at_rest, no_growth]
    return cs


def closed_twin(case, spec):
    """Inlet velocity 0: the same run with the wall patch of a closed
    column instead of the open ends (run here beside it) writes the same
    arrays, bit for bit (doc/scheme.md 4.5: a zero inlet flux is the wall's
    row)."""
    twin = dict(spec, name=spec["name"] + "_closedTwin", ends=None)
    twin_case = make_case(twin, os.path.dirname(case))
    rc, _, _ = run_solver(twin_case)
    ts = foamio.times(case)
    same = rc == 0 and foamio.times(twin_case) == ts
    n = 0
    for t in ts if same else []:
        for fld in ("alpha.particles", "alphaRho.air", "p"):
            a = foamio.read_field(os.path.join(case, t, fld))
            b = foamio.read_field(os.path.join(twin_case, t, fld))
            same = same and np.array_equal(a, b)
            n += 1
        pa, pb = foamio.parcels(case, float(t)), foamio.parcels(twin_case,
                                                                  float(t))
        for k in ("axialPosition", "U"):
            same = same and np.array_equal(pa[k], pb[k])
            n += 1
    return [chk("closedColumn", 0, 0, 0, ok=bool(same))
            | {"text": "inlet U 0 and the closed column: %d written arrays of "
               "%d times %s" % (n, len(ts), "equal bitwise" if same
                                else "DIFFER")}]


def bed_balance(case, spec):
    """A bed at rest on the distributor: the mixture momentum balance gives
    the pressure drop across it dp = W - tau_in (fluidizationCurve.measure:
    dp from the distributor pressure, tau_in the solver's stress on the
    distributor); 0.5%, the tolerance of the fluidization curve (issue 13)."""
    m = fluidizationCurve.measure(case)
    return [chk("dp/(W-tau_in)", m["balance_err"] + 1, 1.0, 5e-3, rel=True)]


def bed_surface(case, spec):
    """The bed surface (theta = theta_0/2 level) against the steady ODE bed
    of the inlet's final U, averaged with the hat weights; within one cell,
    as the matrix's static beds (the tutorial fluidizationCurve measures
    it against 1 mm at dt 1e-3)."""
    m = fluidizationCurve.measure(case)
    c = fluidizationCurve.compare(m, fluidizationCurve.reference(
        spec.get("Ufinal", spec["U"])))
    return [chk("surface(%gs)" % m["t"], m["surface"], c["surface_ref"],
                cell_width_at(case, c["surface_ref"]), unit=" m")]


def packed_at_outlet(case, spec):
    """Above the terminal velocity against an outlet whose particles
    reflect: the whole bed is carried up and packs against it. Every parcel
    within the top 0.3 m: the bed's 0.1 m3/m2 at theta 0.35 or more (the
    level at half close packing) spans at most 0.29 m."""
    p = foamio.parcels(case, float(foamio.times(case)[-1]))
    x0 = float(p["axialPosition"].min())
    return [chk("xLowest", x0, 0.7, 0.0, ok=bool(x0 >= 0.7), unit=" m")
            | {"text": "lowest parcel at %.4g m (all within the top 0.3 m: "
               "packed against the outlet)" % x0}]


def packed_bed_pressure(case, spec):
    """A bed packed against an outlet that reflects, the gas flowing
    through it steadily: the outflow equals the inflow over the last
    written interval (1%), and the pressure at the bottom cell centre is
    the steady gas momentum eps dp/dx = -theta rho_s D(eps, u_G) u_G - eps
    rho_G g integrated down from the outlet through the solver's own cell
    theta (linear between the centres) at the mass flux on the outlet face;
    5% allows for that interpolation at the bed's lower edge."""
    ts = foamio.times(case)
    b1 = foamio.uniform_entries(case, float(ts[-1]), "gasMassBalance")
    b0 = foamio.uniform_entries(case, float(ts[-2]), "gasMassBalance")
    rate_in, rate_out = b1["in"] - b0["in"], b1["out"] - b0["out"]
    out = [chk("outflow/inflow", rate_out/rate_in, 1.0, 1e-2, rel=True)]
    x, th = foamio.profile(case, float(ts[-1]))
    p = foamio.read_field(os.path.join(case, ts[-1], "p"), x.size)
    M = b1["topFlux"]
    med, r, gas = fluidizationCurve.MEDIUM, fz.CURVE_RADIUS, fz.CURVE_GAS

    def rhs(xx, y):
        e = 1 - np.interp(xx, x, th)
        rho = gas.rho(y[0])
        u = M/(e*rho)
        return [-(1 - e)*med.rho_s*fz.orourke_drag(r, e, u, rho, med)*u/e
                - rho*med.g]
    sol = solve_ivp(rhs, (L, x[0]), [fluidizationCurve.P_OUT], rtol=1e-10,
                    max_step=0.2*L/x.size)
    out.append(chk("pBottom", float(p[0]), float(sol.y[0, -1]), 5e-2,
                   rel=True))
    return out


def all_left(case, spec):
    """Above the terminal velocity through an outlet whose particles leave:
    the column is empty at the end, every parcel counted as left (the
    invariant 'particles' checks inside + left = initial at every time)."""
    t = float(foamio.times(case)[-1])
    inside = foamio.parcels(case, t).get("axialPosition", np.zeros(0)).size
    left = foamio.uniform_entries(case, t, "particlesLeft") or {"parcels": 0}
    n0 = sum(j["nParcels"] for j in spec["injection"])
    return [chk("allLeft", inside, 0, 0, ok=bool(inside == 0 and
                                                 left["parcels"] == n0))
            | {"text": "%d parcels inside, %d of %d left at %g s"
               % (inside, left["parcels"], n0, t)}]


# ---------------------------------------------------------------------------
# The matrix
# ---------------------------------------------------------------------------
def matrix():
    M = []

    def add(spec):
        M.append(spec)

    # -- time step: the paper's, then particle / acoustic Courant 10-50 ----
    cm = driftflux.mixture_sound_speed(0.2, 1e5, 1.0, RHO_S, 1.4,
                                       gas_inertia=True)
    for co in (None, 10, 25, 50):
        dt = 3e-3 if co is None else co*(L/40)/cm
        end = 0.42 if co is None else 20*dt
        add(sound_spec(name="sound_dt%.3g" % dt, group="time step",
                       what="sound wave, mixture Courant %.3g%s"
                       % (cm*dt/(L/40), " (paper)" if co is None else ""),
                       dt=dt, endTime=end, writeInterval=end/2,
                       checks=[sound_mode]))
    add(sound_spec(name="sound_dt0.0015", group="time step",
                   what="sound wave, dt 1.5e-3 (paper)", dt=1.5e-3,
                   checks=[sound_mode]))
    for dt in (2e-3, 5e-3, 0.05, 0.4):
        add(slug_spec(name="slug_dt%g" % dt, group="time step",
                      what="dispersed slug 25 cells, dt %g" % dt, dt=dt,
                      checks=[slug_velocity]))
    for dt in (0.4, 1.0, 2.0):
        add(slug_spec(name="slug250_dt%g" % dt, group="time step",
                      what="dispersed slug 250 cells (dx 4 mm), dt %g" % dt,
                      cells=250, dt=dt, checks=[slug_velocity_high_courant]))
    # the same without floating-point trapping (FOAM_SIGFPE, set by
    # etc/bashrc): what a user without it gets
    add(slug_spec(name="slug250_dt2_noFPE", group="time step",
                  what="dispersed slug 250 cells, dt 2, FOAM_SIGFPE=false",
                  cells=250, dt=2.0, checks=[slug_velocity],
                  env={"FOAM_SIGFPE": "false"}))
    for dt in (2.5e-3, 5e-3, 0.02, 0.1):
        add(base_spec(name="sed_dt%g" % dt, group="time step",
                      what="granular sedimentation, dt %g, to 60 s" % dt,
                      dt=dt, checks=sediment_checks()))
    for dt in (0.5, 1.0, 2.0, 5.0):
        add(base_spec(name="sed_dt%g" % dt, group="time step",
                      what="granular sedimentation, dt %g, to 60 s" % dt,
                      dt=dt, checks=sediment_checks(early=(dt <= 1))))

    # -- long runs ---------------------------------------------------------
    add(base_spec(name="sed_long", group="long run",
                  what="granular sedimentation (problem 8), dt 1e-3, 60 s",
                  checks=sediment_checks()))
    add(binary_spec(name="binary_long", group="long run",
                    what="binary mixture (problem 9), dt 5e-4, 60 s",
                    checks=[lambda c, s: static_bed(c, s, 0.1), at_rest,
                            no_growth, binary_order]))

    # -- extreme coefficients ---------------------------------------------
    add(base_spec(name="D0", group="coefficients",
                  what="drag constant D = 0 (free fall onto the wall), 20 s",
                  drag={"type": "constant", "D": 0.0}, endTime=20,
                  writeInterval=0.1, checks=[free_fall, landed, at_rest],
                  stopChecks=[free_fall]))
    add(base_spec(name="D1e20", group="coefficients",
                  what="drag constant D = 1e20 (locked: no sedimentation), 10 s",
                  drag={"type": "constant", "D": 1e20}, endTime=10,
                  checks=[locked_slug]))
    for ps in (0.05, 0.5, 50, 500):
        add(base_spec(name="Ps%g" % ps, group="coefficients",
                      what="Ps = %g, to 60 s" % ps,
                      stress={"type": "HarrisCrighton", "Ps": ps,
                              "alphaPacked": 0.7},
                      checks=sediment_checks(early=False)))
    # The paper's face force leaves cells either side of an empty segment
    # uncoupled (a saw-tooth stress holds the Ps 500 bed up); the sparse
    # interpolation couples them (2000 parcels: 40 per cell in the bed)
    for ps, n in ((50, 500), (500, 2000)):
        add(base_spec(name="Ps%g_sparse" % ps, group="coefficients",
                      what="Ps = %g, stressInterpolation sparse, %d parcels, "
                      "to 60 s" % (ps, n),
                      stress={"type": "HarrisCrighton", "Ps": ps,
                              "alphaPacked": 0.7},
                      cloud={"stressInterpolation": "sparse"},
                      injection=[{"species": "particles", "nParcels": n,
                                  "start": 0.5, "end": 1.0,
                                  "nParticle": 47746.0*500/n}],
                      checks=sediment_checks(early=False)))
    # the filtered coupling (doc/scheme.md 5.2.1) on the same beds, 500
    # parcels: every parcel's speed is checked (max_speed), no strays
    for ps in (50, 500):
        add(base_spec(name="Ps%g_filtered" % ps, group="coefficients",
                      what="Ps = %g, stressInterpolation filtered, to 60 s"
                      % ps,
                      stress={"type": "HarrisCrighton", "Ps": ps,
                              "alphaPacked": 0.7},
                      cloud={"stressInterpolation": "filtered"},
                      checks=sediment_checks(early=False) + [max_speed]))
    # the conservative coupling (doc/scheme.md 5.2.2) on the same beds,
    # every parcel's speed checked: the lone parcels of the P_s 500 tail
    # included
    for ps in (50, 500):
        add(base_spec(name="Ps%g_conservative" % ps, group="coefficients",
                      what="Ps = %g, stressInterpolation conservative, "
                      "dragVoidFraction interpolated, to 60 s" % ps,
                      stress={"type": "HarrisCrighton", "Ps": ps,
                              "alphaPacked": 0.7},
                      cloud=CONSERVATIVE,
                      checks=sediment_checks(early=False) + [max_speed]))
    add(base_spec(name="sed_long_conservative", group="coefficients",
                  what="problem 8, stressInterpolation conservative, "
                  "dragVoidFraction interpolated, 60 s", cloud=CONSERVATIVE,
                  checks=sediment_checks(early=True) + [max_speed]))
    # ... and what the blend costs where the face force is right: problem 8
    for force in ("sparse", "linear", "filtered"):
        add(base_spec(name="sed_long_%s" % force, group="coefficients",
                      what="problem 8, stressInterpolation %s, 60 s" % force,
                      cloud={"stressInterpolation": force},
                      checks=sediment_checks(early=True)))
    # 1600 cells, 20 parcels per cell in the slug: the face force lets the
    # parcels gather into every other segment
    for force in ("face", "sparse", "linear", "filtered", "conservative"):
        add(base_spec(name="fine1600_%s" % force, group="sampling",
                      what="1600 cells, 16000 parcels, stressInterpolation "
                      "%s, 1 s" % force, cells=1600, endTime=1,
                      writeInterval=0.25, dt=1e-3,
                      cloud=CONSERVATIVE if force == "conservative"
                      else {"stressInterpolation": force},
                      injection=[{"species": "particles", "nParcels": 16000,
                                  "start": 0.5, "end": 1.0,
                                  "nParticle": 47746.0*500/16000}],
                      checks=[smooth_slug]))
    for ap in (0.55, 0.6, 0.74):
        add(base_spec(name="ap%g" % ap, group="coefficients",
                      what="alphaPacked = %g, to 60 s" % ap,
                      stress={"type": "HarrisCrighton", "Ps": 5,
                              "alphaPacked": ap},
                      checks=sediment_checks(early=False)))
    # initial theta 0.99 alphaPacked: 100 parcels per cell, commensurate
    for ap in (0.55, 0.7, 0.74):
        th = 0.99*ap
        add(base_spec(name="pack%g_g0" % ap, group="coefficients",
                      what="uniform theta = 0.99 alphaPacked = %.4g, g = 0, 5 s"
                      % th, g=0.0, endTime=5,
                      stress={"type": "HarrisCrighton", "Ps": 5,
                              "alphaPacked": ap},
                      injection=[{"species": "particles", "nParcels": 5000,
                                  "start": 0, "end": 1, "alpha": th}],
                      checks=[uniform_rest]))
    add(base_spec(name="pack0.7_bed", group="coefficients",
                  what="layer 0-0.2 m at theta = 0.693 = 0.99 alphaPacked, "
                  "g 9, 30 s", endTime=30,
                  injection=[{"species": "particles", "nParcels": 1000,
                              "start": 0, "end": 0.2, "alpha": 0.693}],
                  checks=[lambda c, s: static_bed(c, s, 0.1386), at_rest]))

    # -- sparse / uneven sampling -----------------------------------------
    add(base_spec(name="oneParcel", group="sampling",
                  what="one parcel (1000 particles) in the column, 15 s",
                  stress={"type": "none"}, endTime=15,
                  injection=[{"species": "particles", "nParcels": 1,
                              "start": 0.9, "end": 1.0, "nParticle": 1000}],
                  checks=[single_parcel]))
    add(base_spec(name="emptyCells", group="sampling",
                  what="5 one-cell layers 4 empty cells apart, 30 s",
                  endTime=30,
                  injection=[{"species": "particles", "nParcels": 20,
                              "start": 0.5 + 0.1*k, "end": 0.52 + 0.1*k,
                              "nParticle": 47746} for k in range(5)],
                  checks=[lambda c, s: static_bed(c, s, 0.02), at_rest]))
    add(base_spec(name="perCell1", group="sampling",
                  what="1 parcel per cell, on cell centres (25 x 954,920)",
                  injection=[{"species": "particles", "nParcels": 25,
                              "start": 0.5, "end": 1.0,
                              "nParticle": 954920}],
                  checks=sediment_checks()))
    add(base_spec(name="perCell1000", group="sampling",
                  what="1000 parcels per cell (25,000 x 954.93), 5 s",
                  endTime=5,
                  injection=[{"species": "particles", "nParcels": 25000,
                              "start": 0.5, "end": 1.0,
                              "nParticle": 0.1/(25000*V1MM)}],
                  checks=sediment_checks(final=False)))
    add(base_spec(name="onFaces", group="sampling",
                  what="parcels on faces 0.50, 0.52, ..., 0.98 m",
                  injection=[{"species": "particles", "nParcels": 25,
                              "start": 0.49, "end": 0.99,
                              "nParticle": 954920}],
                  checks=sediment_checks()))
    add(base_spec(name="facesCentres", group="sampling",
                  what="parcels on faces and centres 0.50, 0.51, ..., 0.99 m",
                  injection=[{"species": "particles", "nParcels": 50,
                              "start": 0.495, "end": 0.995,
                              "nParticle": 477460}],
                  checks=sediment_checks()))
    add(base_spec(name="onWalls", group="sampling",
                  what="problem 8 plus one parcel on each wall (x = 0, 1)",
                  injection=[{"species": "particles", "nParcels": 500,
                              "start": 0.5, "end": 1.0, "nParticle": 47746},
                             {"species": "particles", "nParcels": 1,
                              "start": -1e-12, "end": 1e-12,
                              "nParticle": 47746},
                             {"species": "particles", "nParcels": 1,
                              "start": 1 - 1e-12, "end": 1 + 1e-12,
                              "nParticle": 47746}],
                  checks=sediment_checks(early=False,
                                         total_volume=0.1*502/500)))

    # -- tertiary mixture --------------------------------------------------
    for dt in (0.01, 0.05):
        add(tertiary_spec(name="tertiary_dt%g" % dt, group="tertiary",
                          what="Davies case A (problem 10), dt %g, 100 s" % dt,
                          dt=dt, checks=[davies_clear_small]))
    # the fronts of problem 9 (written densely) and the beds of 9 and 10 at
    # rest, without damping: the references of the damped rows below
    add(binary_spec(name="binary_fronts", group="polydisperse",
                    what="binary mixture (problem 9), dt 5e-4, 10 s, written "
                    "every 0.05 s", endTime=10, writeInterval=0.05,
                    checks=[binary_fronts]))
    add(tertiary_spec(name="tertiary_rest", group="polydisperse",
                      what="Davies case A (problem 10), dt 0.01, 400 s",
                      endTime=400, writeInterval=20,
                      checks=[davies_clear_small, at_rest, max_speed,
                              species_order]))
    for tag, text, cloud, group in DAMPED:
        damped_rows(add, tag, text, cloud, group)
    round_off_rows(M, add)
    open_end_rows(add)
    return M


def round_off_rows(M, add):
    """D = 0 with and without damping (the rows D0 and D0_damped) again,
    deltaT 1e-3 changed in its tenth significant digit: whether the layer
    gets to 20 s turns on round-off (doc/scheme.md 5.1), which one run of
    each cannot show."""
    base = {s["name"]: s for s in M}
    for name in ("D0", "D0_damped"):
        for k in range(1, 6):
            s = copy.deepcopy(base[name])
            s.update(name="%s_dt%d" % (name, k), group="round-off",
                     dt=1e-3*(1 + k*1e-10),
                     what="%s, deltaT 1e-3 (1 + %d e-10)" % (s["what"], k))
            add(s)


def open_end_rows(add):
    """Open column ends (issue 13): the fluidizationCurve bed (bed_spec) at
    the inlet velocities and time steps that are hard for it."""
    g = "open ends"
    rows = []

    def add(spec, add_to_matrix=add):
        rows.append(spec)
        add_to_matrix(spec)
    add(base_spec(name="inlet0", group=g, endTime=5,
                  what="problem 8 with a distributor at inlet velocity 0 "
                  "(top a wall), 5 s",
                  ends={"bottom": {"type": "inlet",
                                   "superficialVelocity": "constant 0"},
                        "top": {"type": "wall"}},
                  checks=[closed_twin]))
    # just below U_mf the bed is fixed, so at rest; just above it and at
    # 2 U_mf it is fluidized (every parcel's speed is reported by at_rest
    # where asserted only)
    add(bed_spec(name="bed0.9Umf", group=g, U=0.9*U_MF,
                 what="bed at 0.9 U_mf (U %.4g m/s), 120 s" % (0.9*U_MF),
                 checks=[bed_balance, bed_surface, at_rest]))
    add(bed_spec(name="bed1.1Umf", group=g, U=1.1*U_MF,
                 what="bed at 1.1 U_mf (U %.4g m/s), 120 s" % (1.1*U_MF),
                 checks=[bed_balance, bed_surface]))
    for dt in (0.01, 0.1, 0.5, 1.0, 2.0):
        add(bed_spec(name="bed_dt%g" % dt, group=g, dt=dt,
                     what="bed at 2 U_mf, dt %g, 120 s" % dt,
                     checks=[bed_balance, bed_surface]))
    # sudden starts: the gas switched on under a bed settled on the
    # closed distributor (a step of a Function1 table)
    add(bed_spec(name="bed_start", group=g,
                 U="table ((0 0) (30 0) (30.001 8.5e-4))", Ufinal=8.5e-4,
                 what="bed settled at U 0, U to 2 U_mf at 30 s, 120 s",
                 checks=[bed_balance, bed_surface]))
    add(bed_spec(name="bed_start2vt_leave", group=g, particles="leave",
                 U="table ((0 0) (10 0) (10.001 0.2))", endTime=20,
                 writeInterval=5,
                 what="bed settled at U 0, U to 2 v_t at 10 s, particles "
                 "leave, 20 s", checks=[all_left]))
    # above the terminal velocity v_t
    add(bed_spec(name="bed2vt_reflect", group=g, U=0.2, endTime=100,
                 writeInterval=10,
                 what="bed at 2 v_t (0.2 m/s), particles reflect at the "
                 "outlet, 100 s", checks=[packed_at_outlet,
                                          packed_bed_pressure]))
    add(bed_spec(name="bed2vt_leave", group=g, U=0.2, particles="leave",
                 endTime=20, writeInterval=5,
                 what="bed at 2 v_t, particles leave, 20 s",
                 checks=[all_left]))
    for it, dt in ((0, 1e-3), (3, 1e-3), (0, 5e-5)):
        add(bed_spec(name="bed5vt_leave_it%d_dt%g" % (it, dt), group=g,
                     U=0.5, particles="leave", endTime=10, writeInterval=0.5,
                     dt=dt, cloud={"stressIterations": it} if it else {},
                     what="bed at 5 v_t (0.5 m/s), particles leave, "
                     "stressIterations %d, dt %g, 10 s" % (it, dt),
                     checks=[all_left]))
    # the paper's scheme where the default coupling does worse than it: the
    # largest step of the 2 U_mf bed, and the bed carried out at 2 and 5 v_t
    # (doc/scheme.md 5.2.3)
    for name in ("bed_dt1", "bed_start2vt_leave", "bed5vt_leave_it0_dt0.001",
                 "bed5vt_leave_it3_dt0.001"):
        spec = copy.deepcopy(next(r for r in rows if r["name"] == name))
        spec["name"] = name + "_face"
        spec["what"] += ", stressInterpolation face (the paper's scheme)"
        spec["cloud"] = dict(spec.get("cloud", {}), **PAPER)
        add(spec)
    # the filtered coupling (doc/scheme.md 5.2.1) where the gas carries the
    # bed
    filtered = {"stressInterpolation": "filtered"}
    add(bed_spec(name="bed0.9Umf_filtered", group=g, U=0.9*U_MF,
                 cloud=filtered, what="bed at 0.9 U_mf, stressInterpolation "
                 "filtered, 120 s",
                 checks=[bed_balance, bed_surface, at_rest]))
    add(bed_spec(name="bed2vt_reflect_filtered", group=g, U=0.2,
                 endTime=100, writeInterval=10, cloud=filtered,
                 what="bed at 2 v_t, particles reflect, stressInterpolation "
                 "filtered, 100 s",
                 checks=[packed_at_outlet, packed_bed_pressure]))
    # ... and the conservative coupling
    add(bed_spec(name="bed0.9Umf_conservative", group=g, U=0.9*U_MF,
                 cloud=CONSERVATIVE, what="bed at 0.9 U_mf, "
                 "stressInterpolation conservative, dragVoidFraction "
                 "interpolated, 120 s",
                 checks=[bed_balance, bed_surface, at_rest, max_speed]))
    add(bed_spec(name="bed2vt_reflect_conservative", group=g, U=0.2,
                 endTime=100, writeInterval=10, cloud=CONSERVATIVE,
                 what="bed at 2 v_t, particles reflect, stressInterpolation "
                 "conservative, dragVoidFraction interpolated, 100 s",
                 checks=[packed_at_outlet, packed_bed_pressure]))


# The conservative coupling (doc/scheme.md 5.2.2) with the drag void
# fraction it is used with
CONSERVATIVE = {"stressInterpolation": "conservative",
                "dragVoidFraction": "interpolated"}

# The paper's scheme: the face force of [35] with the upwind void fraction
# of [33] (the default until the conservative coupling, doc/scheme.md 5.2)
PAPER = {"stressInterpolation": "face"}

# Collision damping and other settings on the hard cases (the rows
# "<name>_<tag>"): tag, description, cloudProperties entries, group.
# Another setting (e.g. a new default) is one more entry.
DAMPED = [
    ("face", "stressInterpolation face (the paper's scheme)", PAPER,
     "the paper's coupling"),
    ("damped", "damping relaxation (timeScale nonEquilibrium, e 0.9)",
     {"damping": {"type": "relaxation",
                  "timeScale": {"type": "nonEquilibrium", "e": 0.9}}},
     "damping"),
    ("filtered", "stressInterpolation filtered",
     {"stressInterpolation": "filtered"}, "filtered coupling"),
    ("conservative", "stressInterpolation conservative, dragVoidFraction "
     "interpolated", CONSERVATIVE, "conservative coupling"),
]


def damped_rows(add, tag, text, cloud, group="damping"):
    """The matrix's hard cases with the cloudProperties entries cloud: the
    largest time steps that hold without damping (problem 8 at dt 0.5, the
    dispersed slug at dt 0.4 on 25 and 250 cells), free fall onto the wall
    (D = 0), a single parcel, and the polydisperse problems 9 and 10 (the
    fronts, the separated beds and their rest)."""
    g = group

    def w(what):
        return "%s, %s" % (what, text)
    add(base_spec(name="sed_dt0.5_" + tag, group=g, cloud=cloud,
                  what=w("granular sedimentation, dt 0.5, to 60 s"), dt=0.5,
                  checks=sediment_checks()))
    add(slug_spec(name="slug_dt0.4_" + tag, group=g, cloud=cloud, dt=0.4,
                  what=w("dispersed slug 25 cells, dt 0.4"),
                  checks=[slug_velocity]))
    add(slug_spec(name="slug250_dt0.4_" + tag, group=g, cloud=cloud, dt=0.4,
                  cells=250, what=w("dispersed slug 250 cells, dt 0.4"),
                  checks=[slug_velocity_high_courant]))
    add(base_spec(name="D0_" + tag, group=g, cloud=cloud,
                  what=w("drag constant D = 0 (free fall onto the wall), 20 s"),
                  drag={"type": "constant", "D": 0.0}, endTime=20,
                  writeInterval=0.1,
                  checks=[free_fall, landed, at_rest, max_speed],
                  stopChecks=[free_fall]))
    add(base_spec(name="oneParcel_" + tag, group=g, cloud=cloud,
                  what=w("one parcel (1000 particles) in the column, 15 s"),
                  stress={"type": "none"}, endTime=15,
                  injection=[{"species": "particles", "nParcels": 1,
                              "start": 0.9, "end": 1.0, "nParticle": 1000}],
                  checks=[single_parcel]))
    add(binary_spec(name="binary_long_" + tag, group=g, cloud=cloud,
                    what=w("binary mixture (problem 9), dt 5e-4, 60 s"),
                    checks=[lambda c, s: static_bed(c, s, 0.1), at_rest,
                            max_speed, no_growth, binary_order]))
    add(binary_spec(name="binary_fronts_" + tag, group=g, cloud=cloud,
                    what=w("binary mixture (problem 9), 10 s, written every "
                           "0.05 s"), endTime=10, writeInterval=0.05,
                    checks=[binary_fronts]))
    for dt in (0.01, 0.05):
        add(tertiary_spec(name="tertiary_dt%g_%s" % (dt, tag), group=g,
                          cloud=cloud, dt=dt,
                          what=w("Davies case A (problem 10), dt %g, 100 s" % dt),
                          checks=[davies_clear_small]))
    add(tertiary_spec(name="tertiary_rest_" + tag, group=g, cloud=cloud,
                      what=w("Davies case A (problem 10), dt 0.01, 400 s"),
                      endTime=400, writeInterval=20,
                      checks=[davies_clear_small, at_rest, max_speed,
                              species_order]))


# ---------------------------------------------------------------------------
# Running and judging
# ---------------------------------------------------------------------------
def run_one(spec, root=SCRATCH):
    case = make_case(spec, root)
    rc, wall, log = run_solver(case, env=spec.get("env"))
    res = {"name": spec["name"], "group": spec["group"], "what": spec["what"],
           "dt": spec["dt"], "cells": spec["cells"], "rc": rc, "wall": wall,
           "case": case}
    res.update(log_stats(log))
    fatal = fatal_message(log)
    res["fatal"] = fatal
    ts = foamio.times(case)
    try:
        inv = invariants(case, spec, ts)
    except Exception as e:  # unreadable output is itself a failure
        inv = {"readable": (False, "output unreadable: %s" % e),
               "_stats": {}}
    res["stats"] = inv.pop("_stats")
    res["invariants"] = {k: {"ok": bool(v[0]), "text": v[1]}
                         for k, v in inv.items()}
    broken = [k for k, v in inv.items() if not v[0]]
    completed = rc == 0 and ts and abs(float(ts[-1]) - spec["endTime"]) \
        < 1e-6*max(1, spec["endTime"])
    if rc == 0 and completed and not broken:
        res["outcome"] = "holds"
    elif rc != 0 and fatal and not broken:
        res["outcome"] = "stops (FATAL)"
    elif rc != 0 and fatal:
        res["outcome"] = "stops (FATAL); FAIL before: " + ", ".join(broken)
    elif rc != 0:
        sig = {-8: " (SIGFPE)", -11: " (SIGSEGV)", -6: " (SIGABRT)",
               136: " (SIGFPE)", 139: " (SIGSEGV)", 134: " (SIGABRT)"}
        res["outcome"] = "FAIL: exit %d%s without FOAM FATAL" % (
            rc, sig.get(rc, ""))
        if broken:
            res["outcome"] += "; FAIL before: " + ", ".join(broken)
    else:
        res["outcome"] = "FAIL: " + ", ".join(broken or ["ended early"])
    res["analytic"] = []
    # a run that stopped is judged on its written times only by the checks
    # meant for that (stopChecks), e.g. the free fall before an impact;
    # unless it is expected to hold (spec "expect" "holds", as
    # tests/test_stability.py states it): then every check of the run is
    # made on what it wrote (a time it did not reach is not measurable)
    holds = spec.get("expect") == "holds"
    checks = spec["checks"] if rc == 0 or holds \
        else spec.get("stopChecks", [])
    if rc == 0 or fatal or holds:
        for c in checks:
            try:
                res["analytic"] += c(case, spec)
            except Exception as e:
                res["analytic"].append({"label": getattr(c, "__name__", "?"),
                                        "ok": False,
                                        "text": "check raised %r" % e})
    res["analyticOk"] = all(a["ok"] for a in res["analytic"])
    return res


def fmt_co(v):
    return "-" if v is None else "%.3g" % v


def solver_version():
    """git commit of the sources the solver was built from (+ dirty)."""
    def git(*a):
        return subprocess.run(["git", "-C", ROOT] + list(a),
                              stdout=subprocess.PIPE,
                              stderr=subprocess.DEVNULL,
                              universal_newlines=True).stdout.strip()
    head = git("rev-parse", "--short", "HEAD")
    dirty = git("status", "--porcelain", "--", "src", "applications")
    return head + (" + uncommitted changes in src/applications" if dirty
                   else "")


def markdown(results, total_wall):
    lines = [
        "# Stability matrix of mppicDenseFoam",
        "",
        "Solver built from %s." % solver_version(),
        "",
        "Generated by `validation/stability.py` (%d runs, %.0f s wall in "
        "total). Invariants checked at every written time: no nan/inf "
        "written, every parcel in [0, 1] m, 0 <= theta < alphaPacked "
        "(1 + packingTolerance) "
        "(< 1 without a stress model), sorted nParticle lists identical (particle "
        "number exact), gas mass to 1e-11. Co: largest parcel and acoustic "
        "(gas sound speed) Courant numbers of the run, from the log."
        % (len(results), total_wall),
        "",
        "| group | run | dt [s] | Co parcel | Co acoustic | outcome | "
        "theta max | gas mass drift | analytic | wall [s] |",
        "|---|---|---|---|---|---|---|---|---|---|"]
    for r in results:
        st = r["stats"]
        an = "; ".join(("" if a["ok"] else "**FAIL** ") + a["text"]
                       for a in r["analytic"]) or "-"
        out = r["outcome"]
        if r["fatal"]:
            out += ": " + r["fatal"][:160]
        if not out.startswith("holds") and not r["fatal"]:
            bad = [v["text"] for v in r["invariants"].values()
                   if not v["ok"]]
            out += " (" + "; ".join(bad) + ")"
        lines.append("| %s | %s: %s | %.4g | %s | %s | %s | %s | %s | %s | "
                     "%.1f |" % (
                         r["group"], r["name"], r["what"], r["dt"],
                         fmt_co(r["CoParcel"]), fmt_co(r["CoAcoustic"]),
                         out, "%.5g" % st["thetaMax"] if "thetaMax" in st
                         else "-",
                         "%.1e" % st["gasMassDrift"] if "gasMassDrift" in st
                         else "-", an, r["wall"]))
    n_hold = sum(r["outcome"] == "holds" for r in results)
    n_stop = sum(r["outcome"].startswith("stops") for r in results)
    n_fail = sum(r["outcome"].startswith("FAIL") for r in results)
    n_an = sum(not r["analyticOk"] for r in results)
    lines += ["", "%d hold, %d stop with FOAM FATAL, %d fail; %d with an "
              "analytic check outside its tolerance." % (n_hold, n_stop,
                                                         n_fail, n_an)]
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-j", type=int, default=min(2, os.cpu_count() or 1))
    ap.add_argument("only", nargs="*", help="run names containing these")
    args = ap.parse_args()
    specs = matrix()
    if args.only:
        specs = [s for s in specs if any(o in s["name"] for o in args.only)]
    t0 = time.time()
    # the longest runs first, so that the pool ends together
    order = sorted(range(len(specs)), key=lambda i: -specs[i]["endTime"]
                   / specs[i]["dt"]*sum(j["nParcels"] for j in
                                         specs[i]["injection"]))
    results = [None]*len(specs)
    with concurrent.futures.ThreadPoolExecutor(args.j) as pool:
        futs = {pool.submit(run_one, specs[i]): i for i in order}
        for f in concurrent.futures.as_completed(futs):
            i = futs[f]
            results[i] = f.result()
            r = results[i]
            print("%-16s %-14s %6.1f s  %s" % (r["name"], r["outcome"][:14],
                                               r["wall"],
                  "; ".join(a["text"] for a in r["analytic"])), flush=True)
    total = time.time() - t0
    os.makedirs(RESULTS, exist_ok=True)
    text = markdown(results, total)
    suffix = "" if not args.only else "_partial"
    with open(os.path.join(RESULTS, "stability%s.md" % suffix), "w") as f:
        f.write(text)
    with open(os.path.join(RESULTS, "stability%s.json" % suffix), "w") as f:
        json.dump({"totalWall": total, "runs": results}, f, indent=1,
                  default=float)
    print()
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
