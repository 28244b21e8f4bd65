"""Problem 8 on a gmsh column graded towards the bottom
(tutorials/granularSedimentationGmsh) against the uniform blockMesh column
(tutorials/granularSedimentation), both run to 60 s (about 3 s each).

Checks that the 1D grid is taken from the mesh with each cell's own width:
- the mesh: 50 hexahedra, graded (cells 8.9 to 37.7 mm), bottom/top of type
  wall and sides empty after changeDictionary;
- the initial slug: theta = 0.2 in every interior cell of the slug (with a
  uniform width in the hat weights or the division, cells 9-38 mm wide
  would give 0.09-0.37);
- the answers match the uniform run within their tolerances: top edge A
  (theta = 0.1 level) at 2 s and 5 s within one cell; wall-cell theta of the
  final bed within 0.5%; the theta = 0.35 level within one cell; the bed at
  rest at 60 s;
- the invariants of validation/stability.py at every written time (no
  nan/inf, parcels inside, 0 <= theta < 0.7, particle number exact, gas mass
  to 1e-11 with the graded cell volumes).
"""
import os
import re

import numpy as np

import testlib
from testlib import check
import foamio
import stability


def run_gmsh():
    case = testlib.copy_case("granularSedimentationGmsh")
    for f in ("column.msh",):
        if os.path.exists(os.path.join(case, f)):
            os.remove(os.path.join(case, f))
    testlib.run(case, "gmsh", "-3", "column.geo", "-o", "column.msh")
    testlib.run(case, "gmshToFoam", "column.msh")
    testlib.run(case, "changeDictionary")
    testlib.run(case, "mppicDenseFoam")
    return case


def run_uniform():
    case = testlib.copy_case("granularSedimentation", "granularUniform")
    testlib.run(case, "blockMesh")
    testlib.run(case, "mppicDenseFoam")
    return case


def widths(case):
    x = np.sort(foamio.cell_centres(case))
    faces = np.concatenate([[0.0], 0.5*(x[1:] + x[:-1]), [1.0]])
    return x, np.diff(faces)


def measures(case):
    out = {}
    for t in (2.0, 5.0):
        x, a = foamio.profile(case, t)
        out["A%g" % t] = foamio.level_from_top(x, a, 0.1)
    x, a = foamio.profile(case, 60)
    out["wall"] = a[0]
    out["level"] = foamio.bed_top(x, a, 0.35)
    p = foamio.parcels(case, 60)
    out["v"] = np.abs(p["U"][:, 1])
    out["x"] = p["axialPosition"]
    return out


def main():
    g = run_gmsh()
    u = run_uniform()

    # the mesh
    xc, dx = widths(g)
    with open(os.path.join(g, "constant", "polyMesh", "boundary")) as f:
        text = f.read()
    types = dict(re.findall(r"(\w+)\s*\{[^}]*?type\s+(\w+);", text))
    check("gmsh.mesh", xc.size == 50 and dx.max()/dx.min() > 3
          and types == {"bottom": "wall", "top": "wall", "sides": "empty"},
          "(%d cells, widths %.4f to %.4f m, patches %s)"
          % (xc.size, dx.min(), dx.max(), types))

    # each cell's own width: theta of the initial slug.  Parcels 1 mm apart
    # sample the hats of 9-38 mm cells; the hat integral on a geometric
    # grid is dx (1 + (r - 1)^2/4) = dx (1 + 2e-4): 1e-3 relative
    x0, a0 = foamio.profile(g, 0)
    inner = (x0 - 0.5*np.interp(x0, xc, dx) > 0.5 + 0.04) & (x0 < 0.95)
    dev = np.abs(a0[inner]/0.2 - 1).max()
    check("gmsh.ownWidth", dev < 1e-3,
          "(initial slug theta in %d interior cells within %.1e of 0.2)"
          % (inner.sum(), dev))

    mg, mu = measures(g), measures(u)
    for key in ("A2", "A5"):
        w = max(stability.cell_width_at(g, mu[key]), 0.02)
        d = abs(mg[key] - mu[key])
        # one cell: the front is captured over about one cell (first-order
        # [33]); the larger of the two meshes' cells there
        check("gmsh.%s" % key, d < w,
              "(top edge at %s s: graded %.4f m, uniform %.4f m, |diff| "
              "%.4f < one cell %.4f m)" % (key[1:], mg[key], mu[key], d, w))
    d = abs(mg["wall"]/mu["wall"] - 1)
    # the tolerance of the wall theta against the static bed (0.5%,
    # tests/test_solver.py); the graded wall cell (8.9 mm) samples the
    # steep profile more closely than the 20 mm one
    check("gmsh.bedWallTheta", d < 5e-3,
          "(wall-cell theta at 60 s: graded %.5f, uniform %.5f, %.2f%%)"
          % (mg["wall"], mu["wall"], 100*d))
    w = max(stability.cell_width_at(g, mu["level"]), 0.02)
    d = abs(mg["level"] - mu["level"])
    check("gmsh.bedLevel", d < w,
          "(theta = 0.35 level at 60 s: graded %.4f m, uniform %.4f m, "
          "|diff| %.4f < one cell %.4f m)" % (mg["level"], mu["level"], d, w))
    # at rest: every parcel in the bed (below its top, the theta = 0.1
    # level, as for A) below 1e-4 m/s, as in the uniform run; parcels that
    # levitate above the bed top are listed (a known artefact, doc/scheme.md
    # 7.2: with P_s > 0 single parcels levitate above a bed top)
    x, a = foamio.profile(g, 60)
    top = foamio.bed_top(x, a, 0.1)
    bed = mg["x"] < top
    vb = mg["v"][bed].max()
    fast = np.nonzero(mg["v"] >= 1e-4)[0]
    check("gmsh.bedAtRest60s", vb < 1e-4 and mu["v"].max() < 1e-4,
          "(max parcel speed in the bed (below %.4f m) at 60 s: graded "
          "%.2e, uniform %.2e m/s (all parcels); %d parcel(s) faster than "
          "1e-4 m/s%s)" % (top, vb, mu["v"].max(), fast.size,
                           "" if not fast.size else
                   ": at x = %s m, up to %.2e m/s" % (
                       np.round(mg["x"][fast], 5).tolist(),
                       mg["v"][fast].max())))
    # levitating parcels: at most 1% of the parcels
    check("gmsh.levitating", fast.size <= 5,
          "(%d of %d parcels move faster than 1e-4 m/s at 60 s)"
          % (fast.size, mg["v"].size))

    spec = stability.base_spec(name="gmsh")
    inv = stability.invariants(g, spec)
    inv.pop("_stats")
    for k, (ok, text) in inv.items():
        check("gmsh.%s" % k, ok, "(%s)" % text)


if __name__ == "__main__":
    main()
    testlib.finish()
