"""Every instruction-set path of the parcel loops against the scalar one,
bit for bit, on whatever machine runs the tests.

The library compiles its parcel loops (simdKernels: the fused kernel, the
lane sums of the run sums, the sort check) once per instruction set and
takes the widest the processor runs; MPPIC_SIMD forces one. Each case runs
under MPPIC_SIMD=scalar and under every other path, and every file the
run writes (fields, parcels, sampled lines) must be the same bytes:

- granular sedimentation with 100 times the parcels (about 1000 a cell:
  nearly every chunk takes the fused kernel's one-loop path; the bed on
  the wall takes the reflecting loops),
- binary separation with 100 times the parcels (two species, chunks of
  several species and segments),
- the dispersed slug in two sets of different nParticle (nParticle per
  parcel: the run sums of differing volumes);
- granular sedimentation with 100 times the parcels, stressInterpolation
  conservative and dragVoidFraction interpolated (the drag per parcel:
  the sums, those of the weights among them, in lanes), the same with the
  Re^(2/3) term (the sums per parcel), and with the upwind void fraction
  (the fused pass; the sums of the weights in the drag per parcel's
  lanes, a pass of their own).
The first two state the paper's coupling (stressInterpolation face), which
takes the fused pass.

A path this processor cannot run is not counted: the solver refuses it
(FatalError naming MPPIC_SIMD) and the test prints a SKIP line saying so.
The log must name the path taken, in its start and in its timing summary,
and a name that is no path must stop the run.
"""
import hashlib
import os
import re

import testlib
from testlib import add_entries, check, set_entry

PATHS = ["avx512", "avx2", "sse2", "neon"]


def prepare(tutorial, name, end, edit):
    case = testlib.copy_case(tutorial, name)
    ctrl = os.path.join(case, "system", "controlDict")
    set_entry(ctrl, "endTime", end)
    set_entry(ctrl, "writeInterval", end/2)
    edit(os.path.join(case, "constant", "cloudProperties"))
    testlib.run(case, "blockMesh")
    return case


def scale(cp, factor, numbers):
    """nParcels times factor, each nParticle in numbers divided by it."""
    with open(cp) as f:
        text = f.read()
    text = re.sub(r"(nParcels\s+)(\d+);",
                  lambda m: "%s%d;" % (m.group(1), int(m.group(2))*factor),
                  text)
    for n in numbers:
        text = text.replace("nParticle   %s;" % n,
                            "nParticle   %r;" % (float(n)/factor))
    with open(cp, "w") as f:
        f.write(text)


def two_sets(cp):
    """The slug as two sets of one species with different nParticle."""
    with open(cp) as f:
        text = f.read()
    start = text.index("injection")
    text = text[:start] + """injection
{
    lower
    {
        species     particles;
        nParcels    2500;
        start       0.5;
        end         0.75;
        nParticle   4774.6;
    }
    upper
    {
        species     particles;
        nParcels    1250;
        start       0.75;
        end         1.0;
        nParticle   9549.2;
    }
}
"""
    with open(cp, "w") as f:
        f.write(text)


def paper(edit):
    """edit, in the paper's coupling (stressInterpolation face): the drag
    per species and cell, the fused pass and its kernels."""
    def edited(cp):
        edit(cp)
        testlib.paper_coupling(os.path.dirname(os.path.dirname(cp)))
    return edited


def conservative(cp, eps, reynolds):
    """100 times the parcels, the conservative coupling with the drag void
    fraction eps, with the Re term or not."""
    scale(cp, 100, ["47746"])
    add_entries(cp, {"stressInterpolation": "conservative",
                     "dragVoidFraction": eps})
    set_entry(cp, "drag/ReynoldsTerm", "true" if reynolds else "false")


CASES = [
    ("granularSedimentation", "granular", 0.4,
     paper(lambda cp: scale(cp, 100, ["47746"]))),
    ("binarySeparation", "binary", 0.2,
     paper(lambda cp: scale(cp, 100, ["47760", "5970"]))),
    ("dispersedSlug", "slugSets", 0.4, two_sets),
    ("granularSedimentation", "granularCons", 0.4,
     lambda cp: conservative(cp, "interpolated", False)),
    ("granularSedimentation", "granularConsRe", 0.4,
     lambda cp: conservative(cp, "interpolated", True)),
    ("granularSedimentation", "granularConsUpwind", 0.4,
     lambda cp: conservative(cp, "upwind", False)),
]


def outputs(case):
    """md5 of every file in the time folders and postProcessing."""
    sums = {}
    for root, _, files in os.walk(case):
        rel = os.path.relpath(root, case)
        top = rel.split(os.sep)[0]
        if not (re.match(r"^[0-9][0-9.e+-]*$", top) or top == "postProcessing"):
            continue
        for f in files:
            with open(os.path.join(root, f), "rb") as fh:
                sums[os.path.join(rel, f)] = hashlib.md5(fh.read()).hexdigest()
    return sums


def solve(case, path):
    """Run mppicDenseFoam with MPPIC_SIMD=path."""
    os.environ["MPPIC_SIMD"] = path
    try:
        return testlib.run(case, "mppicDenseFoam", log="log." + path,
                           check_rc=False)
    finally:
        del os.environ["MPPIC_SIMD"]


def main():
    for tutorial, name, end, edit in CASES:
        case = prepare(tutorial, name + "_scalar", end, edit)
        rc, out = solve(case, "scalar")
        ref = outputs(case)
        ok = rc == 0 and len(ref) > 0
        check("simd.%s.scalar" % name, ok and
              "Parcel loops: scalar" in out and
              "parcel loops scalar" in out,
              "(exit %d, %d files written, path named in the log)"
              % (rc, len(ref)))
        if not ok:
            continue
        for path in PATHS:
            case = prepare(tutorial, name + "_" + path, end, edit)
            rc, out = solve(case, path)
            if rc != 0 and "cannot run that instruction-set path" in out:
                print("SKIP: simd.%s.%s this processor cannot run the %s "
                      "path (not counted)" % (name, path, path), flush=True)
                continue
            if rc != 0 and "not a path of this library" in out:
                print("SKIP: simd.%s.%s the library has no %s path on this "
                      "architecture (not counted)" % (name, path, path),
                      flush=True)
                continue
            got = outputs(case)
            differ = sorted(f for f in set(ref) | set(got)
                            if ref.get(f) != got.get(f))
            check("simd.%s.%s" % (name, path),
                  rc == 0 and not differ and
                  "Parcel loops: %s" % path in out and
                  "parcel loops %s" % path in out,
                  "(exit %d; %d of %d files differ from the scalar path's%s)"
                  % (rc, len(differ), len(ref),
                     (": " + ", ".join(differ[:3])) if differ else ""))

    # A name that is no path stops the run, naming the variable
    case = testlib.copy_case("granularSedimentation", "simdBad")
    set_entry(os.path.join(case, "system", "controlDict"), "endTime", 0.01)
    testlib.run(case, "blockMesh")
    rc, out = solve(case, "avx1024")
    check("simd.unknownPath", rc != 0 and "FOAM FATAL" in out and
          "MPPIC_SIMD" in out and "avx1024" in out,
          "(exit %d; FatalError names MPPIC_SIMD and its value)" % rc)
    testlib.finish()


if __name__ == "__main__":
    main()
