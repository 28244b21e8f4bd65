"""The fused parcel pass (one pass over the parcels a step) against the
two-pass scheme (sums, then move; fusedParcelPass false), case by case:

- granular sedimentation (one species, uniform column), binary separation
  (two species), the gmsh graded column (the graded kernel), a slug of
  one species in two sets with different nParticle (nParticle read per
  parcel), Ps 500 with stressInterpolation sparse (uniform and graded),
  and granular sedimentation and binary separation with 100 times the
  parcels (about 2000 a cell: nearly every chunk lies in one segment or
  two and takes the kernel's one-loop path, whose share in the log is
  bounded below), and that slab in free fall onto the wall (no drag or
  stress, 200 cells, to 0.34 s: parcels cross the wall from interior
  segments within a step), each run 1 s (the free fall 0.34 s) both ways:
  theta,
  gas mass per volume and parcel positions agree to round-off amplified over the steps (tolerance 1e-9
  relative; the terms of the face sums are grouped differently, nothing
  else differs);
- the log names the pass each case gets, and why two passes: the tertiary
  mixture's Re^(2/3) drag depends on the slip velocity, and the
  distributed radii vary within a species.
"""
import os
import re

import numpy as np

import testlib
from testlib import check, set_entries, add_entries, get_entry, keywords
import foamio

END = 1.0


def prepare(tutorial, name, fused, edit=None):
    case = testlib.copy_case(tutorial, name)
    set_entries(os.path.join(case, "system", "controlDict"),
                {"endTime": END, "writeInterval": END})
    if edit:
        edit(case)
    add_entries(os.path.join(case, "constant", "cloudProperties"),
                {"fusedParcelPass": fused})
    if os.path.exists(os.path.join(case, "column.geo")):
        testlib.run(case, "gmsh", "-3", "column.geo", "-o", "column.msh")
        testlib.run(case, "gmshToFoam", "column.msh")
        testlib.run(case, "changeDictionary")
    else:
        testlib.run(case, "blockMesh")
    return case


def pass_line(out):
    m = re.search(r"Parcel pass: (.*)", out)
    return m.group(1) if m else ""


def two_sets(case):
    """The slug as two sets of one species: 250 parcels of 47746 particles
    over 0.5-0.75 m and 125 of 95492 over 0.75-1 m (theta 0.2 in both)."""
    set_entries(os.path.join(case, "constant", "cloudProperties"),
                {"injection": {
                    "lower": {"species": "particles", "nParcels": 250,
                              "start": 0.5, "end": 0.75, "nParticle": 47746},
                    "upper": {"species": "particles", "nParcels": 125,
                              "start": 0.75, "end": 1.0,
                              "nParticle": 95492}}})


def sparse_stress(case):
    """Ps 500 with stressInterpolation sparse (the kernel's interpolated
    stress acceleration)."""
    cp = os.path.join(case, "constant", "cloudProperties")
    set_entries(cp, {"solidsStress/Ps": 500})
    add_entries(cp, {"stressInterpolation": "sparse"})


def dense(case, factor=100):
    """Every injection with factor times the parcels of 1/factor the
    particles (the same theta): most chunks then lie in one segment and
    the kernel's one-loop path moves them."""
    cp = os.path.join(case, "constant", "cloudProperties")
    new = {}
    for s in keywords(cp, "injection"):
        k = "injection/%s/" % s
        new[k + "nParcels"] = int(get_entry(cp, k + "nParcels"))*factor
        new[k + "nParticle"] = float(get_entry(cp, k + "nParticle"))/factor
    set_entries(cp, new)


def free_fall_dense(case):
    """No drag or stress, 100 times the parcels, 200 cells, to 0.34 s: the slab
    lands on the wall at 2.6 m/s, 5 mm a step against 2.5 mm from the
    wall to the first centre, so parcels of chunks in interior segments
    cross the wall within a step (the one-loop path away from the walls
    must find them and reflect them as moveReflect does)."""
    dense(case)
    set_entries(os.path.join(case, "constant", "cloudProperties"),
                {"drag": {"type": "none"}, "solidsStress": {"type": "none"}})
    set_entries(os.path.join(case, "system", "controlDict"),
                {"deltaT": 2e-3, "endTime": 0.34, "writeInterval": 0.34})
    set_entries(os.path.join(case, "system", "blockMeshDict"),
                {"nCells": 200})


def one_loop_share(out):
    m = re.search(r"fused pass: ([\d.e+-]+)% of", out)
    return float(m.group(1)) if m else 0.0


def compare(tutorial, label, edit=None, expect="fused", one_loop=None,
            end=END):
    cases = {}
    for fused in (False, True):
        case = prepare(tutorial, "%s_%s" % (label, "fused" if fused else "two"),
                       fused, edit)
        rc, out = testlib.run(case, "mppicDenseFoam")
        cases[fused] = case
        line = pass_line(out)
        want = expect if fused else "two passes (sums, then move): " \
            "fusedParcelPass false"
        check("fusedPass.%s.%s.log" % (label, "fused" if fused else "two"),
              line.startswith(want), "(%s)" % line)
        if fused and one_loop is not None:
            share = one_loop_share(out)
            check("fusedPass.%s.oneLoop" % label, share >= one_loop,
                  "(%.1f%% of chunk moves in one loop, want >= %g%%)"
                  % (share, one_loop))
    a, b = cases[False], cases[True]
    worst = 0.0
    for field in ("alpha.particles", "alphaRho.air"):
        fa = foamio.read_field(os.path.join(a, foamio.time_dir(a, end), field))
        fb = foamio.read_field(os.path.join(b, foamio.time_dir(b, end), field))
        scale = max(np.max(np.abs(fa)), 1e-300)
        worst = max(worst, float(np.max(np.abs(fa - fb)))/scale)
    pa, pb = foamio.parcels(a, end), foamio.parcels(b, end)
    same_parcels = (len(pa["axialPosition"]) == len(pb["axialPosition"])
                    and np.array_equal(np.sort(pa["nParticle"]),
                                       np.sort(pb["nParticle"])))
    dx = float(np.max(np.abs(np.sort(pa["axialPosition"]) - np.sort(pb["axialPosition"])))) \
        if same_parcels else np.inf
    check("fusedPass.%s.fields" % label, worst < 1e-9,
          "(max relative difference of theta and eps rho_G %.2e)" % worst)
    check("fusedPass.%s.parcels" % label, same_parcels and dx < 1e-9,
          "(max position difference %.2e m)" % dx)


def reason(sizes, expect):
    """The tertiary mixture runs a few steps; its log says why two passes."""
    case = testlib.copy_case("tertiarySettling", "tertiary_" + sizes)
    testlib.set_selectors(os.path.join(case, "constant", "cloudProperties"),
                          {"sizes": sizes})
    set_entries(os.path.join(case, "system", "controlDict"),
                {"endTime": 0.05})
    testlib.run(case, "blockMesh")
    rc, out = testlib.run(case, "mppicDenseFoam")
    line = pass_line(out)
    check("fusedPass.tertiary.%s.log" % sizes, expect in line, "(%s)" % line)


def main():
    compare("granularSedimentation", "granular")
    compare("binarySeparation", "binary")
    compare("granularSedimentationGmsh", "gmsh")
    compare("granularSedimentation", "sparseStress", edit=sparse_stress)
    compare("granularSedimentationGmsh", "gmshSparseStress", edit=sparse_stress)
    compare("granularSedimentation", "granularDense", edit=dense,
            one_loop=90)
    compare("binarySeparation", "binaryDense", edit=dense, one_loop=50)
    compare("granularSedimentation", "freeFallDense", edit=free_fall_dense,
            one_loop=50, end=0.34)
    compare("granularSedimentation", "twoSets", edit=two_sets,
            expect="fused (one pass a step; drag per species and cell, "
                   "nParticle per parcel")
    reason("monodisperse", "two passes (sums, then move): the drag depends"
           " on the slip velocity")
    reason("distributed", "two passes (sums, then move): the drag depends"
           " on the slip velocity")
    testlib.finish()


if __name__ == "__main__":
    main()
