#!/usr/bin/python3
"""Problem 8 of Andrews & O'Rourke (1996): sedimentation of a granular slug.

Runs tutorials/granularSedimentation (50 cells, 500 parcels, dt 1e-3) and
refinements of it (100 and 200 cells with 2x and 4x the parcels), and
measures from the written fields:
- the top edge A (theta = theta0/2 level) at 2 s and 5 s against the
  drift-flux shock [53] (driftflux.sedimentation_fronts);
- the lower profile between the corner B and the foot C by its
  theta = 0.75 theta0 and 0.1 theta0 levels, against the same levels of the characteristics solution [54]
  (the points B and C themselves are listed too);
- the L1 error of the lower profile against [54] at 2 s;
- the bed at 10, 20, 30, 60 s: height of its theta = 0.35 level, max
  theta, and the time from which every parcel is at rest (< 1e-4 m/s),
  against the static bed of the solids stress (driftflux.static_bed_*).
Writes results/granularSedimentation.json and the figure-10 plots.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import caselib  # noqa: E402
import driftflux  # noqa: E402
import foamio  # noqa: E402

THETA0 = 0.2
P = "8 granular sedimentation"


def fan_level(x, a, level, below):
    """The theta = level position on the lower profile (the rarefaction
    fan, rising from the foot C): the lowest rise through level among the
    cells under 'below' (a point under the top edge A)."""
    m = x <= below
    return foamio.level_from_bottom(x[m], a[m], level)


def analytic_level(t, level):
    """Position of theta = level on the rarefaction fan of [54]."""
    xs = np.linspace(0, 1, 200001)
    th = driftflux.sedimentation_profile(xs, t)
    fan = (xs < driftflux.sedimentation_fronts(t).x_b + 1e-9)
    i = np.argmax((th >= level) & fan)
    return xs[i]


def run(ncells, nparcels, name, endTime=60):
    case = caselib.copy_case("granularSedimentation", name)
    caselib.set_entries(os.path.join(case, "system", "blockMeshDict"),
                        {"nCells": ncells})
    caselib.set_entries(os.path.join(case, "constant", "cloudProperties"),
                        {"injection/slug/nParcels": nparcels,
                         "injection/slug/nParticle": 47746*500/nparcels})
    caselib.set_entries(os.path.join(case, "system", "controlDict"),
                        {"endTime": endTime})
    caselib.run(case, "blockMesh")
    wall = caselib.run(case, "mppicDenseFoam")
    return case, wall


def main():
    rows = []
    runs = [(50, 500, "granular50", 60), (100, 1000, "granular100", 5),
            (200, 2000, "granular200", 5)]
    cases = {}
    for ncells, npar, name, end in runs:
        case, wall = run(ncells, npar, name, end)
        cases[ncells] = case
        label = "%d cells, %d parcels" % (ncells, npar)
        for t in (2, 5):
            fr = driftflux.sedimentation_fronts(t)
            x, a = foamio.profile(case, t)
            xa = foamio.level_from_top(x, a, THETA0/2)
            rows.append(caselib.row(P, "A at %d s [m]" % t, label, fr.x_a,
                                    None, xa, wall if t == 2 else None))
            if t == 2:
                for frac, what in ((0.75, "B side"), (0.1, "C side")):
                    ref = analytic_level(t, frac*THETA0)
                    got = fan_level(x, a, frac*THETA0, xa - 0.05)
                    rows.append(caselib.row(
                        P, "%s: theta = %.2f level at 2 s [m]" % (what, frac*THETA0),
                        label, ref, None, got))
                # L1 of the lower profile (0 .. B) against [54]
                fan = x < fr.x_b
                ref = driftflux.sedimentation_profile(x, t)
                dx = 1.0/ncells
                l1 = np.abs(a[fan] - ref[fan]).sum()*dx
                rows.append(caselib.row(P, "L1 of lower profile at 2 s [m]",
                                        label, 0.0, None, l1))
    fr2 = driftflux.sedimentation_fronts(2)
    rows.append(caselib.row(P, "B at 2 s / 5 s (drift flux) [m]", "[54]",
                            fr2.x_b, None, None))
    rows.append(caselib.row(P, "C at 2 s (drift flux) [m]", "[54]",
                            fr2.x_c, None, None))

    # The bed, 50 cells
    case = cases[50]
    level_ref = driftflux.static_bed_level_height()
    wall_ref = driftflux.static_bed_wall_theta()
    for t in (10, 20, 30, 60):
        x, a = foamio.profile(case, t)
        h = foamio.level_from_top(x, a, 0.35)
        # the static bed is the reference only once the bed has formed
        formed = t >= 30
        rows.append(caselib.row(P, "bed theta = 0.35 level at %d s [m]" % t,
                                "50 cells", level_ref if formed else None,
                                None, h))
        rows.append(caselib.row(P, "max theta at %d s" % t, "50 cells",
                                wall_ref if formed else None, None,
                                float(a.max())))
    rest = None
    for t in foamio.times(case):
        v = np.abs(foamio.parcels(case, float(t))["U"][:, 1]).max()
        if v < 1e-4 and rest is None:
            rest = float(t)
        elif v >= 1e-4:
            rest = None
    rows.append(caselib.row(P, "at rest (max |v| < 1e-4) from [s]",
                            "50 cells", None, None, rest))
    caselib.save("granularSedimentation", rows)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axs = plt.subplots(1, 2, figsize=(11, 4))
    xs = np.linspace(0, 1, 2001)
    for t, c in ((2, "b"), (5, "r")):
        fr = driftflux.sedimentation_fronts(t)
        for n, style in ((50, "-"), (200, "--")):
            x, a = foamio.profile(cases[n], t)
            axs[0].plot(x, a, c + style, label="%d s, %d cells" % (t, n))
        if fr.valid:
            axs[0].plot(xs, driftflux.sedimentation_profile(xs, t), c + ":",
                        lw=1, label="%d s drift flux [54]" % t)
        for pt, xv, yv in (("A", fr.x_a, THETA0/2), ("B", fr.x_b, THETA0),
                           ("C", fr.x_c, 0)):
            axs[0].plot(xv, yv, c + "o", ms=5)
            axs[0].annotate(pt + str(t), (xv, yv), textcoords="offset points",
                            xytext=(3, 5), fontsize=8, color=c)
    axs[0].set_xlabel("x [m]")
    axs[0].set_ylabel(r"$\theta$")
    axs[0].set_title("Early times (paper fig. 10)", fontsize=10)
    axs[0].legend(fontsize=7)
    for t in (10, 20, 30, 60):
        x, a = foamio.profile(case, t)
        axs[1].plot(x, a, label="%d s" % t)
    axs[1].plot(xs, driftflux.static_bed_profile(xs), "k:",
                label="static bed (stress balance)")
    axs[1].set_xlim(0, 0.6)
    axs[1].set_xlabel("x [m]")
    axs[1].set_title("Late times, 50 cells", fontsize=10)
    axs[1].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(caselib.RESULTS, "granularSedimentation.png"),
                dpi=120)


if __name__ == "__main__":
    main()
