#!/usr/bin/python3
"""Whole-solver test of tutorials/stressWave (problem 6, stress wave speed).

Runs the tutorial (80 cells, dt 2e-3 s, 200 parcels, no drag,
Harris-Crighton Ps 5, theta_cp 0.7, gas p_ref 1e6) and the same case in a
vacuum (equationOfState none) in scratch copies under build/tests/, and
checks, from the written files only (the alpha.particles profiles sampled by
singleGraph every 0.02 s, the time directories every 0.5 s):

- the wave speed (half the slope of the theta'/4 front separation over
  0.5-3 s) against c_c = sqrt(G(theta_0)/rho_s) = 0.1183 m/s;
- that the gas changes it only by the inertia of the displaced gas;
- the mirror symmetry of the two fronts;
- conservation: total particle number exactly, gas mass to round-off.

The measurements are those of validation/stressWave.py (imported).
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import testlib  # noqa: E402  (also puts validation/ on sys.path)


import stressWave as sw  # noqa: E402


def run_case(name, vacuum=False):
    case = testlib.copy_case("stressWave", name)
    # 80 cells, dt 2e-3 (the tutorial's), alpha.particles sampled by
    # singleGraph every 0.02 s: the interpolated front wobbles with its cell
    # phase (period dx/c_c = 0.106 s), which 0.1 s samples would alias
    sw.configure(case, 80, 2e-3, "vacuum" if vacuum else "gas")
    testlib.run(case, "blockMesh")
    testlib.run(case, "mppicDenseFoam")
    return case


def conservation(case):
    """(exact particle number at every written time, max gas mass drift)."""
    c = testlib.conserved(case)
    return c["exact"], c["drift"], c["particles"], c["times"]


def main():
    gas = run_case("stressWave_gas")
    vac = run_case("stressWave_vacuum", vacuum=True)
    mg, mv = sw.measure(gas), sw.measure(vac)

    # Speed at 80 cells, dt 2e-3: the scheme's spatial error is about -0.8%
    # here (doc/scheme.md 8.3: -1.8%, -0.8%, -0.24% at 40, 80, 160 cells;
    # measured -0.81%). 1% bounds it with 0.2% to spare; a wrong modulus (tau/theta
    # for d tau/d theta: -15%) or a missing 1/theta_f in [35] (-55%) fails.
    err = mg["speed"] / sw.C_C - 1
    testlib.check("stress_wave_speed_80cells", abs(err) < 1e-2,
                  "c = %.5f m/s, c_c = %.5f m/s (%+.2f%%), paper 0.1176"
                  % (mg["speed"], sw.C_C, 100 * err))

    # Gas (p_ref 1e6) against vacuum: without drag the gas is coupled by
    # the pressure only; being nearly incompressible (c_G = 1183 m/s) it
    # adds the inertia rho_G theta/eps = 0.25 kg/m3 to rho_s = 1000, so the
    # vacuum wave is faster by 1.25e-4. The ratio must be above 1 and below
    # 3e-4 (measured 1.28e-4): a gas that pushed the particles (a pressure
    # gradient of the theta step) would shift it by far more.
    r = mv["speed"] / mg["speed"] - 1
    testlib.check("gas_adds_only_inertia", 0 < r < 3e-4,
                  "c_vacuum/c_gas - 1 = %.2e (displaced-gas inertia: 1.25e-4)" % r)

    # Mirror symmetry: grid, parcels and step are symmetric about 0.5 m, so
    # x_left + x_right = 1 up to round-off (measured 6e-11 m); 1e-6 m is
    # 1e-4 of a cell. (On 40 cells every 5th parcel sits exactly on a cell
    # centre, where the T-segment lookup breaks the tie one way: 1e-4 m
    # there; not tested.)
    testlib.check("fronts_symmetric", mg["asymmetry"] < 1e-6 and mv["asymmetry"] < 1e-6,
                  "max |x_l + x_r - 1| = %.1e m (gas), %.1e m (vacuum)"
                  % (mg["asymmetry"], mv["asymmetry"]))

    # Conservation. Parcels carry a fixed nParticle and none may be lost:
    # identical multiset at every written time (17-digit files, exact). The
    # gas mass: the scheme's flux form [14] conserves it exactly, so only
    # round-off may show; 1e-12 relative over 1500 steps is 100x the 1e-14
    # of doc/scheme.md 7.1, while a wall-flux error would show at ~1e-5.
    exact, drift, ntot, nt = conservation(gas)
    testlib.check("particle_number_exact", exact,
                  "%.17g particles at each of %d written times" % (ntot, nt))
    testlib.check("gas_mass_conserved", drift < 1e-12,
                  "max |m/m0 - 1| = %.2e over %d written times" % (drift, nt))

    testlib.finish()


if __name__ == "__main__":
    main()
