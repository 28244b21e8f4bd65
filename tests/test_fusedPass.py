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
- the log names the pass each case gets, and why the drag is per parcel
  (the fused pass's vector kernels, sums then move): the tertiary
  mixture's Re^(2/3) drag depends on the slip velocity (monodisperse and
  distributed);
- radii that vary within a species (radiusRange, Stokes drag): the drag
  per parcel, identical to fusedParcelPass false to the last bit, each
  parcel at its own Stokes terminal velocity (radius_range); one radius:
  fused. (tests/test_fusedDrag.py compares the drag per parcel with the
  two passes on every instruction-set path.)
"""
import filecmp
import os
import re

import numpy as np

import testlib
from testlib import check, set_entries, add_entries, get_entry, keywords
import foamio

END = 1.0


def prepare(tutorial, name, fused, edit=None):
    case = testlib.copy_case(tutorial, name)
    testlib.paper_coupling(case)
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
    set_entries(cp, {"stressInterpolation": "sparse"})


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
    """The tertiary mixture runs a few steps; its log says why the drag is
    per parcel."""
    case = testlib.copy_case("tertiarySettling", "tertiary_" + sizes)
    testlib.paper_coupling(case)
    testlib.set_selectors(os.path.join(case, "constant", "cloudProperties"),
                          {"sizes": sizes})
    set_entries(os.path.join(case, "system", "controlDict"),
                {"endTime": 0.05})
    testlib.run(case, "blockMesh")
    rc, out = testlib.run(case, "mppicDenseFoam")
    line = pass_line(out)
    check("fusedPass.tertiary.%s.log" % sizes, expect in line, "(%s)" % line)


RADIUS_RANGE = """
cloudName       particles;
rho             1000;
species { particles { radius 1.5e-4; } }
drag { type Stokes; }
solidsStress { type none; }
injection
{
    layer
    {
        species     particles;
        nParcels    500;
        start       0.3;
        end         0.9;
        nParticle   10;
        radiusRange (%s);
    }
}
fusedParcelPass %s;
"""


def radius_range():
    """A dilute layer (theta ~ 1e-7) of radii 0.1-0.2 mm (radiusRange) in
    Stokes drag: the fused pass would take one radius per species, so the
    solver evaluates the drag per parcel in the vector kernels, whose
    operations are those of fusedParcelPass false: the two runs are
    identical to the last bit. Physics: by 0.5 s (over 1000
    relaxation times 1/D) each parcel falls at its own Stokes terminal
    velocity g (1 - rho_G/rho_s)/D, D = 9 mu/(2 rho_s r^2) with its own r,
    so the speeds span a factor 4. The scheme's steady state [35] is that
    velocity for any dt; what is left out is the gas counterflow and the
    weight of the particles on the gas pressure, a few theta (seen: 5.5e-7,
    and 5.3e-6 with 10 times the particles), and the spread of rho_G
    (hydrostatic, 1e-4 of rhoRef, times rho_G/rho_s): 1e-5 bounds the
    error. The species' radius for all parcels is off by up to 2.25 times.
    With one radius (radiusRange (r r)) the fused pass is taken."""
    cases = {}
    for label, rr, fused in (("spread", "1e-4 2e-4", "true"),
                             ("spreadTwo", "1e-4 2e-4", "false"),
                             ("oneRadius", "1.5e-4 1.5e-4", "true")):
        case = testlib.copy_case("granularSedimentation",
                                 "radiusRange_" + label)
        with open(os.path.join(case, "constant", "cloudProperties"), "w") as f:
            f.write("FoamFile { version 2.0; format ascii; class dictionary;"
                    " object cloudProperties; }\n"
                    + RADIUS_RANGE % (rr, fused))
        ctrl = os.path.join(case, "system", "controlDict")
        set_entries(ctrl, {"endTime": 0.5, "writeInterval": 0.5})
        testlib.run(case, "blockMesh")
        rc, out = testlib.run(case, "mppicDenseFoam")
        cases[label] = case
        want = {"spread": "fused kernels, drag per parcel (radii vary"
                          " within a species",
                "spreadTwo": "two passes (sums, then move): fusedParcelPass"
                             " false",
                "oneRadius": "fused (one pass a step"}[label]
        line = pass_line(out)
        check("fusedPass.radiusRange.%s.log" % label, line.startswith(want),
              "(%s)" % line)

    a, b = cases["spread"], cases["spreadTwo"]
    files = ["alpha.particles", "alphaRho.air", "alphaRhoUf.air"] + [
        os.path.join("lagrangian", "particles", f)
        for f in ("axialPosition", "U", "d", "nParticle")]
    same = all(filecmp.cmp(os.path.join(a, "0.5", f),
                           os.path.join(b, "0.5", f), shallow=False)
               for f in files)
    check("fusedPass.radiusRange.identical", same,
          "(fields and parcels at 0.5 s equal those of fusedParcelPass"
          " false, bitwise)")

    p = foamio.parcels(a, 0.5)
    r = p["d"]/2
    rhoS, rhoG, mu = 1000.0, 1.0, 2e-2
    g = 9.0                                  # constant/g
    vStokes = -g*(1 - rhoG/rhoS)*2*rhoS*r**2/(9*mu)
    v = p["U"][:, 1]
    err = float(np.max(np.abs(v/vStokes - 1)))
    check("fusedPass.radiusRange.terminalVelocity", err < 1e-5,
          "(%d parcels of radii %.3g-%.3g mm fall at %.3g-%.3g mm/s, each"
          " its Stokes terminal velocity to %.1e)"
          % (r.size, 1e3*r.min(), 1e3*r.max(), -1e3*v.max(), -1e3*v.min(),
             err))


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
    reason("monodisperse", "fused kernels, drag per parcel (the drag"
           " depends on the slip velocity")
    reason("distributed", "fused kernels, drag per parcel (the drag"
           " depends on the slip velocity")
    radius_range()
    testlib.finish()


if __name__ == "__main__":
    main()
