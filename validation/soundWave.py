#!/usr/bin/python3
"""Problem 5 of Andrews & O'Rourke (1996): the speed of sound in a mixture.

Runs tutorials/soundWave and its variants (40 and 80 cells; time steps 3e-3,
1.5e-3, 7.5e-4, 3.75e-4 s) in scratch copies under
build/validation/soundWave/, and measures from the written files only
(postProcessing/probes/0/p, the time directories):

- the period T of the probed wall pressure: the zero crossings of
  p - p_ref, interpolated linearly between time steps, fitted by a straight
  line t_k = t_0 + k T/2;
- the mixture sound speed, c = lambda/T with lambda = 2 L (the initial
  u = 0.02 sin(pi x/L) is the half-wavelength standing mode), and the speed
  that the backward-Euler dispersion relation maps T back to;
- the damping per period: successive extrema of the same sign (one period
  apart), each from a parabola through the three samples about it, ratio of
  their magnitudes (geometric mean over the extrema above 1% of the first).

References (validation/driftflux.py): c_m = 29.52 m/s (Wallis with gas
inertia; [43] drops it: 29.58), continuous period 2L/c_m = 0.06775 s. The
scheme is backward Euler in time on a staggered grid, so a standing mode of
wavenumber k = pi/L is the discrete solution

    w^n = w^0 z^n,   z = 1/(1 + i a),   a = 2 C sin(psi/2),
    C = c dt/dx,     psi = k dx = 2 pi dx/lambda,

i.e. period 2 pi dt/atan(a) and amplification |z| = 1/sqrt(1 + a^2) per
step ([44]); with u(x, 0) = U sin(kx), p'(x, 0) = 0:

    p'_i^n = -rho_m c U |z|^n sin(n atan a) cos(k x_i),  rho_m = eps rho_G + theta rho_s.

Writes validation/results/soundWave.json, soundWave_pressure.png (figure 3
of the paper) and soundWave_speed.png, and prints a markdown table.

Run: cd /work/main && . etc/bashrc && /usr/bin/python3 validation/soundWave.py
"""
import json
import math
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
from caselib import set_entries  # noqa: E402

TUTORIAL = os.path.join(ROOT, "tutorials", "soundWave")
SCRATCH = os.path.join(ROOT, "build", "validation", "soundWave")
RESULTS = os.path.join(HERE, "results")

# Problem parameters (the tutorial's dictionaries; doc/scheme.md section 8.2)
L = 1.0                 # column length [m]
WAVELENGTH = 2.0 * L    # half-wavelength mode
THETA = 0.2
RHO_S = 1000.0
RHO_G = 1.0
P_REF = 1.0e5
U0 = 0.02               # velocity amplitude [m/s]
C_M = driftflux.mixture_sound_speed(THETA, P_REF, RHO_G, RHO_S, 1.4, gas_inertia=True)
C_43 = driftflux.mixture_sound_speed(THETA, P_REF, RHO_G, RHO_S, 1.4)
RHO_M = (1.0 - THETA) * RHO_G + THETA * RHO_S
X_PROBE_MID = 0.2501    # second probe: just above the face at 0.25 m

# The paper's measured values (section 5, figure 3)
PAPER = {"period": 0.0677, "speed": 29.51, "damping": 0.4135}

# (cells, dt): the paper's four settings, then smaller steps towards dt -> 0
VARIANTS = [(40, 3e-3), (40, 1.5e-3), (80, 3e-3), (80, 1.5e-3),
            (40, 7.5e-4), (40, 3.75e-4), (80, 7.5e-4), (80, 3.75e-4)]
TUTORIAL_CASE = (40, 3e-3)


def case_name(cells, dt):
    return "%dcells_dt%g" % (cells, dt)


# ---------------------------------------------------------------------------
# Running
# ---------------------------------------------------------------------------
def set_probes(case, cells):
    """Probe the wall cell centre (dx/2) and x = 0.2501 m."""
    set_entries(os.path.join(case, "system", "probes"),
                {"probeLocations": ((0.5, 0.5 * L / cells, 0.5),
                                    (0.5, X_PROBE_MID, 0.5))})


def make_case(cells, dt, root=SCRATCH, name=None):
    """Fresh copy of the tutorial with cells and dt set; returns its path."""
    dst = os.path.join(root, name or case_name(cells, dt))
    shutil.rmtree(dst, ignore_errors=True)
    shutil.copytree(TUTORIAL, dst, ignore=shutil.ignore_patterns(
        "[0-9]*", "log.*", "postProcessing", "VTK", "polyMesh", "README*"))
    set_entries(os.path.join(dst, "system", "blockMeshDict"), {"nCells": cells})
    set_entries(os.path.join(dst, "system", "controlDict"), {"deltaT": "%.17g" % dt})
    set_probes(dst, cells)
    return dst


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
def pressure_history(case, probe=0):
    """(t, p - p_ref) at a probe, with the written initial state at t = 0."""
    t, p, _ = foamio.probes(case)
    first = foamio.times(case)[0]
    p0 = foamio.read_field(os.path.join(case, first, "p"))
    # uniform at t = 0 (the gas starts at p_ref): any cell is the probe cell
    p0 = float(np.atleast_1d(p0)[0])
    return np.concatenate(([float(first)], t)), np.concatenate(([p0], p[:, probe])) - P_REF


def zero_crossings(t, y):
    """Times of sign changes of y, linear between samples (t = 0 excluded)."""
    out = []
    for j in range(1, len(y) - 1):
        if y[j] == 0.0:
            out.append(t[j])
        elif y[j] * y[j + 1] < 0.0:
            out.append(t[j] + (t[j + 1] - t[j]) * y[j] / (y[j] - y[j + 1]))
    return np.array(out)


def extrema(t, y, crossings):
    """(times, values) of the extremum of each half cycle (between crossings,
    the first from t = 0), from a parabola through the 3 samples about it."""
    edges = np.concatenate(([t[0]], crossings))
    ts, vs = [], []
    for a, b in zip(edges[:-1], edges[1:]):
        idx = np.where((t > a) & (t < b))[0]
        if idx.size == 0:
            continue
        j = idx[np.argmax(np.abs(y[idx]))]
        if j == 0 or j == len(y) - 1:
            continue
        y0, y1, y2 = y[j - 1], y[j], y[j + 1]
        den = y0 - 2 * y1 + y2
        s = 0.5 * (y0 - y2) / den if den != 0 else 0.0
        h = t[j + 1] - t[j]
        ts.append(t[j] + s * h)
        vs.append(y1 - 0.25 * (y0 - y2) * s)
    return np.array(ts), np.array(vs)


def measure(case, probe=0, threshold=0.01):
    """Period, speeds and damping of the probed pressure history.

    Only half cycles whose extremum is above ``threshold`` times the first
    one are used: late in the run the signal is a few Pa on 1e5 Pa and the
    second-order (nonlinear) pressure level would start to shift crossings.
    """
    t, y = pressure_history(case, probe)
    zc = zero_crossings(t, y)
    te, ve = extrema(t, y, zc)
    keep = np.abs(ve) >= threshold * abs(ve[0])
    nkeep = int(np.argmin(keep)) if not keep.all() else len(ve)
    te, ve = te[:nkeep], ve[:nkeep]
    zc = zc[:nkeep]  # the crossings that close the kept half cycles
    k = np.arange(len(zc))
    half, _ = np.polyfit(k, zc, 1)
    period = 2.0 * half
    ratios = np.abs(ve[2:]) / np.abs(ve[:-2])
    return {
        "period": period,
        "speed": WAVELENGTH / period,
        "damping": float(np.exp(np.mean(np.log(ratios)))),
        "damping_first": float(ratios[0]),
        "ratios": ratios.tolist(),
        "crossings": zc.tolist(),
        "extrema_t": te.tolist(),
        "extrema_p": ve.tolist(),
    }


def speed_from_discrete_period(period, dt, dx):
    """Invert the backward-Euler relation T = 2 pi dt/atan(2 C sin(psi/2))."""
    a = math.tan(2.0 * math.pi * dt / period)
    psi = 2.0 * math.pi * dx / WAVELENGTH
    return a / (2.0 * math.sin(psi / 2.0)) * dx / dt


def discrete_solution(t, dt, dx, x, c=C_M):
    """p' of the backward-Euler standing mode at times t (multiples of dt)."""
    a = 2.0 * (c * dt / dx) * math.sin(math.pi * dx / WAVELENGTH)
    n = np.rint(np.asarray(t) / dt)
    z = 1.0 / math.sqrt(1.0 + a * a)
    return (-RHO_M * c * U0 * z ** n * np.sin(n * math.atan(a))
            * math.cos(2.0 * math.pi * x / WAVELENGTH))


def continuous_solution(t, x, c=C_M):
    """p' of the undamped continuous standing mode."""
    w = 2.0 * math.pi * c / WAVELENGTH
    return -RHO_M * c * U0 * np.sin(w * np.asarray(t)) * math.cos(2.0 * math.pi * x / WAVELENGTH)


def probe_cell_centre(x, cells):
    """Centre of the cell holding axial position x (uniform grid)."""
    dx = L / cells
    return (math.floor(x / dx) + 0.5) * dx


# ---------------------------------------------------------------------------
# Table, plots
# ---------------------------------------------------------------------------
def rows_for(cells, dt, m, wall):
    dx = L / cells
    case = "%d cells, dt %g s" % (cells, dt)
    per = driftflux.backward_euler_period(C_M, dt, dx, WAVELENGTH)
    damp = driftflux.damping_per_period(C_M, dt, dx, WAVELENGTH)
    c_inv = speed_from_discrete_period(m["period"], dt, dx)
    out = []

    def add(q, analytic, paper, ours):
        out.append({"problem": "5 sound speed", "quantity": q, "case": case,
                    "analytic": analytic, "paper": paper, "ours": ours,
                    "error": ours / analytic - 1.0, "wall_time": wall})

    add("period [s] (vs backward-Euler discrete period)", per, PAPER["period"], m["period"])
    add("speed 2L/T [m/s] (vs c_m 29.52)", C_M, PAPER["speed"], m["speed"])
    add("speed from T via backward-Euler dispersion [m/s]", C_M, None, c_inv)
    add("damping per period (vs |z|^(T/dt), [44])", damp, PAPER["damping"], m["damping"])
    return out


def markdown(rows):
    lines = ["| case | quantity | analytic | paper | ours | error | wall [s] |",
             "|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append("| %s | %s | %.6g | %s | %.6g | %+.3f%% | %.2f |" % (
            r["case"], r["quantity"], r["analytic"],
            "" if r["paper"] is None else "%g" % r["paper"], r["ours"],
            100 * r["error"], r["wall_time"]))
    return "\n".join(lines)


def plot_pressure(cases, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(len(cases), 1, figsize=(8, 3.2 * len(cases)), sharex=True)
    axes = np.atleast_1d(axes)
    for ax, (cells, dt, case) in zip(axes, cases):
        dx = L / cells
        _, _, locs = foamio.probes(case)
        for probe, colour in ((0, "C0"), (1, "C1")):
            t, y = pressure_history(case, probe)
            xp = probe_cell_centre(locs[probe][1], cells)
            tt = np.linspace(0, t[-1], 2000)
            ax.plot(tt, continuous_solution(tt, xp), ":", lw=0.8, color=colour,
                    label="undamped, c_m = %.2f m/s, x = %.4g m" % (C_M, xp))
            ax.plot(t, discrete_solution(t, dt, dx, xp), "o", ms=3.5, mfc="none",
                    mec="k", mew=0.6,
                    label="backward-Euler mode (analytic)" if probe == 0 else None)
            ax.plot(t, y, "-", color=colour, lw=1.3, zorder=3,
                    label="mppicDenseFoam, cell at x = %.4g m" % xp)
        ax.axhline(0, color="0.5", lw=0.5)
        ax.set_ylabel("p - p_ref [Pa]")
        ax.set_title("%d cells, dt = %g s (acoustic Courant %.2f)" % (cells, dt, C_M * dt / dx))
        ax.legend(fontsize=7, loc="upper right")
    axes[-1].set_xlabel("t [s]")
    fig.suptitle("Sound wave (problem 5): pressure history, cf. figure 3")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_speed(results, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4))
    dts = np.geomspace(2e-4, 4e-3, 100)
    for cells, colour in ((40, "C0"), (80, "C1")):
        pts = sorted((dt, m["speed"]) for (c, dt), m in results.items() if c == cells)
        ax.plot([p[0] for p in pts], [p[1] for p in pts], "o", color=colour,
                label="%d cells, measured 2L/T" % cells)
        ax.plot(dts, [WAVELENGTH / driftflux.backward_euler_period(C_M, d, L / cells, WAVELENGTH)
                      for d in dts], "-", color=colour, lw=0.8,
                label="%d cells, backward-Euler prediction" % cells)
    ax.axhline(C_M, color="k", ls="--", lw=0.8, label="c_m = %.2f m/s (gas inertia)" % C_M)
    ax.axhline(C_43, color="k", ls=":", lw=0.8, label="[43]: %.2f m/s" % C_43)
    ax.axhline(PAPER["speed"], color="r", ls="-.", lw=0.8, label="paper: %.2f m/s" % PAPER["speed"])
    ax.set_xscale("log")
    ax.set_ylim(28.2, 29.7)
    ax.set_xlabel("dt [s]")
    ax.set_ylabel("sound speed [m/s]")
    ax.set_title("Sound wave: speed 2L/T converges to c_m as dt -> 0")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main():
    t_start = time.time()
    os.makedirs(RESULTS, exist_ok=True)
    os.makedirs(SCRATCH, exist_ok=True)
    rows, results, cases = [], {}, {}
    for cells, dt in VARIANTS:
        case = make_case(cells, dt)
        wall = run_case(case)
        m = measure(case)
        results[(cells, dt)] = m
        cases[(cells, dt)] = case
        rows += rows_for(cells, dt, m, wall)
        m1 = measure(case, probe=1)
        print("%-20s T = %.6f s (probe at 0.25 m: %.6f), c = %.4f m/s, "
              "damping %.4f (first ratio %.4f), %d crossings, solver %.2f s"
              % (case_name(cells, dt), m["period"], m1["period"], m["speed"],
                 m["damping"], m["damping_first"], len(m["crossings"]), wall),
              flush=True)
    with open(os.path.join(RESULTS, "soundWave.json"), "w") as f:
        json.dump(rows, f, indent=1)
    plot_pressure([(c, d, cases[(c, d)]) for c, d in ((40, 3e-3), (80, 1.5e-3))],
                  os.path.join(RESULTS, "soundWave_pressure.png"))
    plot_speed(results, os.path.join(RESULTS, "soundWave_speed.png"))
    print("\n## Problem 5, sound speed (c_m = %.4f m/s with gas inertia, [43] %.4f m/s)\n"
          % (C_M, C_43))
    print(markdown(rows))
    print("\nTotal %.1f s; results in %s" % (time.time() - t_start, RESULTS))


if __name__ == "__main__":
    main()
