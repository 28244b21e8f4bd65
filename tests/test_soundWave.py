#!/usr/bin/python3
"""Whole-solver test of tutorials/soundWave (problem 5, speed of sound).

Runs the tutorial (40 cells, dt 3e-3 s, 500 parcels, D = 1e20) and two
smaller time steps in scratch copies under build/tests/, and checks, from the
written files only (postProcessing/probes, time directories):

- the period of the wall pressure against the discrete backward-Euler period
  2 pi dt/atan(2 C sin(psi/2)) (0.06948 s), and the damping per period
  against |z|^(T/dt) ([44], 0.4219);
- the speed 2L/T converging to c_m = 29.52 m/s as dt -> 0 (second order
  in dt: the phase error of backward Euler), and the speed that the
  backward-Euler dispersion relation maps the period back to, which is
  c_m itself at every dt;
- conservation: total particle number (nParticle) exactly, gas mass
  sum(alphaRho.air V) to round-off.

The measurements are those of validation/soundWave.py (imported).
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import testlib  # noqa: E402  (also puts validation/ on sys.path)


import driftflux  # noqa: E402
import soundWave as sw  # noqa: E402

C_M = sw.C_M  # 29.52 m/s, Wallis with gas inertia


def run_case(cells, dt, name):
    case = testlib.copy_case("soundWave", name)
    testlib.set_entries(os.path.join(case, "system", "blockMeshDict"),
                        {"nCells": cells})
    testlib.set_entries(os.path.join(case, "system", "controlDict"),
                        {"deltaT": "%.17g" % dt})
    sw.set_probes(case, cells)
    testlib.run(case, "blockMesh")
    testlib.run(case, "mppicDenseFoam")
    return case


def conservation(case):
    """(exact particle number at every written time, max gas mass drift)."""
    c = testlib.conserved(case)
    return c["exact"], c["drift"], c["particles"], c["times"]


def main():
    cells, dx = 40, 1.0 / 40
    dts = (3e-3, 1.5e-3, 7.5e-4)
    cases = {dt: run_case(cells, dt, "soundWave_dt%g" % dt) for dt in dts}
    meas = {dt: sw.measure(cases[dt]) for dt in dts}

    # Period at the paper's setting. The standing mode is an exact discrete
    # eigenmode, so the backward-Euler period is the scheme's answer up to
    # the linear interpolation of the zero crossings between steps and the
    # nonlinearity (u/c ~ 7e-4): about 1e-4 relative. 0.5% is a fifth of the
    # 2.5% by which backward Euler lengthens the period at Courant 3.5, so
    # any other time discretisation (e.g. trapezoidal: 0.0678 s) fails.
    m = meas[3e-3]
    t_be = driftflux.backward_euler_period(C_M, 3e-3, dx, sw.WAVELENGTH)
    testlib.check("period_backward_euler", abs(m["period"] / t_be - 1) < 5e-3,
                  "T = %.6f s, backward Euler %.6f s (%+.3f%%), continuous %.6f s"
                  % (m["period"], t_be, 100 * (m["period"] / t_be - 1),
                     sw.WAVELENGTH / C_M))

    # Damping per period: |z|^(T/dt) = 0.4219. The paper's A^22.5 at
    # c = 29.58 (0.431) is 2.2% away and the dt 1.5e-3 value 0.647 far off;
    # 1% separates them while allowing for the parabolic peak estimate
    # (about 1e-4).
    d_be = driftflux.damping_per_period(C_M, 3e-3, dx, sw.WAVELENGTH)
    testlib.check("damping_per_period", abs(m["damping"] / d_be - 1) < 1e-2,
                  "%.4f per period, backward Euler %.4f, paper measured 0.4135"
                  % (m["damping"], d_be))

    # Convergence of 2L/T to c_m: the backward-Euler period error is
    # ~(omega dt)^2/3, so halving dt divides the speed error by ~4; the ratio
    # must lie in [3, 5] (measured 3.8 and 3.7) and the error must shrink.
    errs = [C_M - sw.WAVELENGTH / meas[dt]["period"] for dt in dts]
    ratios = [errs[i] / errs[i + 1] for i in range(len(errs) - 1)]
    testlib.check("speed_converges_second_order",
                  all(e > 0 for e in errs) and all(3.0 < r < 5.0 for r in ratios),
                  "2L/T = %s m/s at dt %s; error ratios %s"
                  % (", ".join("%.4f" % (C_M - e) for e in errs),
                     ", ".join("%g" % d for d in dts),
                     ", ".join("%.2f" % r for r in ratios)))

    # The limit itself: inverting the backward-Euler dispersion relation
    # gives c_m at every dt (measured +0.010%). 0.1% is half the gap to the
    # speed without gas inertia ([43], 29.58 m/s, +0.2%), so the test tells
    # whether the gas inertia is in the scheme.
    cinv = [sw.speed_from_discrete_period(meas[dt]["period"], dt, dx) for dt in dts]
    testlib.check("speed_limit_29.52", all(abs(c / C_M - 1) < 1e-3 for c in cinv),
                  "dispersion-corrected %s m/s vs %.4f ([43]: %.4f)"
                  % (", ".join("%.4f" % c for c in cinv), C_M, sw.C_43))

    # Conservation. Parcels carry a fixed nParticle and none may be lost:
    # the written multiset must be identical at every time (exact equality,
    # the files hold 17 digits). The gas mass is conserved by the scheme's
    # flux form; in double precision over 140 steps it drifts at the 1e-14
    # level (doc/scheme.md 7.1); 1e-12 leaves 100x for round-off, while a
    # wall-flux or continuity error would show at ~u dt/L ~ 1e-5.
    exact, drift, ntot, nt = conservation(cases[3e-3])
    testlib.check("particle_number_exact", exact,
                  "%.17g particles at each of %d written times" % (ntot, nt))
    testlib.check("gas_mass_conserved", drift < 1e-12,
                  "max |m/m0 - 1| = %.2e over %d written times" % (drift, nt))

    testlib.finish()


if __name__ == "__main__":
    main()
