"""Validation of problem 9, separation of a binary mixture (paper section 9).

Run:  . etc/bashrc && /usr/bin/python3 validation/binarySeparation.py

Runs tutorials/binarySeparation twice in scratch copies under
build/validation/binarySeparation/ (both runs are the tutorial's setup; only
the write times differ):

- ``fronts``: 0-10 s, fields written every 0.05 s, for the front speeds;
- ``full``:   0-30 s, written every 1 s (the tutorial as shipped), for the
  profiles of figure 12 and the separated layers at 30 s.

Everything is measured from the written fields alone (alpha.small,
alpha.large, alpha.particles, the parcels' U in lagrangian/), never from
the solver's internals, and compared with validation/driftflux.py:

- large foot: the lower edge of alpha.large is a rarefaction fan whose level
  theta moves at the characteristic speed lambda(theta) of the large-only
  fan (self-similar, so every level moves at a constant speed); the level
  speeds at theta = 0.015 .. 0.03 are each compared with lambda(theta) and
  extrapolated linearly to theta -> 0, the free-fall foot (0.3996 m/s);
  also on 100 and 200 cells (500 and 1000 parcels per species);
- large top edge (small-only zone / mixture): alpha.large = 0.05, half the
  mixture value (0.1549 m/s);
- clear / small interface: alpha.small = 0.0648, half the small-only zone
  value (0.0524 m/s);
- small-only zone theta: mean alpha.small on the cells between the two top
  interfaces, two cells clear of each (0.1296);
- small particles' velocity inside the mixture (scheme.md 8.6's "0.022"; not an
  interface): mean U of the small parcels in the cells where both species
  hold their mixture value;
- at 30 s: layers separated, large below small (centroids, overlap), their
  0.35 levels against the static bed of problem 8 (the two species share
  density, so the total profile is the single-species static bed of volume
  0.1 m3/m2), the bed at rest.

Writes validation/results/binarySeparation.json and PNG plots, and prints a
markdown table.  Takes about 20 s.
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
from caselib import get_entry, set_entries, solver_time  # noqa: E402

SCRATCH = os.path.join(ROOT, "build", "validation", "binarySeparation")
RESULTS = os.path.join(HERE, "results")
TUTORIAL = os.path.join(ROOT, "tutorials", "binarySeparation")

MEDIUM = driftflux.PROBLEMS_5_9           # rho_G/rho_s kept (exact)
THETA0 = (0.1, 0.1)                       # small, large
RADII = (driftflux.R_SMALL_5_9, driftflux.R_LARGE_9)
X_LO, X_HI = 0.5, 1.0

# Time windows of the fits [s], from the drift-flux solution:
# - the large foot reaches the wall at 0.5/0.3996 = 1.25 s; from 0.3 s the
#   fan is more than two cells wide, so the one-cell smoothing of the hat
#   weights shifts each level by a constant, not its speed;
# - the large top edge (1 - 0.155 t) meets the rising corner of the bottom
#   fans (0.5 + 0.0173 t) at 2.9 s; 2.0 s leaves 0.15 m (7 cells);
# - the clear/small interface is formed (the small-only zone three cells
#   wide) by 1 s and keeps its speed until the bed reaches it (> 10 s).
# - foot levels: one large parcel adds theta 0.01 to a 0.02 m cell (5970 x
#   3.35e-8 m3 / 0.02 m3), so levels below about 1.5 parcels follow single
#   parcels (tried: theta 0.005 runs 3.7% ahead of lambda at every
#   resolution); the highest stays clear of the fan's top corner at 0.0456,
#   which the hat weights round over one cell
FOOT_WINDOW = (0.3, 1.0)
FOOT_LEVELS = (0.015, 0.02, 0.025, 0.03)
TOP_WINDOW = (0.3, 2.0)
CLEAR_WINDOW = (1.0, 10.0)
ZONE_WINDOW = (1.5, 2.5)


# --------------------------------------------------------------------------
# Running the case
# --------------------------------------------------------------------------
def prepare(dst, end_time=None, write_interval=None, tutorial=TUTORIAL):
    """Fresh copy of the tutorial in dst with the write times changed."""
    shutil.rmtree(dst, ignore_errors=True)
    shutil.copytree(tutorial, dst, ignore=shutil.ignore_patterns(
        "[0-9]*", "log.*", "postProcessing", "VTK", "polyMesh"))
    times = {}
    if end_time is not None:
        times["endTime"] = end_time
    if write_interval is not None:
        times["writeInterval"] = write_interval
    if times:
        set_entries(os.path.join(dst, "system", "controlDict"), times)
    return dst


def refine(case, cells, parcels):
    """Set the number of cells and of parcels per species (same particle
    volume: nParticle scaled by 250/parcels)."""
    set_entries(os.path.join(case, "system", "blockMeshDict"), {"nCells": cells})
    path = os.path.join(case, "constant", "cloudProperties")
    new = {}
    for s in ("small", "large"):
        k = "injection/%s/" % s
        if int(get_entry(path, k + "nParcels")) != 250:
            raise ValueError("%s: %snParcels is not the tutorial's 250"
                             % (path, k))
        new[k + "nParcels"] = parcels
        new[k + "nParticle"] = "%.10g" % (float(get_entry(path, k + "nParticle"))
                                         *250/parcels)
    set_entries(path, new)
    return case


def start(case, app):
    log = open(os.path.join(case, "log." + app), "w")
    return subprocess.Popen([app], cwd=case, stdout=log,
                            stderr=subprocess.STDOUT)


def run_cases(cases):
    """blockMesh then mppicDenseFoam in every case, in parallel; wall time
    of each solver run [s]."""
    for c in cases:
        if start(c, "blockMesh").wait():
            raise RuntimeError("blockMesh failed in " + c)
    t0 = time.time()
    procs = [(c, start(c, "mppicDenseFoam")) for c in cases]
    walls = {}
    for c, p in procs:
        if p.wait():
            raise RuntimeError("mppicDenseFoam failed in %s (see log)" % c)
        walls[c] = time.time() - t0
    return walls


def fit_speed(ts, xs):
    """Least-squares slope of x(t) [m/s] and the rms residual [m]."""
    ts, xs = np.asarray(ts), np.asarray(xs)
    a, b = np.polyfit(ts, xs, 1)
    return float(a), float(np.sqrt(np.mean((xs - (a*ts + b))**2)))


def times_in(case, window):
    return [t for t in map(float, foamio.times(case))
            if window[0] - 1e-9 <= t <= window[1] + 1e-9]


def front_track(case, field, level, window, edge="top"):
    """(times, positions) of a theta level of a field over a time window."""
    ts, xs = [], []
    for t in times_in(case, window):
        x, v = foamio.profile(case, t, field)
        find = foamio.level_from_top if edge == "top" else foamio.level_from_bottom
        p = find(x, v, level)
        if p is not None:
            ts.append(t)
            xs.append(p)
    return np.array(ts), np.array(xs)


def large_fan_speed(theta, medium=MEDIUM):
    """lambda(theta) of the large-only fan at the foot (signed, x up)."""
    bot = driftflux.bottom_waves(THETA0, RADII, medium)
    fan = bot.fans[0]
    th = fan.states[:, fan.added]
    return float(np.interp(theta, th, fan.lam))


def measure_fronts(case, ref):
    """Front speeds (positive = falling) of a run written densely."""
    out = {}
    # Large foot: level speeds against lambda(level), extrapolated to 0
    lv, sp, lam = [], [], []
    for level in FOOT_LEVELS:
        ts, xs = front_track(case, "alpha.large", level, FOOT_WINDOW, "bottom")
        s, _ = fit_speed(ts, xs)
        lv.append(level)
        sp.append(-s)
        lam.append(-large_fan_speed(level))
    c = np.polyfit(lv, sp, 1)
    out["foot_levels"] = lv
    out["foot_level_speeds"] = sp
    out["foot_level_lambda"] = lam
    out["large_foot_speed"] = float(c[1])
    # Large top edge
    ts, xs = front_track(case, "alpha.large", 0.5*THETA0[1], TOP_WINDOW)
    s, r = fit_speed(ts, xs)
    out["large_top_edge_speed"], out["large_top_edge_rms"] = -s, r
    out["large_top_edge_track"] = (ts.tolist(), xs.tolist())
    # Clear/small interface
    ts, xs = front_track(case, "alpha.small", 0.5*ref["small_zone_theta"],
                         CLEAR_WINDOW)
    s, r = fit_speed(ts, xs)
    out["clear_small_speed"], out["clear_small_rms"] = -s, r
    out["clear_small_track"] = (ts.tolist(), xs.tolist())
    # Small-only zone: cells two cells clear of both top interfaces
    vals = []
    for t in times_in(case, ZONE_WINDOW):
        x, s_ = foamio.profile(case, t, "alpha.small")
        _, l_ = foamio.profile(case, t, "alpha.large")
        dx = x[1] - x[0]
        lo = foamio.level_from_top(x, l_, 0.5*THETA0[1]) + 2*dx
        hi = foamio.level_from_top(x, s_, 0.5*ref["small_zone_theta"]) - 2*dx
        sel = (x > lo) & (x < hi)
        vals.extend(s_[sel].tolist())
    out["small_zone_theta"] = float(np.mean(vals))
    out["small_zone_theta_std"] = float(np.std(vals))
    out["small_zone_cells"] = len(vals)
    # Small parcels inside the mixture (0.022, doc/scheme.md 8.6): parcels in cells
    # where both species are within 2% of 0.1, window TOP_WINDOW
    vs = []
    for t in times_in(case, (0.5, 2.0)):
        x, s_ = foamio.profile(case, t, "alpha.small")
        _, l_ = foamio.profile(case, t, "alpha.large")
        dx = x[1] - x[0]
        mix = (np.abs(s_ - 0.1) < 2e-3) & (np.abs(l_ - 0.1) < 2e-3)
        p = foamio.parcels(case, t)
        cell = np.clip((p["axialPosition"]/dx).astype(int), 0, x.size - 1)
        small = p["d"] < 3e-3
        sel = small & mix[cell]
        vs.extend((-p["U"][sel, 1]).tolist())
    out["small_in_mixture_speed"] = float(np.mean(vs))
    out["small_in_mixture_parcels"] = len(vs)
    return out


def measure_final(case, t=30.0):
    """Separated layers at t: levels, centroids, overlap, rest."""
    x, s = foamio.profile(case, t, "alpha.small")
    _, l = foamio.profile(case, t, "alpha.large")
    _, a = foamio.profile(case, t, "alpha.particles")
    dx = x[1] - x[0]
    out = {
        "large_centroid": foamio.centroid(x, l),
        "small_centroid": foamio.centroid(x, s),
        # the part of the smaller species' volume sharing cells with the
        # other one: 0 for separated layers (one cell of overlap at the
        # interface is the grid's resolution)
        "overlap": float(np.minimum(s, l).sum()/min(s.sum(), l.sum())),
        "large_top_level": foamio.level_from_top(x, l, 0.35),
        "small_bottom_level": foamio.level_from_bottom(x, s, 0.35),
        "small_top_level": foamio.level_from_top(x, s, 0.35),
        "total_top_level": foamio.level_from_top(x, a, 0.35),
        "wall_theta": float(a[0]),
        "max_theta": float(a.max()),
        "small_volume": float(s.sum()*dx),
        "large_volume": float(l.sum()*dx),
    }
    p = foamio.parcels(case, t)
    v = np.abs(p["U"][:, 1])
    out["max_parcel_speed"] = float(v.max())
    # with P_s > 0 a lone parcel can hover above a bed top (doc/scheme.md 7.2):
    # "at rest" is judged on the parcels inside the bed
    inside = p["axialPosition"] < out["total_top_level"]
    out["max_bed_parcel_speed"] = float(v[inside].max())
    out["parcels_above_bed"] = int((~inside).sum())
    return out


def grid_average(profile, ncells, nsub=200):
    """Cell values theta_i = (1/dx) int theta(x) S_i(x) dx of a continuous
    profile with the solver's hat weights on a uniform 1 m column: hats
    between cell centres, the half cell at each wall folded into the wall
    cell (doc/scheme.md 4.1), i.e. what parcels sampling the profile give."""
    dx = 1.0/ncells
    xc = (np.arange(ncells) + 0.5)*dx
    xs = (np.arange(ncells*nsub) + 0.5)*dx/nsub
    th = profile(xs)
    pos = np.clip((xs - xc[0])/dx, 0.0, ncells - 1.0)
    i = np.minimum(pos.astype(int), ncells - 2)
    w = pos - i
    out = np.zeros(ncells)
    np.add.at(out, i, th*(1 - w))
    np.add.at(out, i + 1, th*w)
    return xc, out/nsub


def static_bed_references(ncells=50):
    """Reference state of the separated bed at rest: the static bed of
    problem 8 with total volume 0.1 m3/m2 (both species have the same
    density and share the solids stress), the large particles' 0.05 below
    the small ones'.  Levels both of the continuous profile and of its
    average on the grid (``_grid``), measured like the fields."""
    xs = np.linspace(0.0, 0.4, 40001)
    th = driftflux.static_bed_profile(xs, 0.1, medium=MEDIUM)
    cum = np.concatenate(([0.0], np.cumsum(0.5*(th[1:] + th[:-1])*np.diff(xs))))
    h = float(np.interp(0.05, cum, xs))

    def bed(x):
        return np.interp(x, xs, th, right=0.0)

    ref = {
        "wall_theta": driftflux.static_bed_wall_theta(0.1, medium=MEDIUM),
        "total_top_level": driftflux.static_bed_level_height(0.35, 0.1, medium=MEDIUM),
        "large_small_interface": h,
    }
    x, l = grid_average(lambda x: np.where(x < h, bed(x), 0.0), ncells)
    _, s = grid_average(lambda x: np.where(x >= h, bed(x), 0.0), ncells)
    a = l + s
    ref["wall_theta_grid"] = float(a[0])
    ref["total_top_level_grid"] = foamio.level_from_top(x, a, 0.35)
    ref["large_top_level_grid"] = foamio.level_from_top(x, l, 0.35)
    ref["small_bottom_level_grid"] = foamio.level_from_bottom(x, s, 0.35)
    ref["overlap_grid"] = float(np.minimum(s, l).sum()/min(s.sum(), l.sum()))
    return ref


# --------------------------------------------------------------------------
# Plots
# --------------------------------------------------------------------------
def plot_profiles(full, fronts, ref, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    top = driftflux.top_zones(THETA0, RADII, MEDIUM)
    s_top, s_clear = (i.velocity for i in top.interfaces)
    bed = static_bed_references()
    fig, axs = plt.subplots(2, 3, figsize=(13, 7.5), sharex=True, sharey=True)
    for ax, t in zip(axs.flat, (0, 2, 5, 10, 20, 30)):
        x, s = foamio.profile(full, t, "alpha.small")
        _, l = foamio.profile(full, t, "alpha.large")
        _, a = foamio.profile(full, t, "alpha.particles")
        ax.plot(x, a, "k-", lw=1.2, label="total (MP-PIC)")
        ax.plot(x, s, "b-", lw=1.2, label="small r = 1 mm")
        ax.plot(x, l, "r-", lw=1.2, label="large r = 2 mm")
        if t == 0:
            xr = np.array([0, X_LO, X_LO, X_HI])
            ax.plot(xr, [0, 0, 0.1, 0.1], "b:", lw=1)
            ax.plot(xr, [0, 0, 0.2, 0.2], "k:", lw=1)
        if t in (2, 5, 10):
            xc = X_HI + s_clear*t
            ax.axvline(xc, color="b", ls="--", lw=0.8,
                       label="drift flux clear/small")
        if t == 2:
            # top zones valid above the fan corner
            xt = X_HI + s_top*t
            xb = X_LO + ref["mixture_corner_velocity"]*t
            xr = [xb, xt, xt, X_HI + s_clear*t, X_HI + s_clear*t]
            ax.plot(xr, [0.1, 0.1, ref["small_zone_theta"],
                         ref["small_zone_theta"], 0], "b:", lw=1.2,
                    label="drift flux (top zones)")
            ax.plot([xb, xt, xt], [0.1, 0.1, 0], "r:", lw=1.2)
        if t == 30:
            xs = np.linspace(0, 0.3, 301)
            ax.plot(xs, driftflux.static_bed_profile(xs, 0.1, medium=MEDIUM),
                    "k:", lw=1.2, label="static bed (total)")
            ax.axvline(bed["large_small_interface"], color="r", ls="--", lw=0.8,
                       label="large/small (static bed)")
        ax.set_title("t = %g s" % t)
        ax.set_xlim(0, 1)
        ax.set_ylim(0, 0.75)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="upper right")
    for ax in axs[1]:
        ax.set_xlabel("height x [m]")
    for ax in axs[:, 0]:
        ax.set_ylabel("volume fraction theta")
    fig.suptitle("Problem 9, separation of a binary mixture (cf. paper figure 12):"
                 " 50 cells, 2 x 250 parcels, dt 5e-4 s")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_early(fronts, ref, path):
    """t = 1 s against the full drift-flux profile (valid until 1.25 s),
    and the front tracks."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(13, 4.8))
    x, s = foamio.profile(fronts, 1.0, "alpha.small")
    _, l = foamio.profile(fronts, 1.0, "alpha.large")
    xr = np.linspace(0, 1, 1001)
    pr = driftflux.multispecies_profile(xr, 1.0, THETA0, RADII, medium=MEDIUM)
    a1.plot(x, s, "b-", label="small (MP-PIC)")
    a1.plot(x, l, "r-", label="large (MP-PIC)")
    a1.plot(xr, pr[:, 0], "b:", label="small (drift flux)")
    a1.plot(xr, pr[:, 1], "r:", label="large (drift flux)")
    a1.set_xlabel("height x [m]")
    a1.set_ylabel("theta")
    a1.set_title("t = 1 s: MP-PIC vs multi-species drift flux")
    a1.legend(fontsize=8)
    a1.grid(alpha=0.3)
    m = measure_fronts(fronts, ref)
    for key, col, lab, v in (("large_top_edge_track", "r", "large top edge", ref["large_top_edge_speed"]),
                             ("clear_small_track", "b", "clear/small", ref["clear_small_speed"])):
        ts, xs = m[key]
        a2.plot(ts, xs, col + ".", ms=3, label=lab + " (MP-PIC)")
        tt = np.linspace(0, max(ts), 50)
        a2.plot(tt, X_HI - v*tt, col + "-", lw=0.8, label=lab + " drift flux %.4f m/s" % v)
    a2.set_xlabel("t [s]")
    a2.set_ylabel("front position [m]")
    a2.set_title("top interfaces")
    a2.legend(fontsize=8)
    a2.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


# --------------------------------------------------------------------------
def main():
    t_start = time.time()
    os.makedirs(SCRATCH, exist_ok=True)
    os.makedirs(RESULTS, exist_ok=True)
    fronts = prepare(os.path.join(SCRATCH, "fronts"), 10, 0.05)
    full = prepare(os.path.join(SCRATCH, "full"))
    # refinement of the fronts (cells and parcels together, same dt): 0-3 s
    fine = {n: refine(prepare(os.path.join(SCRATCH, "fronts%d" % n), 3, 0.05), n, 5*n)
            for n in (100, 200)}
    walls = run_cases([fronts, full] + list(fine.values()))

    ref = driftflux.binary_separation_reference(MEDIUM)
    m = measure_fronts(fronts, ref)
    mf = {n: measure_fronts(c, ref) for n, c in fine.items()}
    f = measure_final(full)
    bed = static_bed_references(50)

    rows = []

    def add(quantity, analytic, ours, paper=None, case="50 cells, dt 5e-4",
            relative=True):
        err = None
        if analytic is not None and ours is not None:
            err = (ours/analytic - 1) if relative else (ours - analytic)
        rows.append({"problem": "9", "quantity": quantity, "case": case,
                     "analytic": analytic, "paper": paper, "ours": ours,
                     "error": err})

    add("large foot fall speed [m/s] (levels extrapolated to 0)",
        ref["large_foot_speed"], m["large_foot_speed"], "0.4")
    for lv, sp, lam in zip(m["foot_levels"], m["foot_level_speeds"], m["foot_level_lambda"]):
        add("large fan level theta=%g fall speed [m/s]" % lv, lam, sp)
    add("large top edge (small-only/mixture) fall speed [m/s]",
        ref["large_top_edge_speed"], m["large_top_edge_speed"],
        "eps^3.65 du_inf,2 (C in figure 12b)")
    add("clear/small interface fall speed [m/s]", ref["clear_small_speed"],
        m["clear_small_speed"], "0.080 (does not follow from table 6)")
    add("small-only zone theta", ref["small_zone_theta"],
        m["small_zone_theta"], "0.35 peak (needs theta 0.2 per size)")
    add("small particles' fall speed in the mixture [m/s] (scheme.md 8.6: 0.022)",
        ref["small_in_mixture_speed"], m["small_in_mixture_speed"])
    for n, mm in mf.items():
        case = "%d cells, %d parcels/species, dt 5e-4, to 3 s" % (n, 5*n)
        add("large foot fall speed [m/s] (levels extrapolated to 0)",
            ref["large_foot_speed"], mm["large_foot_speed"], case=case)
        add("large top edge fall speed [m/s]", ref["large_top_edge_speed"],
            mm["large_top_edge_speed"], case=case)
        add("clear/small interface fall speed [m/s] (1-3 s)",
            ref["clear_small_speed"], mm["clear_small_speed"], case=case)
        add("small-only zone theta", ref["small_zone_theta"],
            mm["small_zone_theta"], case=case)
    c30 = "50 cells, 30 s; reference: separated static bed averaged on the grid"
    add("30 s: small centroid - large centroid [m] (> 0: large below)",
        None, f["small_centroid"] - f["large_centroid"], "separated",
        case=c30)
    add("30 s: overlap of the species (shared volume / smaller volume)",
        bed["overlap_grid"], f["overlap"], case=c30)
    add("30 s: large top, alpha.large 0.35 level [m]",
        bed["large_top_level_grid"], f["large_top_level"], case=c30)
    add("30 s: small bottom, alpha.small 0.35 level [m]",
        bed["small_bottom_level_grid"], f["small_bottom_level"], case=c30)
    add("30 s: bed top, alpha.particles 0.35 level [m] (continuous bed 0.1462)",
        bed["total_top_level_grid"], f["total_top_level"], case=c30)
    add("30 s: wall cell theta (continuous bed 0.6961)", bed["wall_theta_grid"],
        f["wall_theta"], case=c30)
    add("30 s: max theta (below alphaPacked 0.7)", 0.7, f["max_theta"], case=c30)
    add("30 s: max speed of parcels in the bed [m/s] (at rest: < 1e-4)", 0.0,
        f["max_bed_parcel_speed"], "stationary", case=c30, relative=False)
    add("30 s: max speed of any parcel [m/s] (lone parcels above the bed)",
        0.0, f["max_parcel_speed"], case=c30, relative=False)

    wall = {"fronts_run_s": walls[fronts], "full_run_s": walls[full],
            "full_run_cpu_s": solver_time(full),
            "fronts_run_cpu_s": solver_time(fronts),
            "fronts100_run_s": walls[fine[100]],
            "fronts100_run_cpu_s": solver_time(fine[100]),
            "fronts200_run_s": walls[fine[200]],
            "fronts200_run_cpu_s": solver_time(fine[200]),
            "script_s": None}

    plot_profiles(full, fronts, ref, os.path.join(RESULTS, "binarySeparation_profiles.png"))
    plot_early(fronts, ref, os.path.join(RESULTS, "binarySeparation_fronts.png"))
    wall["script_s"] = time.time() - t_start

    with open(os.path.join(RESULTS, "binarySeparation.json"), "w") as fh:
        json.dump({"rows": rows, "wall_time": wall,
                   "notes": {
                       "clear_small_fit_rms_m": m["clear_small_rms"],
                       "large_top_edge_fit_rms_m": m["large_top_edge_rms"],
                       "small_zone_theta_std": m["small_zone_theta_std"],
                       "small_zone_cells": m["small_zone_cells"],
                       "small_in_mixture_parcel_samples": m["small_in_mixture_parcels"],
                       "static_bed": bed,
                       "final": f}}, fh, indent=1)

    def fmt(v):
        if v is None:
            return "-"
        if isinstance(v, str):
            return v
        return "%.5g" % v

    print("| quantity | analytic | paper | ours | error |")
    print("|---|---|---|---|---|")
    for r in rows:
        e = r["error"]
        es = "-" if e is None else ("%+.2f%%" % (100*e) if r["analytic"] not in (0.0, None) else "%.3g" % e)
        print("| %s | %s | %s | %s | %s |" % (r["quantity"], fmt(r["analytic"]),
                                            fmt(r["paper"]), fmt(r["ours"]), es))
    print()
    print("solver CPU time (ExecutionTime): full run 0-30 s %.2f s, fronts run"
          " 0-10 s (written every 0.05 s) %.2f s, 100 cells 0-3 s %.2f s,"
          " 200 cells 0-3 s %.2f s; the four runs in parallel took %.1f s wall;"
          " script %.1f s"
          % (wall["full_run_cpu_s"], wall["fronts_run_cpu_s"],
             wall["fronts100_run_cpu_s"], wall["fronts200_run_cpu_s"],
             max(walls.values()), wall["script_s"]))


if __name__ == "__main__":
    main()
