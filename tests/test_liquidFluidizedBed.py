"""The liquid-fluidized bed (issue 13): tutorials/liquidFluidizedBed as it
ships (1 mm glass beads in water at U = 0.3 v_t, 200 cells, 20 s, the
stress force filtered and the drag's void fraction interpolated), and the
same bed at 0.8 v_t on the 2 m column of validation/liquidFluidizedBed.py
(400 cells, 80 s), against the steady bed of validation/fluidization.py
with the same drag [6] (Re term on), stress and water state, every measure
averaged over the writes of the last half of the run
(liquidFluidizedBed.evaluate):

- theta in the uniform zone (cells where the hat-averaged ODE is within
  0.1% of theta_u, two cells or more below the surface, the distributor's
  included; 3 cells at least) against the drift-flux theta_u of [6],
  U = eps w(eps): every cell within 0.5% (the issue's tolerance);
- the bed height, the theta_u/2 level, against the same level of the
  hat-averaged ODE: within 1%;
- the mixture balance: the pressure drop p_in - p_out - water head against
  W - tau on the distributor with the solver's own stress, within 0.5%
  (as tests/test_openEnds.py);
- the gas (water) mass balance recomputed from alphaRho.air: stored =
  initial + in - out to 1e-12 of max(initial, in);
- the particle number: the sorted nParticle lists of the first and last
  writes identical (the outlet reflects: nothing leaves).
"""
import os

import numpy as np

import testlib
from testlib import check

import foamio  # noqa: E402 (validation/, on the path through testlib)
import liquidFluidizedBed as lfb  # noqa: E402
from test_openEnds import balance  # noqa: E402


def water_and_parcels(case, name):
    """Checks name.massBalance (the water mass balance recomputed from
    alphaRho.air at every written time: stored = initial + in - out to
    1e-12 of max(initial, in)) and name.particleNumber (the sorted
    nParticle lists of the first and last written times identical)."""
    vol = foamio.cell_volumes(case)
    worst = 0.0
    ts = foamio.times(case)
    for t in ts:
        bl = balance(case, float(t))
        a = foamio.read_field(os.path.join(case, t, "alphaRho.air"), vol.size)
        stored = float(np.sum(a*vol))
        worst = max(worst, abs(stored - (bl["initial"] + bl["in"] - bl["out"]))
                    / max(bl["initial"], bl["in"]))
    check(name + ".massBalance", worst < 1e-12,
          "(max |stored - (initial + in - out)| / max(initial, in) = %.2e"
          " over %d writes, water in %.4g kg)" % (worst, len(ts), bl["in"]))
    n0 = np.sort(foamio.parcels(case, float(ts[0]))["nParticle"])
    n1 = np.sort(foamio.parcels(case, float(ts[-1]))["nParticle"])
    check(name + ".particleNumber", np.array_equal(n0, n1),
          "(%d parcels at %s s and %d at %s s, nParticle lists identical)"
          % (n0.size, ts[0], n1.size, ts[-1]))


def bed(name, case, U):
    """The checks of a finished run at U."""
    m, b, c = lfb.evaluate(case, U)
    times = "averaged over %d writes, %g-%g s" % (len(m["times"]), m["times"][0],
                                                 m["times"][-1])
    check(name + ".uniformZone",
          c["zone_err"] is not None and c["zone_cells"] >= 3
          and c["zone_err"] < lfb.ZONE_TOL,
          "(U %.4g m/s = %.2f v_t, %s: max |theta/theta_u - 1| = %s over %d"
          " cells, mean theta %s, drift flux theta_u %.5f, tolerance 0.5%%)"
          % (U, U/lfb.VT, times, c["zone_err"], c["zone_cells"],
             c["zone_theta"], b.theta_uniform))
    check(name + ".height", abs(c["height_err"]) < lfb.HEIGHT_TOL,
          "(theta_u/2 level %.5f m, hat-averaged ODE %.5f m: %+.3f%%,"
          " tolerance 1%%)" % (c["height"], c["height_ref"], 100*c["height_err"]))
    check(name + ".mixtureBalance", abs(m["balance_err"]) < 5e-3,
          "(dp %.3f Pa against W - tau_in %.3f Pa: %+.3f%%, tolerance 0.5%%)"
          % (m["dp"], b.W - m["tau_in"], 100*m["balance_err"]))
    water_and_parcels(case, name)


def main():
    case = testlib.copy_case("liquidFluidizedBed", "liquidFluidizedBed")
    testlib.run(case, "blockMesh")
    testlib.run(case, "mppicDenseFoam")
    U = float(testlib.get_entry(os.path.join(case, "constant", "gasProperties"),
                                "columnEnds/bottom/superficialVelocity").split()[-1])
    bed("liquidBed", case, U)
    frac = lfb.FRACTIONS[-1]
    mesh, end, _ = lfb.column(frac)
    case, _ = lfb.run_case(frac*lfb.VT, "liquidBed_tall", endTime=end, mesh=mesh)
    bed("liquidBed%.1fvt" % frac, case, frac*lfb.VT)
    testlib.finish()


if __name__ == "__main__":
    main()
