#!/usr/bin/python3
"""Problem 7 of Andrews & O'Rourke (1996): fall of a dispersed slug.

Runs tutorials/dispersedSlug, measures the fall velocity from the written
volume-fraction profiles (the theta-weighted centroid between 2 and 4 s) and
how well the step profile is kept, and compares with the drift-flux value
(validation/driftflux.py): 0.09966 m/s for drag [6] without the Re^(2/3)
term (0.0989 with it); the paper computed 0.0991 m/s. Writes
results/dispersedSlug.json and results/dispersedSlug.png (figure 8).
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import caselib  # noqa: E402
import driftflux  # noqa: E402
import foamio  # noqa: E402

THETA0 = 5.22e-4


def fall_velocity(case, t0=2.0, t1=4.0):
    """Fall velocity of the slug [m/s]: its theta-weighted centroid
    (foamio.centroid) from t0 to t1.  The hat weights reproduce linear
    fields, so the centroid is the parcels' mean position while the slug
    is clear of the walls (from 2 s: the top edge has left the top wall)."""
    return (foamio.centroid(*foamio.profile(case, t0))
            - foamio.centroid(*foamio.profile(case, t1)))/(t1 - t0)


def run_variant(name, reynolds=False, ncells=None):
    case = caselib.copy_case("dispersedSlug", name)
    if reynolds:
        caselib.set_entries(os.path.join(case, "constant", "cloudProperties"),
                            {"drag/ReynoldsTerm": True})
    if ncells:
        caselib.set_entries(os.path.join(case, "system", "blockMeshDict"),
                            {"nCells": ncells})
    caselib.run(case, "blockMesh")
    wall = caselib.run(case, "mppicDenseFoam")
    return case, fall_velocity(case), wall


def main():
    rows = []
    ref = driftflux.slug_fall_speed()
    refRe = driftflux.slug_fall_speed(medium=driftflux.PROBLEMS_5_9.with_(re_term=True))
    case, v, wall = run_variant("dispersedSlug")
    rows.append(caselib.row("7 dispersed slug", "fall velocity [m/s]",
                            "25 cells, no Re term", ref, 0.0991, v, wall))
    _, v50, wall50 = run_variant("dispersedSlug50", ncells=50)
    rows.append(caselib.row("7 dispersed slug", "fall velocity [m/s]",
                            "50 cells, no Re term", ref, 0.0991, v50, wall50))
    _, vRe, wallRe = run_variant("dispersedSlugRe", reynolds=True)
    rows.append(caselib.row("7 dispersed slug", "fall velocity [m/s]",
                            "25 cells, Re^(2/3) term", refRe, 0.0991, vRe,
                            wallRe))

    # Step kept: profile at 4 s vs the 2 s one moved down by 2 v
    x, a2 = foamio.profile(case, 2)
    _, a4 = foamio.profile(case, 4)
    _, a0 = foamio.profile(case, 0)
    shifted = np.interp(x - 2*v, x, a4, left=0, right=0)
    l1 = np.abs(shifted - a2).sum()/a2.sum()
    rows.append(caselib.row("7 dispersed slug",
                            "profile change 2 s -> 4 s (rel. L1)",
                            "25 cells", 0.0, None, l1, None))
    caselib.save("dispersedSlug", rows)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4))
    for t, style in ((0, "k-"), (1, "b--"), (2, "g-"), (3, "m--"), (4, "r-")):
        xx, a = foamio.profile(case, t)
        ax.plot(xx, a/THETA0, style, drawstyle="default", label="%d s" % t)
        # analytic step: top edge 1 - ref t, bottom edge 0.5 - ref t
        lo, hi = 0.5 - ref*t, 1.0 - ref*t
        ax.plot([lo, lo, hi, hi], [0, 1, 1, 0], style[0] + ":", lw=0.8)
    ax.set_xlabel("x [m]")
    ax.set_ylabel(r"$\theta/\theta_0$")
    ax.set_title("Dispersed slug (paper fig. 8); dotted: analytic step at %.4f m/s" % ref,
                 fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(caselib.RESULTS, "dispersedSlug.png"), dpi=120)
    print("\nComputed fall velocity %.5f m/s, analytic %.5f m/s (error %+.3f%%),"
          " paper 0.0991 m/s" % (v, ref, 100*(v/ref - 1)))


if __name__ == "__main__":
    main()
