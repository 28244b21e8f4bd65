"""The default stress coupling (stressInterpolation conservative with its
default coefficients and the default dragVoidFraction upwind,
doc/scheme.md 5.2.2 and 5.2.3): the filtered weights over the parcels'
own deposit, a filter response per segment (0.9 where the parcels do not
stream, 0.1 where they do), position-dependent where dilute, inside the
grid solve. Each check below is one of issue 16's:

- fine grid: problem 8 on 1600 cells (16000 parcels, 1 s): the standard
  deviation of theta over the slab at 1 s (0.62-0.85 m) at most 0.02 (the
  face force gives 0.126 there, stability.md);
- problem 8 at 60 s on 50 cells: every parcel below 1e-4 m/s, none
  allowed to stray, the wall-cell theta within 0.5% and the theta = 0.35
  level within 1 mm of the hat-sampled static profile, no growth over the
  last 10 s, and the kinetic energy never above its value when the bed
  formed (the first write below 1% of its peak: stability.settling_energy,
  as tests/test_damping.py; measured: formed at 21 s, at most 0.65 of
  that later, with one rebound of the bed's top segment, 24 -> 25 s, to
  0.12 of it);
- P_s 50 and P_s 500 on 50 cells, 60 s: every parcel below 1e-4 m/s (the
  lone parcels at the top of the P_s 500 tail included) and the wall theta
  within 0.5% of the static profile's;
- the fluidizationCurve bed at 0.9 U_mf (the gas carries 90% of the bed
  at minimum fluidization), 120 s: the distributor's pressure drop equals
  the bed's weight less the stress it puts on the distributor within 0.5%
  (the particles' stress force conserves momentum: filtered's grid-mean
  theta* gives 6 to 9% here), the surface within 3 mm of the ODE's, and
  every parcel below 1e-4 m/s;
- the limit: diluteBelow 0 (denseAbove 1e-9) with one response 0.1
  (filterResponse and streamingResponse) is the filtered coupling with
  selfForceCap 0 (theta* = theta_W): problem 8 to 2 s to 1e-12 in theta
  (both with the interpolated void fraction);
- restart: 2 s restarted from 1 s byte-identical; parallel: 2 s on two
  processors against serial to 1e-12 in theta;
- the weight pass's skips (doc/scheme.md 5.2.2: chunks and blocks of
  parcels none of whose x~ can lie in a segment whose weight sums are
  formed): problem 8 and P_s 500 to 2 s with MPPIC_WEIGHT_SKIP=off (every
  chunk summed) against the default, theta within 1e-12 (a skip that
  dropped a parcel of a dilute segment would move its force by its own
  share); a value other than on and off stops with a FatalError.
Bad input of conservativeCoeffs is in tests/test_badInput.py.
"""
import os
import shutil

import testlib
import stability
from couplinglib import Coupling, level_within_mm, fine1600

ROOT = os.path.join(testlib.SCRATCH, "conservativeStress")
COUPLING = {"stressInterpolation": "conservative"}
C = Coupling("conservative", ROOT, COUPLING)


def surface_within_3mm(case, spec):
    """The bed surface within 3 mm of the steady ODE bed's (the face force
    gives -1.6 mm, the filtered coupling +14 mm: doc/scheme.md 5.2.2)."""
    out = stability.bed_surface(case, spec)
    for o in out:
        if o["ours"] is None:
            continue
        o["ok"] = bool(abs(o["ours"] - o["ref"]) <= 3e-3)
        o["text"] = "surface %.5g vs %.5g m (tol 3 mm)" % (o["ours"], o["ref"])
    return out


def beds():
    spec = stability.base_spec(
        name="problem8", cloud=COUPLING,
        checks=[level_within_mm, stability.max_speed, stability.no_growth,
                stability.settling_energy])
    C.analytic(C.run(spec), "problem8")
    for ps in (50, 500):
        spec = stability.base_spec(
            name="Ps%d" % ps, cloud=COUPLING,
            stress={"type": "HarrisCrighton", "Ps": ps, "alphaPacked": 0.7},
            checks=[lambda c, s: stability.static_bed(c, s)[:1],
                    stability.max_speed])
        C.analytic(C.run(spec), "Ps%d" % ps)
    spec = stability.bed_spec(
        name="bed0.9Umf", U=0.9*stability.U_MF, cloud=COUPLING,
        checks=[stability.bed_balance, surface_within_3mm,
                stability.max_speed])
    C.analytic(C.run(spec), "bed0.9Umf")


def filtered_limit():
    filt, _ = C.two_seconds("filtered2s", {
        "stressInterpolation": "filtered",
        "dragVoidFraction": "interpolated",
        "filteredCoeffs": {"selfForceCap": 0}})
    lim, _ = C.two_seconds("limit2s", dict(
        COUPLING, dragVoidFraction="interpolated", conservativeCoeffs={
            "diluteBelow": 0, "denseAbove": 1e-9, "filterResponse": 0.1,
            "streamingResponse": 0.1}))
    C.same_theta("filteredLimit", filt, lim)


def weight_skips():
    for tag, kw in (("", {}),
                    ("Ps500", {"stress": {"type": "HarrisCrighton", "Ps": 500,
                                          "alphaPacked": 0.7}})):
        skipped, _ = C.two_seconds("skips" + tag, **kw)
        os.environ["MPPIC_WEIGHT_SKIP"] = "off"
        try:
            whole, _ = C.two_seconds("noSkips" + tag, **kw)
        finally:
            del os.environ["MPPIC_WEIGHT_SKIP"]
        C.same_theta("weightSkips" + tag, skipped, whole)
    spec = stability.base_spec(name="badSkip", endTime=0.01,
                               writeInterval=0.01, cloud=COUPLING)
    case = stability.make_case(spec, root=ROOT)
    rc, _, log = stability.run_solver(case, env={"MPPIC_WEIGHT_SKIP": "maybe"})
    testlib.check("conservative.weightSkips.badValue",
                  rc != 0 and "MPPIC_WEIGHT_SKIP maybe" in log,
                  "(exit %d; FatalError names MPPIC_WEIGHT_SKIP and its value)"
                  % rc)


if __name__ == "__main__":
    shutil.rmtree(ROOT, ignore_errors=True)
    fine1600(C)
    beds()
    filtered_limit()
    C.restart()
    C.parallel("stressInterpolation conservative;\n")
    weight_skips()
    testlib.finish()
