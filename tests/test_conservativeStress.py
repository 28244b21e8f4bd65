"""The conservative stress coupling (stressInterpolation conservative with
dragVoidFraction interpolated, doc/scheme.md 5.2.2): the filtered weights
over the parcels' own deposit, position-dependent where dilute, inside the
grid solve. Each check below is one of issue 16's:

- fine grid: problem 8 on 1600 cells (16000 parcels, 1 s): the standard
  deviation of theta over the slab at 1 s (0.62-0.85 m) at most 0.02 (the
  face force gives 0.126 there, stability.md);
- problem 8 at 60 s on 50 cells: every parcel below 1e-4 m/s, none
  allowed to stray, the wall-cell theta within 0.5% and the theta = 0.35
  level within 1 mm of the hat-sampled static profile, no growth over the
  last 10 s, and from 20 s on (the bed formed) neither the largest parcel
  speed of a second nor the kinetic energy at a write ever rises
  (stability.decays_from; the face force's energy rises again at 27, 29,
  35 and 36 s);
- P_s 50 and P_s 500 on 50 cells, 60 s: every parcel below 1e-4 m/s (the
  lone parcels at the top of the P_s 500 tail included) and the wall theta
  within 0.5% of the static profile's;
- the fluidizationCurve bed at 0.9 U_mf (the gas carries 90% of the bed
  at minimum fluidization), 120 s: the distributor's pressure drop equals
  the bed's weight less the stress it puts on the distributor within 0.5%
  (the particles' stress force conserves momentum: filtered's grid-mean
  theta* gives 6 to 9% here), the surface within 3 mm of the ODE's, and
  every parcel below 1e-4 m/s;
- the limit: diluteBelow 0 (denseAbove 1e-9) is the filtered coupling
  with selfForceCap 0 (theta* = theta_W): problem 8 to 2 s to 1e-12 in
  theta;
- restart: 2 s restarted from 1 s byte-identical; parallel: 2 s on two
  processors against serial to 1e-12 in theta.
Bad input of conservativeCoeffs is in tests/test_badInput.py.
"""
import filecmp
import os
import shutil

import numpy as np

import testlib
from testlib import check
import foamio
import stability

ROOT = os.path.join(testlib.SCRATCH, "conservativeStress")
COUPLING = {"stressInterpolation": "conservative",
            "dragVoidFraction": "interpolated"}


def run(spec):
    res = stability.run_one(spec, root=ROOT)
    ok = res["rc"] == 0 and res["outcome"] == "holds"
    check("conservative.%s.runs" % spec["name"], ok, res["outcome"])
    return res


def analytic(res, prefix):
    for a in res["analytic"]:
        check("conservative.%s.%s" % (prefix, a["label"]), a["ok"], a["text"])


def level_within_mm(case, spec):
    """The theta = 0.35 level within 1 mm of the hat-sampled profile's."""
    out = stability.static_bed(case, spec)
    for o in out:
        if o["label"] == "level0.35" and o["ours"] is not None:
            o["ok"] = bool(abs(o["ours"] - o["ref"]) <= 1e-3)
            o["text"] = "level0.35 %.5g vs %.5g m (tol 1 mm)" % (
                o["ours"], o["ref"])
    return out


def surface_within_3mm(case, spec):
    """The bed surface within 3 mm of the steady ODE bed's (the face force
    gives -1.6 mm, the filtered coupling +14 mm: stability.md)."""
    out = stability.bed_surface(case, spec)
    for o in out:
        if o["ours"] is None:
            continue
        o["ok"] = bool(abs(o["ours"] - o["ref"]) <= 3e-3)
        o["text"] = "surface %.5g vs %.5g m (tol 3 mm)" % (o["ours"], o["ref"])
    return out


def fine_grid():
    n = 16000
    spec = stability.base_spec(
        name="fine1600", cells=1600, endTime=1, writeInterval=0.25,
        cloud=COUPLING,
        injection=[{"species": "particles", "nParcels": n, "start": 0.5,
                    "end": 1.0, "nParticle": 47746.0*500/n}],
        checks=[lambda c, s: stability.smooth_slug(c, s, tol=0.02)])
    analytic(run(spec), "fine1600")


def beds():
    spec = stability.base_spec(
        name="problem8", cloud=COUPLING,
        checks=[level_within_mm, stability.max_speed, stability.no_growth,
                stability.decays_from(20.0)])
    analytic(run(spec), "problem8")
    for ps in (50, 500):
        spec = stability.base_spec(
            name="Ps%d" % ps, cloud=COUPLING,
            stress={"type": "HarrisCrighton", "Ps": ps, "alphaPacked": 0.7},
            checks=[lambda c, s: stability.static_bed(c, s)[:1],
                    stability.max_speed])
        analytic(run(spec), "Ps%d" % ps)
    spec = stability.bed_spec(
        name="bed0.9Umf", U=0.9*stability.U_MF, cloud=COUPLING,
        checks=[stability.bed_balance, surface_within_3mm,
                stability.max_speed])
    analytic(run(spec), "bed0.9Umf")


def two_seconds(name, cloud, **kw):
    spec = stability.base_spec(name=name, cloud=cloud, endTime=2,
                               writeInterval=1, **kw)
    case = stability.make_case(spec, root=ROOT)
    rc, _, log = stability.run_solver(case)
    check("conservative.%s.runs" % name, rc == 0, "(exit %d)" % rc)
    return case, spec


def filtered_limit():
    filt, _ = two_seconds("filtered2s", {
        "stressInterpolation": "filtered",
        "dragVoidFraction": "interpolated",
        "filteredCoeffs": {"selfForceCap": 0}})
    lim, _ = two_seconds("limit2s", dict(COUPLING, conservativeCoeffs={
        "diluteBelow": 0, "denseAbove": 1e-9}))
    for t in (1, 2):
        a = foamio.profile(filt, t)[1]
        b = foamio.profile(lim, t)[1]
        d = float(np.max(np.abs(a - b)))
        check("conservative.filteredLimit.theta(%gs)" % t, d <= 1e-12,
              "max |dtheta| %.3g (tol 1e-12)" % d)


def restart():
    ref, spec = two_seconds("restartRef", COUPLING)
    case = os.path.join(ROOT, "restart")
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(ref, case, ignore=shutil.ignore_patterns("2", "log.*"))
    rc, _, _ = stability.run_solver(case)
    check("conservative.restart.runs", rc == 0, "(exit %d)" % rc)
    for rel in ("alpha.particles", "lagrangian/particles/positions",
                "lagrangian/particles/U"):
        a, b = os.path.join(ref, "2", rel), os.path.join(case, "2", rel)
        same = os.path.exists(b) and filecmp.cmp(a, b, shallow=False)
        check("conservative.restart.%s" % rel.split("/")[-1], same,
              "byte-identical at 2 s after a restart at 1 s")


def parallel():
    import test_parallel
    with open(os.path.join(testlib.ROOT, "tutorials", "granularSedimentation",
                           "constant", "cloudProperties")) as f:
        text = f.read()
    cloud = (text[text.index("}") + 1:]
             + "\nstressInterpolation conservative;\n"
             + "dragVoidFraction interpolated;\n")
    serial = test_parallel.prepare("conservativeSerial", 2, cloud=cloud,
                                   cut=0.75)
    par = test_parallel.prepare("conservativeParallel", 2, cloud=cloud,
                                cut=0.75)
    for case in (serial, par):
        testlib.set_entries(os.path.join(case, "system", "controlDict"),
                            {"writeInterval": 1})
    test_parallel.run_serial(serial)
    test_parallel.run_parallel(par)
    a = foamio.profile(serial, 2)[1]
    b = foamio.profile(par, 2)[1]
    d = float(np.max(np.abs(a - b)))
    check("conservative.parallel.theta(2s)", d <= 1e-12,
          "max |dtheta| %.3g against serial, the slug split at 0.75 m "
          "(tol 1e-12)" % d)


if __name__ == "__main__":
    shutil.rmtree(ROOT, ignore_errors=True)
    fine_grid()
    beds()
    filtered_limit()
    restart()
    parallel()
    testlib.finish()
