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
import os
import shutil

import testlib
import stability
from couplinglib import Coupling, level_within_mm, fine1600

ROOT = os.path.join(testlib.SCRATCH, "filteredStress")
FILTERED = {"stressInterpolation": "filtered"}
C = Coupling("filtered", ROOT, FILTERED)


def beds():
    spec = stability.base_spec(
        name="problem8", cloud=FILTERED,
        checks=[level_within_mm, stability.max_speed, stability.no_growth])
    C.analytic(C.run(spec), "problem8")
    for ps, cap_rest in ((50, True), (500, False)):
        spec = stability.base_spec(
            name="Ps%d" % ps, cloud=FILTERED,
            stress={"type": "HarrisCrighton", "Ps": ps, "alphaPacked": 0.7},
            checks=[lambda c, s: stability.static_bed(c, s)[:1]]
            + ([stability.max_speed] if cap_rest else []))
        res = C.run(spec)
        C.analytic(res, "Ps%d" % ps)
        if not cap_rest:
            r = stability.max_speed(res["case"], spec)[0]
            print("INFO: Ps%d %s (not asserted: doc/scheme.md 5.2.1)"
                  % (ps, r["text"]))


def face_limit():
    face, _ = C.two_seconds("face2s", {"stressInterpolation": "face"})
    lim, _ = C.two_seconds("limit2s", {"stressInterpolation": "filtered",
                                       "filteredCoeffs": {"filterResponse": 1,
                                                          "selfForceCap": 0}})
    C.same_theta("faceLimit", face, lim)


if __name__ == "__main__":
    shutil.rmtree(ROOT, ignore_errors=True)
    fine1600(C)
    beds()
    face_limit()
    C.restart()
    C.parallel("stressInterpolation filtered;\n")
    testlib.finish()
