"""The drag per parcel in the fused pass's vector kernels against the
two-pass scheme, on every instruction-set path.

Where D depends on the slip velocity (ORourke with ReynoldsTerm true) or
the radii vary within a species (radiusRange), the parcel stages evaluate
D per parcel in the vector kernels (simdKernels::provisional,
dragSums and moveDragged), the sums and then the move with the D of
the sums; fusedParcelPass false keeps the scalar two passes, the
reference. Re^(2/3) is std::cbrt(Re^2) there and dragLaw::twoThirdsPower
(a cubic correction and a Newton step, within 8.1e-12) in the kernels, and the kernels add the
sums of a chunk in one or two segments in eight lanes where the two passes
add parcel by parcel, so the two differ by round-off amplified over the
steps; with no Re term and chunks over many segments (500 parcels: the
sums parcel by parcel, in the two passes' order) nothing differs and the
runs must be identical to the last bit.

Cases (granular sedimentation, problem 8, 50 cells): the Re^(2/3) term
(500 parcels: chunks over many segments, the kernels' reading path),
the same with 20 times the parcels (chunks in one or two segments: the
selecting path and the sums in lanes), radii 0.8-1.2 mm in one species
with and without the Re term, and without it with 20 times the parcels.
Each runs under fusedParcelPass false and under MPPIC_SIMD scalar, sse2
(neon on aarch64), avx2 and avx512 (a path this processor cannot run, or
the library lacks, prints SKIP and is not counted):

- the log names the pass (fused kernels, drag per parcel, and why);
- theta, eps rho_G, M and p at the end time, and every parcel's position
  and velocity, within 1e-9 of the two-pass run (relative to the largest
  value of each; positions relative to the 1 m column); radiusRange
  without the Re term: every written file equals the two-pass run's,
  bitwise;
- every vector path's written files equal the scalar path's, bitwise.

And the Re case on 2 ranks (fused against two passes, 1e-9) and its
restart, at 500 parcels and at 20 times as many: 0-T/2-T s equals 0-T s,
bitwise.
"""
import filecmp
import hashlib
import os
import re
import shutil

import numpy as np

import testlib
from testlib import check, set_entries, add_entries, get_entry
import foamio

PATHS = ["scalar", "sse2", "neon", "avx2", "avx512"]
FIELDS = ["alpha.particles", "alphaRho.air", "alphaRhoUf.air", "p"]
MPIRUN = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", "2"]


def reynolds(cp):
    set_entries(cp, {"drag/ReynoldsTerm": "true"})


def dense(cp, factor=20):
    set_entries(cp, {
        "injection/slug/nParcels":
            int(get_entry(cp, "injection/slug/nParcels"))*factor,
        "injection/slug/nParticle":
            float(get_entry(cp, "injection/slug/nParticle"))/factor})


def radius_range(cp):
    add_entries(cp, {"injection/slug/radiusRange": "(8e-4 1.2e-3)"})


CASES = [
    # name, edits, end time, why the drag is per parcel, bitwise
    ("reynolds", [reynolds], 1.0, "the drag depends on the slip velocity",
     False),
    ("reynoldsDense", [reynolds, dense], 0.2,
     "the drag depends on the slip velocity", False),
    ("radiusRange", [radius_range], 1.0, "radii vary within a species",
     True),
    ("radiusRangeDense", [radius_range, dense], 0.2,
     "radii vary within a species", False),
    ("radiusRangeReynolds", [radius_range, reynolds], 0.5,
     "the drag depends on the slip velocity", False),
]


def prepare(name, edits, end, write=None, fused=True):
    case = testlib.copy_case("granularSedimentation", name)
    # the upwind void fraction: the drag is per parcel for the case's own
    # reason only (the default's interpolated one: test_dragVoidFraction)
    testlib.paper_coupling(case)
    ctrl = os.path.join(case, "system", "controlDict")
    set_entries(ctrl, {"endTime": end, "writeInterval": write or end})
    testlib.remove_entries(ctrl, "functions")
    cp = os.path.join(case, "constant", "cloudProperties")
    for edit in edits:
        edit(cp)
    if not fused:
        add_entries(cp, {"fusedParcelPass": "false"})
    testlib.run(case, "blockMesh")
    return case


def solve(case, path=None, parallel=False):
    """(exit code, log) of mppicDenseFoam with MPPIC_SIMD=path."""
    if path:
        os.environ["MPPIC_SIMD"] = path
    try:
        cmd = (MPIRUN + ["mppicDenseFoam", "-parallel"] if parallel
               else ["mppicDenseFoam"])
        return testlib.run(case, *cmd, log="log." + (path or "run"),
                           check_rc=False)
    finally:
        os.environ.pop("MPPIC_SIMD", None)


def pass_line(out):
    m = re.search(r"Parcel pass: (.*)", out)
    return m.group(1) if m else ""


def outputs(case):
    """md5 of every file of the time folders."""
    sums = {}
    for root, _, files in os.walk(case):
        rel = os.path.relpath(root, case)
        if not re.match(r"^[0-9][0-9.e+-]*$", rel.split(os.sep)[0]):
            continue
        for f in files:
            with open(os.path.join(root, f), "rb") as fh:
                sums[os.path.join(rel, f)] = hashlib.md5(fh.read()).hexdigest()
    return sums


def difference(a, b, end):
    """Largest relative difference of the fields and parcels at end."""
    worst = {}
    for f in FIELDS:
        fa = foamio.read_field(os.path.join(a, foamio.time_dir(a, end), f))
        fb = foamio.read_field(os.path.join(b, foamio.time_dir(b, end), f))
        scale = max(float(np.max(np.abs(fa))), 1e-300)
        worst[f] = float(np.max(np.abs(fa - fb)))/scale
    pa, pb = foamio.parcels(a, end), foamio.parcels(b, end)
    if len(pa["axialPosition"]) != len(pb["axialPosition"]):
        return {"parcels": np.inf}
    # the parcels in the order of position (a processor's order may differ)
    ia = np.lexsort((pa["U"][:, 1], pa["axialPosition"]))
    ib = np.lexsort((pb["U"][:, 1], pb["axialPosition"]))
    worst["x"] = float(np.max(np.abs(pa["axialPosition"][ia]
                                     - pb["axialPosition"][ib])))/1.0
    va, vb = pa["U"][ia, 1], pb["U"][ib, 1]
    worst["v"] = float(np.max(np.abs(va - vb)))/max(
        float(np.max(np.abs(va))), 1e-300)
    return worst


def describe(worst):
    return ", ".join("%s %.1e" % (k, v) for k, v in worst.items())


def main():
    reference = {}
    for name, edits, end, why, bitwise in CASES:
        two = prepare(name + "_two", edits, end, fused=False)
        rc, out = solve(two)
        check("fusedDrag.%s.twoPass" % name, rc == 0 and pass_line(out)
              .startswith("two passes (sums, then move): fusedParcelPass"
                          " false"), "(exit %d; %s)" % (rc, pass_line(out)))
        reference[name] = two
        scalar = None
        for path in PATHS:
            case = prepare("%s_%s" % (name, path), edits, end)
            rc, out = solve(case, path)
            if rc != 0 and ("cannot run that instruction-set path" in out
                            or "not a path of this library" in out):
                print("SKIP: fusedDrag.%s.%s the %s path does not run here"
                      " (not counted)" % (name, path, path), flush=True)
                continue
            want = "fused kernels, drag per parcel (%s" % why
            check("fusedDrag.%s.%s.log" % (name, path),
                  rc == 0 and pass_line(out).startswith(want)
                  and "Parcel loops: %s" % path in out,
                  "(exit %d; %s)" % (rc, pass_line(out)))
            if rc != 0:
                continue
            worst = difference(two, case, end)
            check("fusedDrag.%s.%s.twoPass" % (name, path),
                  max(worst.values()) < 1e-9,
                  "(against fusedParcelPass false at %g s: %s; want < 1e-9)"
                  % (end, describe(worst)))
            if bitwise:
                ref, got = outputs(two), outputs(case)
                differ = sorted(f for f in set(ref) | set(got)
                                if ref.get(f) != got.get(f))
                check("fusedDrag.%s.%s.twoPassBitwise" % (name, path),
                      len(ref) > 0 and not differ,
                      "(no Re term, chunks over many segments: %d of %d"
                      " files differ from fusedParcelPass false's)"
                      % (len(differ), len(ref)))
            if path == "scalar":
                scalar = outputs(case)
            elif scalar is not None:
                got = outputs(case)
                differ = sorted(f for f in set(scalar) | set(got)
                                if scalar.get(f) != got.get(f))
                check("fusedDrag.%s.%s.scalar" % (name, path),
                      not differ,
                      "(%d of %d files differ from the scalar path's%s)"
                      % (len(differ), len(scalar),
                         (": " + ", ".join(differ[:3])) if differ else ""))

    # Two ranks: the Re case, fused against two passes (both parallel)
    runs = {}
    for fused in (False, True):
        case = prepare("reynoldsPar_%s" % ("fused" if fused else "two"),
                       [reynolds], 1.0, fused=fused)
        with open(os.path.join(case, "system", "decomposeParDict"), "w") as f:
            f.write("FoamFile { version 2.0; format ascii; class dictionary;"
                    " object decomposeParDict; }\nnumberOfSubdomains 2;\n"
                    "method simple;\nsimpleCoeffs { n (1 2 1); }\n")
        testlib.run(case, "decomposePar", "-force")
        rc, out = solve(case, parallel=True)
        testlib.run(case, "reconstructPar", "-latestTime")
        runs[fused] = case
        check("fusedDrag.parallel.%s.log" % ("fused" if fused else "two"),
              rc == 0 and pass_line(out).startswith(
                  "fused kernels, drag per parcel" if fused else
                  "two passes"), "(exit %d; %s)" % (rc, pass_line(out)))
    worst = difference(runs[False], runs[True], 1.0)
    check("fusedDrag.parallel.twoPass", max(worst.values()) < 1e-9,
          "(2 ranks, against fusedParcelPass false at 1 s: %s)"
          % describe(worst))
    worst = difference(reference["reynolds"], runs[True], 1.0)
    check("fusedDrag.parallel.serial", max(worst.values()) < 1e-9,
          "(2 ranks against 1 rank at 1 s: %s)" % describe(worst))

    # Restart: 0-T/2 s, then T/2-T s, equals 0-T s bitwise (sparse: the
    # sums parcel by parcel; dense: theta^{n+1} in lanes, as a restart sums
    # theta from the parcels)
    files = FIELDS + [os.path.join("lagrangian", "particles", f)
                      for f in ("axialPosition", "U")]
    for name, edits, end in (("", [reynolds], 1.0),
                             ("Dense", [reynolds, dense], 0.2)):
        full = prepare("reynolds%sFull" % name, edits, end, write=end/2)
        solve(full)
        part = prepare("reynolds%sRestart" % name, edits, end/2)
        solve(part)
        set_entries(os.path.join(part, "system", "controlDict"),
                    {"endTime": end, "writeInterval": end/2})
        rc, out = solve(part)
        t = foamio.time_dir(full, end)
        same = rc == 0 and all(
            filecmp.cmp(os.path.join(full, t, f), os.path.join(part, t, f),
                        shallow=False) for f in files)
        check("fusedDrag.restart%s" % name, same,
              "(fields and parcels at %g s of 0-%g-%g s equal those of"
              " 0-%g s, bitwise)" % (end, end/2, end, end))
    testlib.finish()


if __name__ == "__main__":
    main()
