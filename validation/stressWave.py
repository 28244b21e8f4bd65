#!/usr/bin/python3
"""Problem 6 of Andrews & O'Rourke (1996): the speed of a stress wave.

Runs tutorials/stressWave and its variants in scratch copies under
build/validation/stressWave/: 40 and 80 cells at dt 2e-3, 1e-2, 2e-2 s
(table 3), 160 cells at dt 2e-3 (the third resolution of doc/scheme.md 8.3), each with the
paper's gas (adiabatic, p_ref 1e6); the vacuum of Gidaspow's analysis
(equationOfState none) at 40/80/160 cells; and, as a sensitivity check, 4x
the parcels at 40 and 80 cells.

160 cells take 400 parcels (180/40/180 of 119,375 and 121,762.5 particles,
the same theta): the paper's 200 parcels are 1.25 per cell there, and the
hat weighting [23] then turns them into a +-0.008 (2 theta') ripple of theta
that hides the 0.004 step.

Measured from the written files only: the alpha.particles profiles that the
case's singleGraph function object samples at the cell centres every 0.02 s
(postProcessing/singleGraph), and the initial field (time directory 0, via
foamio). theta_0 is the initial theta away from the step and
theta' = 0.02 theta_0.
The two fronts are the outermost crossings of theta - theta_0 = theta'/4
(the half height of the two theta'/2 pulses the step splits into), linear
between cell centres; their separation s(t) (figure 6: "measured from
-theta'/4 to theta'/4", read as the theta'/4 levels of the left- and
right-running fronts) grows as s = 0.1 + 2 c_c t. The wave speed is half the
slope of a least-squares line through s(t) over 0.5 <= t <= 3 s: the pulses
have separated by 0.42 s and the fronts reach the walls at 3.8 s. The
samples are dense (0.02 s) because the interpolated level crossing wobbles
with the cell phase of the front (period dx/c_c = 0.1 s on 80 cells); 0.1 s
samples alias it.

Reference: c_c = sqrt(G(theta_0)/rho_s), G = P_s theta_cp/(theta_cp - theta_0)^2
([45], [46]) = 0.1183 m/s; paper 0.1176 m/s; doc/scheme.md 8.3 expects -1.8% (40
cells), -0.8% (80), -0.24% (160) at dt 2e-3.

Writes validation/results/stressWave.json, stressWave_profiles.png (figure
5), stressWave_separation.png (figure 6) and prints a markdown table.

Run: cd /work/main && . etc/bashrc && /usr/bin/python3 validation/stressWave.py
"""
import json
import os
import shutil
import subprocess
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
import driftflux  # noqa: E402
import foamio  # noqa: E402
from caselib import add_entries, set_entries  # noqa: E402

TUTORIAL = os.path.join(ROOT, "tutorials", "stressWave")
SCRATCH = os.path.join(ROOT, "build", "validation", "stressWave")
RESULTS = os.path.join(HERE, "results")

THETA0 = 0.2
STEP = 0.02             # theta' / theta_0
X_LO, X_HI = 0.45, 0.55  # the step
C_C = driftflux.stress_wave_speed(THETA0, 5.0, 0.7, 1000.0)
PAPER = 0.1176
EXPECTED_ERROR = {40: -0.018, 80: -0.008, 160: -0.0024}   # at dt 2e-3, doc/scheme.md 8.3
SAMPLE_INTERVAL = 0.02   # front measurement (singleGraph samples)
FIELD_INTERVAL = 0.5     # time directories
END_TIME = 3.0
FIT_WINDOW = (0.5, 3.0)

# (cells, dt, gas, parcel factor): gas "gas" = adiabatic p_ref 1e6 (paper),
# "vacuum" = equationOfState none (Gidaspow)
VARIANTS = ([(c, dt, "gas", 1) for c in (40, 80) for dt in (2e-3, 1e-2, 2e-2)]
            + [(160, 2e-3, "gas", 2)]
            + [(40, 2e-3, "vacuum", 1), (80, 2e-3, "vacuum", 1), (160, 2e-3, "vacuum", 2)]
            + [(40, 2e-3, "gas", 4), (80, 2e-3, "gas", 4)])


def case_name(cells, dt, gas="gas", factor=1):
    return "%dcells_dt%g_%s_%dparcels" % (cells, dt, gas, 200 * factor)


def case_label(cells, dt, gas="gas", factor=1):
    return "%d cells, dt %g s, %s, %d parcels" % (
        cells, dt, "gas p_ref 1e6" if gas == "gas" else "vacuum", 200 * factor)


# ---------------------------------------------------------------------------
# Running
# ---------------------------------------------------------------------------
def configure(case, cells, dt, gas="gas", factor=1, sample_interval=SAMPLE_INTERVAL,
              field_interval=FIELD_INTERVAL, end_time=END_TIME):
    """Set a fresh copy of the tutorial to a variant.

    The fronts are measured on the alpha.particles profiles that the case's
    singleGraph function object samples at every cell centre every
    sample_interval s (postProcessing/singleGraph/<t>/line_alpha.particles.xy);
    the time directories, every field_interval s, serve figure 5's t = 0 and
    the conservation checks. (A time directory holds 15 files: writing them
    every 0.02 s makes the runs slow to set up and clean on a busy disk.)
    """
    set_entries(os.path.join(case, "system", "blockMeshDict"), {"nCells": cells})
    set_entries(os.path.join(case, "system", "controlDict"),
                {"deltaT": "%.17g" % dt,
                 "writeInterval": "%.17g" % field_interval,
                 "endTime": "%.17g" % end_time})
    sg = os.path.join(case, "system", "singleGraph")
    set_entries(sg, {"writeControl": "runTime", "fields": "(alpha.particles)"})
    add_entries(sg, {"writeInterval": "%.17g" % sample_interval})
    if gas == "vacuum":
        set_entries(os.path.join(case, "constant", "gasProperties"),
                    {"equationOfState": {"type": "none"}})
    if factor != 1:
        # the tutorial's three sets: 90 parcels of 238750 particles below
        # and above the step, 20 of 243525 in it
        set_entries(os.path.join(case, "constant", "cloudProperties"), {
            "injection/%s/%s" % (s, k): v
            for s, n, np_ in (("lower", 90, 238750.0), ("middle", 20, 243525.0),
                              ("upper", 90, 238750.0))
            for k, v in (("nParcels", n * factor),
                         ("nParticle", "%.17g" % (np_ / factor)))})
    return case


def make_case(cells, dt, gas="gas", factor=1, root=SCRATCH, name=None, **kw):
    """Fresh copy of the tutorial with the variant's settings."""
    dst = os.path.join(root, name or case_name(cells, dt, gas, factor))
    shutil.rmtree(dst, ignore_errors=True)
    shutil.copytree(TUTORIAL, dst, ignore=shutil.ignore_patterns(
        "[0-9]*", "log.*", "postProcessing", "VTK", "polyMesh", "README*"))
    return configure(dst, cells, dt, gas, factor, **kw)


def run_case(case):
    """blockMesh + mppicDenseFoam; returns the solver's wall time [s]."""
    for app in ("blockMesh", "mppicDenseFoam"):
        t0 = time.time()
        p = subprocess.run([app, "-case", case], stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, universal_newlines=True)
        wall = time.time() - t0
        with open(os.path.join(case, "log." + app), "w") as f:
            f.write(p.stdout)
        if p.returncode != 0:
            raise RuntimeError("%s failed in %s:\n%s" % (app, case, p.stdout[-3000:]))
    return wall


# ---------------------------------------------------------------------------
# Measuring (from the written files only)
# ---------------------------------------------------------------------------
def profiles(case):
    """(times, x, theta[nt, ncells]): the initial field (time directory 0)
    and every profile sampled by singleGraph."""
    x0, th0 = foamio.profile(case, 0.0)
    base = os.path.join(case, "postProcessing", "singleGraph")
    ts, th = [0.0], [th0]
    for t in sorted(os.listdir(base), key=float):
        data = np.loadtxt(os.path.join(base, t, "line_alpha.particles.xy"))
        order = np.argsort(data[:, 0])
        if not np.allclose(data[order, 0], x0, rtol=0, atol=1e-9):
            raise ValueError("singleGraph points are not the cell centres in " + base)
        ts.append(float(t))
        th.append(data[order, 1])
    return np.array(ts), x0, np.array(th)


def reference_level(x, theta_initial):
    """theta_0 (initial theta away from the step) and theta' = 0.02 theta_0."""
    far = (x < X_LO - 0.05) | (x > X_HI + 0.05)
    theta0 = float(np.mean(theta_initial[far]))
    return theta0, STEP * theta0


def fronts(x, d, level):
    """Outermost crossings (left, right) of d = level, linear between cells."""
    xl = foamio.level_from_bottom(x, d, level)
    xr = foamio.level_from_top(x, d, level)
    if xl is None or xl == x[0] or xr == x[-1]:
        raise ValueError("a front has reached the wall cell")
    return xl, xr


def measure(case, window=FIT_WINDOW):
    """Separation history and wave speed of a run."""
    t, x, th = profiles(case)
    theta0, dtheta = reference_level(x, th[0])
    xl, xr = np.array([fronts(x, row - theta0, 0.25 * dtheta) for row in th]).T
    s = xr - xl
    m = (t >= window[0] - 1e-9) & (t <= window[1] + 1e-9)
    slope, intercept = np.polyfit(t[m], s[m], 1)
    m0 = t <= window[1] + 1e-9
    slope_all = np.polyfit(t[m0], s[m0], 1)[0]
    return {"t": t, "x": x, "theta": th, "theta0": theta0, "dtheta": dtheta,
            "left": xl, "right": xr, "separation": s,
            "speed": 0.5 * slope, "intercept": intercept,
            "speed_from_t0": 0.5 * slope_all,
            "asymmetry": float(np.max(np.abs(xl + xr - 1.0)))}


def analytic_profile(x, t, dtheta):
    """d'Alembert solution of the sharp step: two theta'/2 pulses at +-c_c t."""
    x = np.asarray(x)
    left = (x >= X_LO - C_C * t) & (x <= X_HI - C_C * t)
    right = (x >= X_LO + C_C * t) & (x <= X_HI + C_C * t)
    return 0.5 * dtheta * (left.astype(float) + right.astype(float))


# ---------------------------------------------------------------------------
# Table, plots
# ---------------------------------------------------------------------------
def row_for(cells, dt, gas, factor, m, wall):
    r = {"problem": "6 stress wave", "quantity": "stress wave speed c_c = slope/2 [m/s]",
         "case": case_label(cells, dt, gas, factor), "analytic": C_C, "paper": PAPER,
         "ours": m["speed"], "error": m["speed"] / C_C - 1.0, "wall_time": wall}
    if gas == "gas" and dt == 2e-3 and cells in EXPECTED_ERROR and (cells < 160) == (factor == 1):
        r["expected_error"] = EXPECTED_ERROR[cells]
    return r


def markdown(rows):
    lines = ["| case | analytic [m/s] | paper | ours [m/s] | error | scheme.md 8.3 | wall [s] |",
             "|---|---|---|---|---|---|---|"]
    for r in rows:
        exp = r.get("expected_error")
        lines.append("| %s | %.6g | %g | %.6g | %+.2f%% | %s | %.2f |" % (
            r["case"], r["analytic"], r["paper"], r["ours"], 100 * r["error"],
            "" if exp is None else "%+.2f%%" % (100 * exp), r["wall_time"]))
    return "\n".join(lines)


def plot_profiles(runs, path, times=(0.0, 0.5, 1.0, 2.0, 3.0)):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(len(times), 1, figsize=(8, 1.9 * len(times)), sharex=True)
    xf = np.linspace(0, 1, 2001)
    for ax, tt in zip(axes, times):
        for (label, m), colour in zip(runs, ("C0", "C1", "C2")):
            i = int(np.argmin(np.abs(m["t"] - tt)))
            ax.plot(m["x"], m["theta"][i] - m["theta0"], "-o", ms=2, lw=1, color=colour,
                    label=label)
        dth = runs[0][1]["dtheta"]
        ax.plot(xf, analytic_profile(xf, tt, dth), "k-", lw=0.8,
                label="analytic, c_c = %.4f m/s" % C_C)
        for lev in (0.25, -0.25):
            ax.axhline(lev * dth, color="0.6", ls=":", lw=0.7)
        ax.set_ylabel("theta - theta_0")
        ax.text(0.01, 0.8, "t = %g s" % tt, transform=ax.transAxes)
        ax.set_ylim(-0.35 * dth, 1.1 * dth)
    axes[0].legend(fontsize=7, loc="upper right")
    axes[-1].set_xlabel("x [m]")
    fig.suptitle("Stress wave (problem 6): theta - theta_0 (theta' = 0.004), cf. figure 5;"
                 " dotted: +-theta'/4", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_separation(results, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(2, 2, figsize=(11, 7), sharex=True,
                             gridspec_kw={"height_ratios": (3, 2)})
    tt = np.linspace(0, END_TIME, 50)
    groups = (
        ("dt 2e-3 s: cells", [(40, 2e-3, "gas", 1), (80, 2e-3, "gas", 1), (160, 2e-3, "gas", 2)]),
        ("time step (40 and 80 cells)", [(c, dt, "gas", 1) for c in (40, 80)
                                         for dt in (2e-3, 1e-2, 2e-2)]),
    )
    for col, (title, keys) in enumerate(groups):
        top, bottom = axes[0, col], axes[1, col]
        top.plot(tt, 0.1 + 2 * C_C * tt, "k-", lw=1.2,
                 label="analytic 0.1 + 2 c_c t, c_c = %.4f" % C_C)
        bottom.axhline(0, color="k", lw=1.2)
        for k in keys:
            m = results[k]
            lab = "%s: c = %.4f (%+.2f%%)" % (case_label(*k).split(", gas")[0],
                                              m["speed"], 100 * (m["speed"] / C_C - 1))
            line, = top.plot(m["t"], m["separation"], ".", ms=3, label=lab)
            bottom.plot(m["t"], 1e3 * (m["separation"] - 0.1 - 2 * C_C * m["t"]), ".", ms=3,
                        color=line.get_color())
            bottom.plot(tt, 1e3 * (m["intercept"] + 2 * m["speed"] * tt - 0.1 - 2 * C_C * tt),
                        "-", lw=0.7, color=line.get_color())
        for ax in (top, bottom):
            ax.axvspan(*FIT_WINDOW, color="0.92", zorder=0)
        top.set_ylabel("front separation at theta'/4 [m]")
        bottom.set_ylabel("minus analytic [mm]")
        bottom.set_xlabel("t [s]")
        top.set_title(title, fontsize=10)
        top.legend(fontsize=7)
    fig.suptitle("Stress wave: spread of the fronts, cf. figure 6 (shaded: fit window;"
                 " lines in the lower panels: the fits)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main():
    t_start = time.time()
    os.makedirs(RESULTS, exist_ok=True)
    os.makedirs(SCRATCH, exist_ok=True)
    rows, results = [], {}
    for key in VARIANTS:
        case = make_case(*key)
        wall = run_case(case)
        m = measure(case)
        results[key] = m
        rows.append(row_for(*key, m, wall))
        print("%-40s c = %.5f m/s (%+.2f%%; fit from t = 0: %+.2f%%), theta_0 %.6f, "
              "asymmetry %.1e m, solver %.2f s"
              % (case_name(*key), m["speed"], 100 * (m["speed"] / C_C - 1),
                 100 * (m["speed_from_t0"] / C_C - 1), m["theta0"], m["asymmetry"], wall),
              flush=True)
    with open(os.path.join(RESULTS, "stressWave.json"), "w") as f:
        json.dump(rows, f, indent=1)
    plot_profiles([(case_label(c, 2e-3).split(", gas")[0], results[(c, 2e-3, "gas", 1)])
                   for c in (40, 80)], os.path.join(RESULTS, "stressWave_profiles.png"))
    plot_separation(results, os.path.join(RESULTS, "stressWave_separation.png"))
    print("\n## Problem 6, stress wave speed (c_c = %.5f m/s; fit over %g-%g s)\n"
          % ((C_C,) + FIT_WINDOW))
    print(markdown(rows))
    print("\nTotal %.1f s; results in %s" % (time.time() - t_start, RESULTS))


if __name__ == "__main__":
    main()
