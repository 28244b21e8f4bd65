"""The filtered stress coupling (stressInterpolation filtered, doc/scheme.md
5.2.1): the stress accelerations of three faces, inside the grid solve.

- fine grid: problem 8 on 1600 cells (16000 parcels, 1 s, the stability
  matrix's fine1600 case): the standard deviation of theta over the slab
  at 1 s (0.62-0.85 m) at most 0.02, issue 16's bound (the face force
  gives 0.126 there, stability.md); the prototype of the scheme gave
  1.4e-4;
- problem 8 at 60 s on 50 cells: every parcel below 1e-4 m/s (no stray
  parcel allowed), the wall-cell theta within 0.5% and the theta = 0.35
  level within 1 mm of the hat-sampled static profile (stability
  .static_bed; issue 16's tolerances), and no growth over the last 10 s
  (stability.no_growth);
- P_s 50 on 50 cells, 60 s: every parcel below 1e-4 m/s, the wall theta
  within 0.5% of the static profile's;
- P_s 500 on 50 cells, 60 s, self-force cap 0.9: the wall theta within
  0.5% (doc/scheme.md 5.2.1: the topmost lone parcels of the tail still
  chatter, so rest is reported, not asserted);
- the same limits as the face force: filterResponse 1 and selfForceCap 0
  is the paper's face force with the end half segments' force of face 1
  (section 4.2): problem 8 to 2 s equals stressInterpolation face to
  1e-12 in theta (round-off: the stress enters the fluxes as separate
  sums);
- restart: 2 s restarted from 1 s writes theta, the parcels' positions
  and velocities at 2 s byte-identical to the uninterrupted run's;
- parallel: 2 s on two processors (the bed split between them) equals
  the serial run to 1e-12 in theta.
Bad input of filteredCoeffs is in tests/test_badInput.py.
"""
import filecmp
import os
import shutil

import numpy as np

import testlib
from testlib import check
import foamio
import stability

ROOT = os.path.join(testlib.SCRATCH, "filteredStress")
FILTERED = {"stressInterpolation": "filtered"}


def run(spec):
    res = stability.run_one(spec, root=ROOT)
    ok = res["rc"] == 0 and res["outcome"] == "holds"
    check("filtered.%s.runs" % spec["name"], ok, res["outcome"])
    return res


def analytic(res, prefix):
    for a in res["analytic"]:
        check("filtered.%s.%s" % (prefix, a["label"]), a["ok"], a["text"])


def level_within_mm(case, spec):
    """The theta = 0.35 level within 1 mm of the hat-sampled profile's."""
    out = stability.static_bed(case, spec)
    for o in out:
        if o["label"] == "level0.35" and o["ours"] is not None:
            o["ok"] = bool(abs(o["ours"] - o["ref"]) <= 1e-3)
            o["text"] = "level0.35 %.5g vs %.5g m (tol 1 mm)" % (
                o["ours"], o["ref"])
    return out


def fine_grid():
    n = 16000
    spec = stability.base_spec(
        name="fine1600", cells=1600, endTime=1, writeInterval=0.25,
        cloud=FILTERED,
        injection=[{"species": "particles", "nParcels": n, "start": 0.5,
                    "end": 1.0, "nParticle": 47746.0*500/n}],
        checks=[lambda c, s: stability.smooth_slug(c, s, tol=0.02)])
    analytic(run(spec), "fine1600")


def beds():
    spec = stability.base_spec(
        name="problem8", cloud=FILTERED,
        checks=[level_within_mm, stability.max_speed, stability.no_growth])
    analytic(run(spec), "problem8")
    for ps, cap_rest in ((50, True), (500, False)):
        spec = stability.base_spec(
            name="Ps%d" % ps, cloud=FILTERED,
            stress={"type": "HarrisCrighton", "Ps": ps, "alphaPacked": 0.7},
            checks=[lambda c, s: stability.static_bed(c, s)[:1]]
            + ([stability.max_speed] if cap_rest else []))
        res = run(spec)
        analytic(res, "Ps%d" % ps)
        if not cap_rest:
            r = stability.max_speed(res["case"], spec)[0]
            print("INFO: Ps%d %s (not asserted: doc/scheme.md 5.2.1)"
                  % (ps, r["text"]))


def two_seconds(name, cloud, **kw):
    spec = stability.base_spec(name=name, cloud=cloud, endTime=2,
                               writeInterval=1, **kw)
    case = stability.make_case(spec, root=ROOT)
    rc, _, log = stability.run_solver(case)
    check("filtered.%s.runs" % name, rc == 0, "(exit %d)" % rc)
    return case, spec


def face_limit():
    face, _ = two_seconds("face2s", {"stressInterpolation": "face"})
    lim, _ = two_seconds("limit2s", {"stressInterpolation": "filtered",
                                     "filteredCoeffs": {"filterResponse": 1,
                                                        "selfForceCap": 0}})
    for t in (1, 2):
        a = foamio.profile(face, t)[1]
        b = foamio.profile(lim, t)[1]
        d = float(np.max(np.abs(a - b)))
        check("filtered.faceLimit.theta(%gs)" % t, d <= 1e-12,
              "max |dtheta| %.3g (tol 1e-12)" % d)


def restart():
    ref, spec = two_seconds("restartRef", FILTERED)
    case = os.path.join(ROOT, "restart")
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(ref, case, ignore=shutil.ignore_patterns("2", "log.*"))
    rc, _, _ = stability.run_solver(case)
    check("filtered.restart.runs", rc == 0, "(exit %d)" % rc)
    for rel in ("alpha.particles", "lagrangian/particles/positions",
                "lagrangian/particles/U"):
        a, b = os.path.join(ref, "2", rel), os.path.join(case, "2", rel)
        same = os.path.exists(b) and filecmp.cmp(a, b, shallow=False)
        check("filtered.restart.%s" % rel.split("/")[-1], same,
              "byte-identical at 2 s after a restart at 1 s")


def parallel():
    import test_parallel
    with open(os.path.join(testlib.ROOT, "tutorials", "granularSedimentation",
                           "constant", "cloudProperties")) as f:
        text = f.read()
    cloud = text[text.index("}") + 1:] + "\nstressInterpolation filtered;\n"
    serial = test_parallel.prepare("filteredSerial", 2, cloud=cloud, cut=0.75)
    par = test_parallel.prepare("filteredParallel", 2, cloud=cloud, cut=0.75)
    for case in (serial, par):
        testlib.set_entries(os.path.join(case, "system", "controlDict"),
                            {"writeInterval": 1})
    test_parallel.run_serial(serial)
    test_parallel.run_parallel(par)
    a = foamio.profile(serial, 2)[1]
    b = foamio.profile(par, 2)[1]
    d = float(np.max(np.abs(a - b)))
    check("filtered.parallel.theta(2s)", d <= 1e-12,
          "max |dtheta| %.3g against serial, the slug split at 0.75 m "
          "(tol 1e-12)" % d)


if __name__ == "__main__":
    shutil.rmtree(ROOT, ignore_errors=True)
    fine_grid()
    beds()
    face_limit()
    restart()
    parallel()
    testlib.finish()
