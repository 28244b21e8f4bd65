"""dragVoidFraction interpolated (doc/scheme.md 3.2): the drag's
void-fraction factors at the parcel's hat weights in place of the upwind
cell's [33].

- one formula on every path: problem 8 to 5 s with the per-parcel drag
  kernels (forced to each instruction-set path) writes files
  byte-identical to the scalar two passes (fusedParcelPass false): without
  the Re term every path evaluates the same elementwise operations;
- the default stays the paper's with every coupling: dragVoidFraction
  upwind written out gives files byte-identical to a case without the
  keyword, with the default coupling (conservative) and with
  stressInterpolation face; the log names it (doc/scheme.md 5.2.3: with the
  default coupling the interpolated void fraction lets the tertiary
  mixture's sediments over-pack);
- problem 8 to 60 s: every parcel below 1e-4 m/s, the lone parcels above
  the bed included (no stray allowed: stability.max_speed), the wall-cell
  theta within 0.5% and the theta = 0.35 level within one cell of the
  hat-sampled static profile (stability.static_bed);
The liquid bed, whose tutorial uses dragVoidFraction interpolated, is in
tests/test_liquidFluidizedBed.py.
Bad input is in tests/test_badInput.py.
"""
import filecmp
import os
import shutil

import testlib
from testlib import check
import stability

ROOT = os.path.join(testlib.SCRATCH, "dragVoidFraction")
INTERP = {"dragVoidFraction": "interpolated"}


def same_tree(a, b):
    """The written files of case a (time directories after 0, logs aside)
    that case b lacks or writes differently; a list naming "no files" if
    there are none to compare."""
    diff, n = [], 0
    for t in os.listdir(a):
        try:
            if float(t) <= 0:
                continue
        except ValueError:
            continue
        for d, _, files in os.walk(os.path.join(a, t)):
            for f in files:
                pa = os.path.join(d, f)
                pb = os.path.join(b, os.path.relpath(pa, a))
                n += 1
                if not (os.path.exists(pb)
                        and filecmp.cmp(pa, pb, shallow=False)):
                    diff.append(os.path.relpath(pa, a))
    return diff if n else ["no files"]


def five_seconds(name, cloud, env=None, skip_unavailable=False):
    spec = stability.base_spec(name=name, cloud=cloud, endTime=5,
                               writeInterval=1)
    case = stability.make_case(spec, root=ROOT)
    rc, _, log = stability.run_solver(case, env=env)
    if rc != 0 and skip_unavailable and (
            "cannot run that instruction-set path" in log
            or "not a path of this library" in log):
        print("SKIP: dragEps.%s this processor or library has no such path "
              "(not counted)" % name, flush=True)
        return None
    check("dragEps.%s.runs" % name, rc == 0, "(exit %d)" % rc)
    return case


def paths():
    two = five_seconds("twoPass", dict(INTERP, fusedParcelPass=False))
    for path in ("avx512", "avx2", "sse2", "neon", "scalar"):
        env = dict(os.environ, MPPIC_SIMD=path)
        case = five_seconds("kernels_" + path, INTERP, env,
                            skip_unavailable=True)
        if case is None:
            continue
        d = same_tree(two, case)
        check("dragEps.kernels.%s" % path, not d,
              "%d written files differ from the scalar two passes' (of "
              "the 5 written times)%s"
              % (len(d), (": " + ", ".join(d[:3])) if d else ""))


def default_unchanged():
    """upwind by default, with the default coupling and with the paper's
    face force; the log names the choice."""
    for tag, cloud in (("", {}), ("Face", {"stressInterpolation": "face"})):
        a = five_seconds("noKeyword" + tag, cloud)
        b = five_seconds("upwind" + tag, dict(cloud, dragVoidFraction="upwind"))
        d = same_tree(a, b)
        with open(os.path.join(a, "log.mppicDenseFoam")) as f:
            logged = "dragVoidFraction upwind" in f.read()
        check("dragEps.upwindIsDefault" + tag, not d and logged,
              "(%s: %d written files differ from the case with "
              "dragVoidFraction upwind; log names it: %s)"
              % (cloud or "default coupling", len(d), logged))


def bed():
    spec = stability.base_spec(name="problem8", cloud=INTERP,
                               checks=[stability.static_bed,
                                       stability.max_speed])
    res = stability.run_one(spec, root=ROOT)
    check("dragEps.problem8.runs", res["outcome"] == "holds", res["outcome"])
    for a in res["analytic"]:
        check("dragEps.problem8.%s" % a["label"], a["ok"], a["text"])


if __name__ == "__main__":
    shutil.rmtree(ROOT, ignore_errors=True)
    paths()
    default_unchanged()
    bed()
    testlib.finish()
