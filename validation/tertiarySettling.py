"""Validation of problem 10, batch settling of a tertiary mixture (Davies
1968; paper section 10, figure 13).

Run:  . etc/bashrc && /usr/bin/python3 validation/tertiarySettling.py

Runs tutorials/tertiarySettling in scratch copies under
build/validation/tertiarySettling/, 0-200 s, fields written every 2 s:

- ``mono``:  the four cases A-D of table 7 as the tutorial ships them
  (monodisperse grades at d_min, kerosene as a gamma 1.4 gas at 1 atm);
- ``stiff``: the same with pRef 1e6 Pa: the hydrostatic pressure of the
  suspension (about 13 kPa) is 9% of gamma pRef at 1 atm, and the slow
  compression of the "kerosene" as the weight moves from the fluid to the
  sediment moves the whole suspension by ~1e-4 m/s, a few percent of the
  slowest interfaces; at 1e6 Pa this is ten times smaller;
- ``dist``:  the size-distribution variant (``sizes distributed``: each
  grade's radii spread from d_min/2 to d_mean/2, equal volume per parcel);
- ``Ps2``, ``Ps20``: case D with P_s = 2 and 20 Pa (tutorial: 5 Pa).

Measured from the written fields only: the three interfaces near the top of
the suspension, each where the species that ends there falls through half
of its drift-flux value just below the interface (scanning from the top):

- clear/small: alpha.small = zone2_small/2 (small-only zone below);
- small/mid:   alpha.mid   = zone1_mid/2 (small+mid zone below);
- mid/large:   alpha.large = theta_large,0/2 (the initial mixture below);

(the size distribution also at a fifth of these levels, its slowest
particles).  Each track is fitted by least squares from 10 s (the initial
acoustic adjustment, ~0.3 s, and the forming of the zones are over) and
0.05 m of fall, for as long as it stays straight (every next position within
DEV_MAX = 0.3 cell of the line through the earlier ones) and 0.1 m above the
sediment: the speed of the steady shock, before the waves rising from the
bottom reach it.  Compared with driftflux.davies_interfaces(case), the
top-zone construction on the same drag law [6] with the Re^(2/3) term.

Davies' (1968) measured values: no published numbers could be found
(searched the web and code corpora for Davies 1968, Powder Technol. 2 43-51,
and for later papers reusing his data, e.g. Mirza & Richardson 1979,
Lockett & Bassoon 1979); the paper gives them only as the open symbols of
its figure 13, so the "paper" column stays empty.

The size distribution is compared with the monodisperse d_min grades (the
paper's choice, after Davies' "last particle" reading of an interface) and,
indicatively, with the drift flux of grades at mid-range radii.

Writes validation/results/tertiarySettling.json, PNG plots (figure 13:
interface velocity vs total solids fraction; profiles and tracks of case A;
all tracks against the drift flux) and prints a markdown table.  About 40 s.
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
from caselib import set_entries, set_selectors, solver_time  # noqa: E402

SCRATCH = os.path.join(ROOT, "build", "validation", "tertiarySettling")
RESULTS = os.path.join(HERE, "results")
TUTORIAL = os.path.join(ROOT, "tutorials", "tertiarySettling")

MEDIUM = driftflux.PROBLEM_10
RADII = driftflux.RADII_10                      # small, mid, large (d_min/2)
#: middle of each grade's radius range of the distributed variant
RADII_MID = (70e-6, 130e-6, 230e-6)
SPECIES = ("small", "mid", "large")
INTERFACES = ("clear_small", "small_mid", "mid_large")
#: the species whose top edge each interface is
ENDING = {"clear_small": "small", "small_mid": "mid", "mid_large": "large"}
CASES = "ABCD"
PACKED = 0.7

# Fit windows: an interface is used from T_START (and 0.05 m of fall: the
# initial acoustic adjustment of the "gas", ~0.3 s, and the forming of the
# zones are over) until it is within BED_MARGIN of the sediment.
T_START = 10.0
FALL_MIN = 0.05
BED_MARGIN = 0.1
# A steady interface track is straight to within the jitter of the level
# crossing as parcels cross cells (+-1.5 mm, 0.15 cell, in case A); a
# position 0.3 cell off the line through the earlier ones marks the arrival
# of a wave from below (the tracks then bend away by centimetres within a
# few writes).  At least 8 written times (14 s at the 2 s write interval).
DEV_MAX = 3.0e-3
MIN_POINTS = 8
#: reference pressure of the stiff-kerosene check [Pa] (tutorial: 1 atm)
P_STIFF = 1.0e6


# --------------------------------------------------------------------------
# Running
# --------------------------------------------------------------------------
def clear_scratch(root=SCRATCH):
    """Remove old runs, all at once (unlinking thousands of small files is
    slow one directory after the other)."""
    if not os.path.isdir(root):
        return
    procs = [subprocess.Popen(["rm", "-rf", os.path.join(root, d)])
             for d in os.listdir(root)]
    for p in procs:
        p.wait()


def prepare(name, case="A", sizes="monodisperse", end_time=200,
            write_interval=2, ps=None, p_ref=None, root=SCRATCH):
    """Fresh copy of the tutorial, with the case selected as Allrun does."""
    dst = os.path.join(root, name)
    shutil.rmtree(dst, ignore_errors=True)
    shutil.copytree(TUTORIAL, dst, ignore=shutil.ignore_patterns(
        "[0-9]*", "log.*", "postProcessing", "VTK", "polyMesh"))
    cloud = os.path.join(dst, "constant", "cloudProperties")
    set_selectors(cloud, {"daviesCase": case, "sizes": sizes})
    if ps is not None:
        # foamDictionary reads this cloudProperties only expanding it
        # (caselib.set_selectors): written out for the selection just made
        set_entries(cloud, {"solidsStress/Ps": ps}, expand=True)
    if p_ref is not None:
        set_entries(os.path.join(dst, "constant", "gasProperties"),
                    {"equationOfState/pRef": p_ref})
    set_entries(os.path.join(dst, "system", "controlDict"),
                {"endTime": end_time, "writeInterval": write_interval})
    return dst


def _start(case, app):
    log = open(os.path.join(case, "log." + app), "w")
    return subprocess.Popen([app], cwd=case, stdout=log, stderr=subprocess.STDOUT)


def run_cases(cases, jobs=None):
    """blockMesh and mppicDenseFoam in each case, ``jobs`` at a time."""
    jobs = jobs or max(1, os.cpu_count() or 1)
    for c in cases:
        if _start(c, "blockMesh").wait():
            raise RuntimeError("blockMesh failed in " + c)
    pending, running, failed = list(cases), [], []
    while pending or running:
        while pending and len(running) < jobs:
            c = pending.pop(0)
            running.append((c, _start(c, "mppicDenseFoam")))
        time.sleep(0.05)
        for c, p in list(running):
            if p.poll() is not None:
                running.remove((c, p))
                if p.returncode:
                    failed.append(c)
    if failed:
        raise RuntimeError("mppicDenseFoam failed in %s" % failed)


def reference(case, radii=RADII):
    return driftflux.davies_interfaces(case, MEDIUM, radii)


def levels(case):
    """Half the drift-flux value of the ending species just below each
    interface (monodisperse grades)."""
    ref = reference(case)
    th0 = driftflux.DAVIES_CASES[case]
    return {"clear_small": 0.5*ref["zone2_small"],
            "small_mid": 0.5*ref["zone1_mid"],
            "mid_large": 0.5*th0[2]}


def read_profiles(run):
    """{t: {field: values}} of every written time, and the cell centres."""
    x = foamio.cell_centres(run)
    out = {}
    for t in foamio.times(run):
        d = os.path.join(run, t)
        out[float(t)] = {s: foamio.read_field(os.path.join(d, "alpha." + s), x.size)
                         for s in SPECIES + ("particles",)}
    return x, out


def linear_fit(tt, xx):
    a, b = np.polyfit(tt, xx, 1)
    return float(a), float(np.sqrt(np.mean((np.asarray(xx) - (a*np.asarray(tt) + b))**2)))



def measure(run, case, lv=None, profiles=None):
    """Interface tracks and fitted fall speeds of a run.

    Returns {interface: {"speed", "rms", "t", "x", "window", "t_all",
    "x_all"}} plus "bed" (times, sediment top).  The fit window starts at
    T_START once the interface has fallen FALL_MIN, ends before it comes
    within BED_MARGIN of the sediment, and within that it grows from its
    first MIN_POINTS times while each next position lies within DEV_MAX of
    the straight line through the ones before: the fitted speed is that of
    a steady shock, not of one slowed by the waves that rise from the
    bottom ahead of the sediment."""
    x, prof = profiles or read_profiles(run)
    lv = lv or levels(case)
    th_tot = sum(driftflux.DAVIES_CASES[case])
    bed_level = th_tot + 0.5*(PACKED - th_tot)
    ts = sorted(prof)
    bed = np.array([foamio.level_from_top(x, prof[t]["particles"], bed_level) or 0.0
                    for t in ts])
    out = {"bed": (ts, bed.tolist())}
    for itf in INTERFACES:
        sp = ENDING[itf]
        t_all, x_all, tt, xx = [], [], [], []
        below_bed = False
        for t, xb in zip(ts, bed):
            p = foamio.level_from_top(x, prof[t][sp], lv[itf])
            if p is None:
                continue
            t_all.append(t)
            x_all.append(p)
            if p - xb < BED_MARGIN:
                below_bed = True
            if below_bed or t < T_START or p > 1.0 - FALL_MIN:
                continue
            tt.append(t)
            xx.append(p)
        res = {"speed": None, "rms": None, "window": None, "t": [], "x": [],
               "t_all": t_all, "x_all": x_all}
        if len(tt) >= MIN_POINTS:
            n = MIN_POINTS
            while n < len(tt):
                a, b = np.polyfit(tt[:n], xx[:n], 1)
                if abs(xx[n] - (a*tt[n] + b)) > DEV_MAX:
                    break
                n += 1
            a, r = linear_fit(tt[:n], xx[:n])
            res.update(speed=-a, rms=r, window=(tt[0], tt[n - 1]),
                       t=tt[:n], x=xx[:n])
        out[itf] = res
        out[itf] = res
    return out


def conservation(run, every=1):
    """Conservation read from the written files, at every ``every``-th
    written time and the last: whether every species keeps the same
    nParticle values (exact: parcels carry a fixed nParticle; compared as
    sorted lists, the parcels' order in the files may change), the max
    relative change of the gas mass, and parcel positions outside [0, 1]."""
    ts = foamio.times(run)
    ts = ts[::every] + ([ts[-1]] if (len(ts) - 1) % every else [])
    x = foamio.cell_centres(run)
    dx = 1.0/x.size
    p0 = foamio.parcels(run, float(ts[0]))
    ids = np.unique(p0["typeId"])
    n0 = {k: np.sort(p0["nParticle"][p0["typeId"] == k]) for k in ids}
    m0 = foamio.read_field(os.path.join(run, ts[0], "alphaRho.air")).sum()*dx
    same, dm, outside = True, 0.0, 0
    for t in ts:
        p = foamio.parcels(run, float(t))
        for k in ids:
            nk = np.sort(p["nParticle"][p["typeId"] == k])
            same = same and np.array_equal(nk, n0[k])
        m = foamio.read_field(os.path.join(run, t, "alphaRho.air")).sum()*dx
        dm = max(dm, abs(m/m0 - 1))
        q = p["axialPosition"]
        outside += int(((q < 0) | (q > 1)).sum())
    return {"particle_numbers_exact": bool(same), "gas_mass_rel_change": dm,
            "parcels_outside": outside, "times": len(ts)}


# --------------------------------------------------------------------------
# Plots
# --------------------------------------------------------------------------
def plot_figure13(res, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(8, 6))
    tot = np.array([100*sum(driftflux.DAVIES_CASES[c]) for c in CASES])
    cols = {"clear_small": "tab:blue", "small_mid": "tab:green",
            "mid_large": "tab:red"}
    names = {"clear_small": "clear/small", "small_mid": "small/mid",
             "mid_large": "mid/large"}

    def speeds(kind, itf):
        return np.array([1e3*res[kind][c][itf]["speed"]
                         if res[kind][c][itf]["speed"] else np.nan for c in CASES])

    for itf in INTERFACES:
        ax.plot(tot, [1e3*reference(c)[itf] for c in CASES], "-", color=cols[itf],
                lw=1.2, label="drift flux, %s" % names[itf])
        ax.plot(tot - 0.4, speeds("mono", itf), "o", color=cols[itf], ms=7,
                label="MP-PIC (tutorial, 1 atm)" if itf == "clear_small" else None)
        ax.plot(tot + 0.4, speeds("stiff", itf), "s", color=cols[itf], ms=6,
                mfc="none", label="MP-PIC, stiff kerosene (1e6 Pa)"
                if itf == "clear_small" else None)
        ax.plot(tot, speeds("dist", itf), "^", color=cols[itf], ms=6, mfc="none",
                label="MP-PIC, size distribution" if itf == "clear_small" else None)
        ax.plot(tot, [1e3*reference(c, RADII_MID)[itf] for c in CASES], ":",
                color=cols[itf], lw=1,
                label="drift flux, mid-range radii" if itf == "clear_small" else None)
    ax.set_xlabel("total solids volume fraction [%] (cases A, B, C, D)")
    ax.set_ylabel("interface fall velocity [mm/s]")
    ax.set_title("Problem 10, tertiary batch settling (cf. paper figure 13)\n"
                 "Davies (1968) data: no published numbers found")
    ax.set_yscale("log")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_tracks(res, path):
    """Interface position minus the drift-flux line, all cases: a steady
    interface is a flat line; the fit windows are drawn bold."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axs = plt.subplots(2, 4, figsize=(16, 7), sharex=True, sharey=True)
    cols = {"clear_small": "tab:blue", "small_mid": "tab:green",
            "mid_large": "tab:red"}
    for j, kind in enumerate(("mono", "stiff")):
        for i, c in enumerate(CASES):
            ax = axs[j, i]
            ref = reference(c)
            for itf in INTERFACES:
                d = res[kind][c][itf]
                ta, xa = np.array(d["t_all"]), np.array(d["x_all"])
                ax.plot(ta, 1e3*(xa - (1 - ref[itf]*ta)), "-", color=cols[itf],
                        lw=0.6, alpha=0.6)
                if d["t"]:
                    tw, xw = np.array(d["t"]), np.array(d["x"])
                    ax.plot(tw, 1e3*(xw - (1 - ref[itf]*tw)), "-", color=cols[itf],
                            lw=2.2, label=itf)
            ax.set_title("case %s, %s" % (c, "1 atm" if kind == "mono" else "1e6 Pa"))
            ax.set_ylim(-20, 30)
            ax.set_xlim(0, 200)
            ax.grid(alpha=0.3)
            if i == 0:
                ax.set_ylabel("x - (1 - s_driftflux t) [mm]")
            if j == 1:
                ax.set_xlabel("t [s]")
            ax.legend(fontsize=7)
    fig.suptitle("Interface tracks against the drift-flux speed (flat = same speed);"
                 " bold: fit windows")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def plot_case(run, m, case, path, profiles=None):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    x, prof = profiles or read_profiles(run)
    ref = reference(case)
    fig, axs = plt.subplots(1, 3, figsize=(15, 4.8))
    cols = {"small": "tab:blue", "mid": "tab:green", "large": "tab:red"}
    for ax, t in zip(axs[:2], (20.0, 60.0)):
        for s in SPECIES:
            ax.plot(x, prof[t][s], "-", color=cols[s], label="alpha." + s)
        ax.plot(x, prof[t]["particles"], "k-", lw=0.8, label="total")
        for itf, col in (("clear_small", "tab:blue"), ("small_mid", "tab:green"),
                         ("mid_large", "tab:red")):
            if ref[itf]*t < 1:
                ax.axvline(1 - ref[itf]*t, color=col, ls=":", lw=1)
        ax.set_xlim(0, 1)
        ax.set_title("case %s, t = %g s (dotted: drift-flux interfaces)" % (case, t))
        ax.set_xlabel("height x [m]")
        ax.set_ylabel("volume fraction")
        ax.set_ylim(0, 0.75)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    ax = axs[2]
    for itf, col in (("clear_small", "tab:blue"), ("small_mid", "tab:green"),
                     ("mid_large", "tab:red")):
        d = m[itf]
        ax.plot(d["t_all"], d["x_all"], ".", color=col, ms=2, alpha=0.4)
        ax.plot(d["t"], d["x"], ".", color=col, ms=3, label="%s (MP-PIC, fit)" % itf)
        tt = np.linspace(0, max(d["t"]) if d["t"] else 1, 50)
        ax.plot(tt, 1 - ref[itf]*tt, "-", color=col, lw=0.8,
                label="drift flux %.2f mm/s" % (1e3*ref[itf]))
    ts, xb = m["bed"]
    ax.plot(ts, xb, "k-", lw=0.8, label="sediment top")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("position [m]")
    ax.set_title("case %s: interface tracks" % case)
    ax.set_xlim(0, 200)
    ax.set_ylim(0, 1)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


# --------------------------------------------------------------------------
KINDS = {
    "mono": "monodisperse d_min grades, kerosene at pRef 1 atm (tutorial)",
    "stiff": "monodisperse, stiff kerosene pRef 1e6 Pa (compressibility check)",
    "dist": "size distribution d_min..d_mean, pRef 1 atm",
    "Ps2": "monodisperse, P_s = 2 Pa",
    "Ps20": "monodisperse, P_s = 20 Pa",
    "dist_edge": "size distribution, interfaces at a fifth of the level",
}


def main():
    t_start = time.time()
    clear_scratch()
    os.makedirs(SCRATCH, exist_ok=True)
    os.makedirs(RESULTS, exist_ok=True)
    runs = {}
    for c in CASES:
        runs[("mono", c)] = prepare("case%s" % c, c)
        runs[("stiff", c)] = prepare("case%s_stiff" % c, c, p_ref=P_STIFF)
        runs[("dist", c)] = prepare("case%s_distributed" % c, c, "distributed")
    for ps in (2, 20):
        # 120 s: the interface fits end well before; with P_s = 2 Pa the
        # dense case-D bed exceeds close packing at 150 s at dt 0.01 and the
        # solver stops there (packingTolerance), see results/stability.md
        runs[("Ps%g" % ps, "D")] = prepare("caseD_Ps%g" % ps, "D", ps=ps,
                                           end_time=120)
    t0 = time.time()
    run_cases(list(runs.values()))
    wall_runs = time.time() - t0

    res, profiles = {}, {}
    for (kind, c), run in runs.items():
        profiles[run] = read_profiles(run)
        res.setdefault(kind, {})[c] = measure(run, c, profiles=profiles[run])
        if kind == "dist":
            # the grade's upper edge at a fifth of the level: its slowest,
            # smallest particles, as Davies read an interface by colour
            lv = {k: 0.2*v for k, v in levels(c).items()}
            res.setdefault("dist_edge", {})[c] = measure(run, c, lv, profiles[run])

    rows = []

    def add(quantity, case, analytic, ours, paper=None):
        err = None if (analytic is None or ours is None) else ours/analytic - 1
        rows.append({"problem": "10", "quantity": quantity, "case": case,
                     "analytic": analytic, "paper": paper, "ours": ours,
                     "error": err})

    for kind in ("mono", "stiff"):
        for c in CASES:
            ref = reference(c)
            for itf in INTERFACES:
                add("%s interface fall speed [m/s] (%s)" % (itf, KINDS[kind]),
                    c, ref[itf], res[kind][c][itf]["speed"])
    for c in CASES:
        ref = reference(c, RADII_MID)
        for itf in INTERFACES:
            add("%s fall speed [m/s], size distribution; analytic: drift flux"
                " of grades at mid-range radii" % itf, c + " distributed",
                ref[itf], res["dist"][c][itf]["speed"])
    for c in CASES:
        for itf in INTERFACES:
            add("%s fall speed [m/s], size distribution; analytic: MP-PIC of"
                " the monodisperse d_min grades" % itf, c + " distributed",
                res["mono"][c][itf]["speed"], res["dist"][c][itf]["speed"])
    for c in CASES:
        for itf in INTERFACES:
            add("%s fall speed [m/s], size distribution at a fifth of the level"
                " (the grade's slowest particles); analytic: MP-PIC of the"
                " monodisperse d_min grades" % itf, c + " distributed",
                res["mono"][c][itf]["speed"], res["dist_edge"][c][itf]["speed"])
    for kind in ("Ps2", "Ps20"):
        ref = reference("D")
        for itf in INTERFACES:
            add("%s fall speed [m/s] (%s)" % (itf, KINDS[kind]), "D",
                ref[itf], res[kind]["D"][itf]["speed"])

    cons = {"%s %s" % k: conservation(run, every=10) for k, run in runs.items()}
    cpu = {"%s %s" % k: solver_time(run) for k, run in runs.items()}

    plot_figure13(res, os.path.join(RESULTS, "tertiarySettling_figure13.png"))
    plot_case(runs[("mono", "A")], res["mono"]["A"], "A",
              os.path.join(RESULTS, "tertiarySettling_caseA.png"),
              profiles[runs[("mono", "A")]])
    plot_tracks(res, os.path.join(RESULTS, "tertiarySettling_tracks.png"))

    fits = {"%s %s" % (kind, c): {itf: {kk: res[kind][c][itf][kk]
                                        for kk in ("speed", "rms", "window")}
                                  for itf in INTERFACES}
            for kind in res for c in res[kind]}
    wall = {"runs_in_parallel_s": wall_runs, "solver_cpu_s": cpu,
            "script_s": time.time() - t_start}
    with open(os.path.join(RESULTS, "tertiarySettling.json"), "w") as fh:
        json.dump({"rows": rows, "wall_time": wall, "fits": fits,
                   "conservation (every 10th written time)": cons, "kinds": KINDS,
                   "levels": {c: levels(c) for c in CASES},
                   "davies_1968": "no published numbers found (searched); the"
                                  " paper shows them only as symbols of figure 13"},
                  fh, indent=1)

    def fmt(v):
        return "-" if v is None else ("%.5g" % v if not isinstance(v, str) else v)

    print("| quantity | case | drift flux / reference | Davies 1968 | ours | error |")
    print("|---|---|---|---|---|---|")
    for r in rows:
        e = "-" if r["error"] is None else "%+.1f%%" % (100*r["error"])
        print("| %s | %s | %s | %s | %s | %s |" % (r["quantity"], r["case"],
                                                 fmt(r["analytic"]), fmt(r["paper"]),
                                                 fmt(r["ours"]), e))
    print()
    print("fit windows [s] and rms [mm]:")
    for k, v in fits.items():
        print("  %-10s " % k + "  ".join(
            "%s %s %s" % (i, "-" if f["window"] is None else "%g-%g" % tuple(f["window"]),
                          "-" if f["rms"] is None else "%.2f" % (1e3*f["rms"]))
            for i, f in v.items()))
    for k, v in cons.items():
        print("conservation %-10s: nParticle per species unchanged %s, gas mass"
              " %.1e, parcels outside %d (%d times)"
              % (k, v["particle_numbers_exact"], v["gas_mass_rel_change"],
                 v["parcels_outside"], v["times"]))
    print("solver CPU per 200 s run (ExecutionTime): %s s" %
          ", ".join("%s %.2f" % (k, v) for k, v in cpu.items()))
    print("%d runs, %d at a time: %.1f s wall; script %.1f s"
          % (len(runs), os.cpu_count() or 1, wall_runs, wall["script_s"]))


if __name__ == "__main__":
    main()
