"""Whole-solver checks of mppicDenseFoam on problem 10, the batch settling
of a tertiary mixture (Davies 1968), case A (tutorials/tertiarySettling as
shipped: 100 cells, 3 x 300 parcels, dt 0.01 s, kerosene at 1 atm).

- the three interfaces near the top of the suspension (clear/small,
  small/mid, mid/large) against the top-zone drift flux of
  validation/driftflux.py on the same drag law (Re^(2/3) term on),
  measured from the written alpha.<species> exactly as
  validation/tertiarySettling.py does (same functions);
- the selection mechanism: the size-distribution variant starts with the
  radii and volume fractions it is meant to have;
- conservation read from the written files: real particles exactly per
  species, gas mass to 1e-12, every parcel inside the column.

The run is cut at 140 s (the clear/small interface, the slowest, meets the
sediment at about 135 s); fields every 2 s.  About 10 s.
"""
import os

import numpy as np

import testlib
from testlib import check
import driftflux
import foamio
import tertiarySettling as ts


def conservation(case, name):
    testlib.check_conservation(case, name, nSpecies=3)


def test_interfaces():
    case = testlib.copy_case("tertiarySettling", "tertiarySettlingA")
    testlib.set_entries(os.path.join(case, "system", "controlDict"),
                        {"endTime": 140, "writeInterval": 2})
    testlib.run(case, "blockMesh")
    testlib.run(case, "mppicDenseFoam")
    ref = driftflux.davies_interfaces("A")
    m = ts.measure(case, "A")
    # 10% (the brief's tolerance).  Measured: within 1% on case A (2.5%
    # on the denser cases, validation/tertiarySettling.py).  The margin is
    # still discriminating: without the Re^(2/3) drag term the drift flux
    # moves by +7%, +17% and +38% (clear/small, small/mid, mid/large).
    for itf, name in (("clear_small", "clearSmall"), ("small_mid", "smallMid"),
                      ("mid_large", "midLarge")):
        s = m[itf]["speed"]
        ok = s is not None and abs(s/ref[itf] - 1) < 0.10
        check("tertiaryA." + name, ok,
              "(%s m/s vs drift flux %.5f, error %s, fit %s s)"
              % ("none" if s is None else "%.5f" % s, ref[itf],
                 "-" if s is None else "%+.2f%%" % (100*(s/ref[itf] - 1)),
                 m[itf]["window"]))
    # The fits are steady shocks over a useful time: each window at least
    # 14 s (8 written times) - the measurement did not degenerate
    ok = all(m[i]["window"] and m[i]["window"][1] - m[i]["window"][0] >= 14
             for i in ts.INTERFACES)
    check("tertiaryA.fitWindows", ok, "(%s)" % {i: m[i]["window"] for i in ts.INTERFACES})
    conservation(case, "tertiaryA")


def test_distributed_selection():
    """Allrun's selection (sizes distributed): the injected radii span each
    grade's range, the volume fractions stay those of table 7."""
    case = testlib.copy_case("tertiarySettling", "tertiarySettlingDist")
    testlib.set_selectors(os.path.join(case, "constant", "cloudProperties"),
                          {"sizes": "distributed", "daviesCase": "C"})
    testlib.set_entries(os.path.join(case, "system", "controlDict"),
                        {"endTime": 0.01, "writeInterval": 0.01})
    testlib.run(case, "blockMesh")
    testlib.run(case, "mppicDenseFoam")
    p = foamio.parcels(case, 0)
    r = 0.5*p["d"]
    vol = p["nParticle"]*4.0/3.0*np.pi*r**3
    ok, detail = True, []
    for k, (lo, hi) in enumerate(((55e-6, 85e-6), (110e-6, 150e-6), (210e-6, 250e-6))):
        sel = p["typeId"] == k
        alpha = vol[sel].sum()               # 1 m3 column
        target = driftflux.DAVIES_CASES["C"][k]
        # radii inside the range and spread over it (300 parcels of a
        # golden-ratio sequence cover it to within 1%); alpha to round-off
        # radii are stored in single precision: 1e-7 relative
        ok = ok and r[sel].min() >= lo*(1 - 1e-7) and r[sel].max() <= hi*(1 + 1e-7)
        ok = ok and (r[sel].max() - r[sel].min()) > 0.98*(hi - lo)
        ok = ok and abs(alpha/target - 1) < 1e-9
        detail.append("%s r %.1f-%.1f um alpha %.6f" % (ts.SPECIES[k], 1e6*r[sel].min(),
                                                        1e6*r[sel].max(), alpha))
    check("tertiary.distributedSelection", ok, "(case C: %s)" % "; ".join(detail))


if __name__ == "__main__":
    test_interfaces()
    test_distributed_selection()
    testlib.finish()
