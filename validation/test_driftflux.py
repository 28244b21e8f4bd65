"""Self-test of validation/driftflux.py.

Run: /usr/bin/python3 validation/test_driftflux.py
Checks that the reference values reproduce the doc/scheme.md numbers within the
rounding of the printed number, plus internal consistency (jump conditions,
volume conservation, exact derivatives against finite differences, and a
coarse finite-volume solution of the same conservation laws).  Prints
"N passed, N failed" and exits 1 on any failure.
"""

import math
import os
import sys
import traceback

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import driftflux as d  # noqa: E402

P = d.PROBLEMS_5_9  # density ratio kept
PD = P.with_(keep_density_ratio=False)
PRE = P.with_(re_term=True)
R9 = (1e-3, 2e-3)  # small, large
TH9 = (0.1, 0.1)

_passed = 0
_failed = 0


def check(name, cond, detail=""):
    global _passed, _failed
    if cond:
        _passed += 1
    else:
        _failed += 1
        print(f"FAIL {name} {detail}")


def near(name, value, target, tol):
    """|value - target| <= tol (tol = half the last printed digit, or a %)."""
    check(name, abs(value - target) <= tol, f"got {value:.8g}, want {target} +- {tol:g}")


# --------------------------------------------------------------------------
def test_terminal_and_drag():
    near("terminal 0.1 (ratio dropped)", d.terminal_velocity(1e-3, PD), 0.1, 1e-12)
    near("terminal 0.0999 (ratio kept)", d.terminal_velocity(1e-3, P), 0.0999, 1e-12)
    near("Stokes time 1/90", 1.0 / d.stokes_rate(1e-3, P), 1.0 / 90.0, 1e-15)
    near("large terminal 0.4", d.terminal_velocity(2e-3, PD), 0.4, 1e-12)
    # slip equation residual D w = eps g b, with and without the Re term
    for med in (P, PRE, d.PROBLEM_10):
        for r in (55e-6, 1e-3, 2e-3):
            for eps in (1.0, 0.8, 0.55):
                w = d.slip_velocity(r, eps, med)
                res = d.drag_function(r, eps, w, med) * w - eps * med.g * med.buoyancy
                check(f"slip residual r={r} eps={eps} re={med.re_term}",
                      abs(res) <= 1e-12 * eps * med.g, f"{res:g}")
                h = 1e-6
                fd = (d.slip_velocity(r, eps - h / 2, med) - d.slip_velocity(r, eps - 3 * h / 2, med)) / h
                ex = d.slip_derivative(r, eps - h, med)
                check(f"dw/deps r={r} eps={eps} re={med.re_term}",
                      abs(fd - ex) <= 1e-6 * abs(ex), f"{fd} vs {ex}")


def test_sound():
    c = d.mixture_sound_speed()
    ci = d.mixture_sound_speed(gas_inertia=True)
    near("c_G 374.2", d.gas_sound_speed(), 374.2, 0.05)
    near("c_m [43] 29.58", c, 29.58, 0.005)
    near("c_m gas inertia 29.52", ci, 29.52, 0.005)
    near("period 0.06775", d.sound_period(ci, 2.0), 0.06775, 5e-6)
    near("discrete period 40c dt3e-3 0.0695", d.backward_euler_period(ci, 3e-3, 1 / 40), 0.0695, 5e-5)
    near("discrete period 40c dt1.5e-3 0.0682", d.backward_euler_period(ci, 1.5e-3, 1 / 40), 0.0682, 5e-5)
    near("discrete period dt->0 0.0678", d.backward_euler_period(ci, 0.0, 1 / 40), 0.0678, 5e-5)
    near("limit of tiny dt equals dt=0", d.backward_euler_period(ci, 1e-9, 1 / 40),
         d.backward_euler_period(ci, 0.0, 1 / 40), 1e-9)
    near("Courant 3.55", c * 3e-3 * 40, 3.55, 5e-3)
    near("damping per period 0.422", d.damping_per_period(ci, 3e-3, 1 / 40), 0.422, 5e-4)
    near("paper A per step 0.9633", d.amplification_per_step(c, 3e-3, 1 / 40), 0.9633, 5e-5)
    # paper's 0.4314 = 0.9633^22.5 is itself 0.4311: allow its rounding slack
    near("paper 0.4314 (=A^22.5)", d.damping_per_period(c, 3e-3, 1 / 40, steps=22.5), 0.4314, 1e-3)


def test_stress_wave():
    near("G(0.2) = 14", d.stress_modulus(), 14.0, 1e-12)
    near("c_c 0.1183", d.stress_wave_speed(), 0.1183, 5e-5)


def test_slug():
    near("slug 0.09966 (no Re, ratio kept)", d.slug_fall_speed(5.22e-4, 1e-3, P), 0.09966, 5e-6)
    near("slug 0.0989 (Re term)", d.slug_fall_speed(5.22e-4, 1e-3, PRE), 0.0989, 5e-5)
    near("slug = eps^4.65 v_inf", d.slug_fall_speed(5.22e-4, 1e-3, P),
         (1 - 5.22e-4) ** 4.65 * d.terminal_velocity(1e-3, P), 1e-15)
    # slug top edge = shock 0 | theta0: its speed from the single-species zones
    tz = d.top_zones([5.22e-4], [1e-3], P)
    near("slug via top_zones", tz.interfaces[0].fall_speed, d.slug_fall_speed(5.22e-4, 1e-3, P), 1e-15)


def test_sedimentation():
    near("du_m 0.0443 (ratio dropped)", d.mixture_slip(0.2, 1e-3, PD), 0.0443, 5e-5)
    near("du_m 0.04424 (ratio kept)", d.mixture_slip(0.2, 1e-3, P), 0.04424, 5e-6)
    near("f'(0.2)/du_m = 0.13", d.mono_char_speed(0.2, 1e-3, P) / d.mixture_slip(0.2, 1e-3, P), 0.13, 1e-12)
    near("B speed 5.76e-3 (paper)", d.mono_char_speed(0.2, 1e-3, PD), 5.76e-3, 5e-6)
    for med in (P, PD):
        for t, a, b, c in ((2.0, 0.929, 0.512, 0.300), (5.0, 0.823, 0.529, 0.0)):
            fr = d.sedimentation_fronts(t, medium=med)
            tag = f"t={t} ratio={med.keep_density_ratio}"
            near("A " + tag, fr.x_a, a, 5e-4)
            near("B " + tag, fr.x_b, b, 5e-4)
            near("C " + tag, fr.x_c, c, 1e-3 if t == 5.0 else 5e-4)
            check("valid " + tag, fr.valid)
    check("C clamps at wall", d.sedimentation_fronts(6.0, medium=P).x_c == 0.0)
    check("invalid after C hits the wall", not d.sedimentation_fronts(6.0, medium=P).valid)
    # exact f' against a finite difference of f (with and without Re term)
    for med in (P, PRE):
        for th in (0.0, 0.05, 0.2, 0.4):
            h = 1e-6
            if th > 0.0:
                fd = (d.mono_flux(th + h, 1e-3, med) - d.mono_flux(th - h, 1e-3, med)) / (2 * h)
            else:  # second-order one-sided
                fd = (-3 * d.mono_flux(0.0, 1e-3, med) + 4 * d.mono_flux(h, 1e-3, med)
                      - d.mono_flux(2 * h, 1e-3, med)) / (2 * h)
            ex = d.mono_char_speed(th, 1e-3, med)
            check(f"f'({th}) re={med.re_term}", abs(fd - ex) <= 2e-7 * 0.1, f"{fd} vs {ex}")
    # profile: continuity at the fan ends, total volume 0.1 conserved
    for t in (2.0, 5.0):
        fr = d.sedimentation_fronts(t, medium=P)
        x = np.linspace(0.0, 1.0, 20001)
        th = d.sedimentation_profile(x, t, medium=P)
        vol = np.trapz(th, x)
        near(f"profile volume t={t}", vol, 0.1, 2e-5)
        near(f"theta just below B t={t}", d.sedimentation_profile(fr.x_b - 1e-9, t, medium=P), 0.2, 1e-6)
        near(f"theta just above C t={t}", d.sedimentation_profile(fr.x_c + 1e-9, t, medium=P), 0.0, 1e-6)
        check(f"theta above A is 0 t={t}", d.sedimentation_profile(fr.x_a + 1e-9, t, medium=P) == 0.0)
    try:
        d.sedimentation_profile(0.5, 6.0, medium=P)
        check("profile refuses t beyond validity", False)
    except ValueError:
        check("profile refuses t beyond validity", True)
    # single-species fan from bottom_waves agrees with B and C
    bw = d.bottom_waves([0.2], [1e-3], P)
    fr = d.sedimentation_fronts(0.0, medium=P)
    near("bottom_waves K=1 foot = C speed", bw.foot_velocity, fr.velocity_c, 1e-12)
    near("bottom_waves K=1 top = B speed", bw.fans[0].velocity_upper, fr.velocity_b, 1e-9)
    # bed
    near("bed height 0.1429 (problem 8)", d.bed_height(), 0.1429, 5e-5)
    near("static bed wall theta 0.696", d.static_bed_wall_theta(medium=P), 0.696, 5e-4)
    h35 = d.static_bed_level_height(0.35, medium=P)
    near("static bed 0.35 level 0.146", h35, 0.146, 5e-4)
    near("static profile at level", d.static_bed_profile(h35, medium=P), 0.35, 1e-9)
    x = np.linspace(0.0, 0.3, 30001)
    near("static bed volume 0.1", np.trapz(d.static_bed_profile(x, medium=P), x), 0.1, 1e-5)


def _rusanov(flux, th0, x, t_end, amax, cfl=0.4):
    """Second-order (MUSCL minmod, Heun) Rusanov scheme, zero-gradient ends."""
    dx = x[1] - x[0]
    nst = int(math.ceil(t_end / (cfl * dx / amax)))
    dt = t_end / nst
    th = th0.copy()

    def minmod(a, b):
        return np.where(a * b > 0, np.sign(a) * np.minimum(abs(a), abs(b)), 0.0)

    def rhs(q):
        p = np.pad(q, ((0, 0), (2, 2)), mode="edge")
        s = minmod(p[:, 1:-1] - p[:, :-2], p[:, 2:] - p[:, 1:-1])
        left, right = p[:, 1:-2] + 0.5 * s[:, :-1], p[:, 2:-1] - 0.5 * s[:, 1:]
        f = 0.5 * (flux(left) + flux(right)) - 0.5 * amax * (right - left)
        return -(f[:, 1:] - f[:, :-1]) / dx

    for _ in range(nst):
        t1 = th + dt * rhs(th)
        th = 0.5 * (th + t1 + dt * rhs(t1))
    return th


def test_binary_separation():
    ref = d.binary_separation_reference(P)
    near("large foot 0.40", ref["large_foot_speed"], 0.40, 5e-3)
    near("clear/small 0.052", ref["clear_small_speed"], 0.052, 5e-4)
    near("large top edge 0.155", ref["large_top_edge_speed"], 0.155, 5e-4)
    near("small-only zone theta 0.130", ref["small_zone_theta"], 0.130, 5e-4)
    near("small in mixture 0.022 (scheme.md 'small/mixture')", ref["small_in_mixture_speed"], 0.022, 5e-4)
    refd = d.binary_separation_reference(PD)
    near("large top edge 0.155 (ratio dropped)", refd["large_top_edge_speed"], 0.155, 5e-4)
    near("clear/small 0.052 (ratio dropped)", refd["clear_small_speed"], 0.052, 5e-4)
    # zones: jump conditions, Lax, ordering, zero net volume flux
    for med in (P, PD, PRE):
        tz = d.top_zones(TH9, R9, med)
        check(f"p9 ordered re={med.re_term}", tz.ordered)
        for itf in tz.interfaces:
            check(f"p9 Lax iface {itf.removed}", itf.lax)
            check(f"p9 RH iface {itf.removed}", itf.rh_residual < 1e-13, f"{itf.rh_residual:g}")
        near("p9 interface 1 = v_large(mixture)", tz.interfaces[0].velocity,
             d.species_velocities(TH9, R9, med)[1], 1e-15)
    # bottom fans
    bw = d.bottom_waves(TH9, R9, P)
    check("p9 bottom fans admissible", bw.admissible)
    near("p9 foot = -v_inf(large)", bw.foot_velocity, -d.terminal_velocity(2e-3, P), 1e-12)
    near("p9 small foot = small tracer in large-only zone", bw.fans[1].velocity_lower,
         d.species_velocities(bw.zones[1], R9, P)[0], 1e-9)
    near("p9 mixture corner = lambda_max(mixture)", bw.fans[1].velocity_upper,
         d.characteristic_speeds(TH9, R9, P)[-1], 1e-12)
    near("p9 large fan top = f_large'(zone)", bw.fans[0].velocity_upper,
         d.mono_char_speed(bw.zones[1][1], 2e-3, P), 1e-9)
    # whole profile: each species' volume 0.05 conserved while valid
    t_valid = d.multispecies_validity(TH9, R9, medium=P)
    near("p9 valid until foot hits wall", t_valid, 0.5 / d.terminal_velocity(2e-3, P), 1e-12)
    x = np.linspace(0.0, 1.0, 4001)
    prof = d.multispecies_profile(x, 1.0, TH9, R9, medium=P)
    for k in range(2):
        near(f"p9 profile volume species {k}", np.trapz(prof[:, k], x), 0.05, 1e-4)
    # coarse finite-volume solution of the same conservation law at t = 1 s
    u = np.array([d.terminal_velocity(r, P) for r in R9])

    def flux(th):
        eps = 1.0 - th.sum(0)
        w = eps ** 3.65 * u[:, None]
        return th * ((th * w).sum(0) - w)

    xc = (np.arange(600) + 0.5) * (1.2 / 600)
    th0 = np.zeros((2, xc.size))
    th0[:, (xc > 0.5) & (xc < 1.0)] = 0.1
    num = _rusanov(flux, th0, xc, 1.0, 0.45)
    ana = d.multispecies_profile(xc, 1.0, TH9, R9, medium=P)
    dx = xc[1] - xc[0]
    for k in range(2):
        err = np.sum(np.abs(num[k] - ana[:, k])) * dx / 0.05
        check(f"p9 finite-volume L1 species {k}", err < 0.03, f"rel L1 {err:.3g}")
    # problem 8 the same way
    u1 = d.terminal_velocity(1e-3, P)

    def flux1(th):
        return -th * (1.0 - th) ** 4.65 * u1

    th0 = np.zeros((1, xc.size))
    th0[0, (xc > 0.5) & (xc < 1.0)] = 0.2
    num = _rusanov(flux1, th0, xc, 2.0, 0.11)
    ana = d.sedimentation_profile(xc, 2.0, medium=P)
    err = np.sum(np.abs(num[0] - ana)) * dx / 0.1
    check("p8 finite-volume L1", err < 0.015, f"rel L1 {err:.3g}")


def test_jacobian():
    for med, radii, th in ((P, R9, TH9), (PRE, R9, (0.05, 0.2)),
                           (d.PROBLEM_10, d.RADII_10, d.DAVIES_CASES["C"])):
        th = np.asarray(th, float)
        jac = d.flux_jacobian(th, radii, med)
        h = 1e-7
        for m in range(len(th)):
            e = np.zeros_like(th)
            e[m] = h
            fd = (d.species_fluxes(th + e, radii, med) - d.species_fluxes(th - e, radii, med)) / (2 * h)
            check(f"jacobian column {m} re={med.re_term}",
                  np.max(np.abs(fd - jac[:, m])) < 1e-7, f"{fd} vs {jac[:, m]}")


def test_davies():
    prev = None
    for case in "ABCD":
        tz = d.top_zones(d.DAVIES_CASES[case], d.RADII_10, d.PROBLEM_10)
        check(f"davies {case} ordered", tz.ordered)
        check(f"davies {case} species order", tz.order == (2, 1, 0))
        for itf in tz.interfaces:
            check(f"davies {case} Lax iface {itf.removed}", itf.lax)
            check(f"davies {case} RH iface {itf.removed}", itf.rh_residual < 1e-13, f"{itf.rh_residual:g}")
        dv = d.davies_interfaces(case)
        check(f"davies {case} speeds positive, mid/large fastest",
              0 < dv["clear_small"] < dv["small_mid"] < dv["mid_large"])
        if prev is not None:  # denser suspensions settle slower
            check(f"davies {case} slower than previous case", dv["mid_large"] < prev)
        prev = dv["mid_large"]
    near("davies A max Re ~5 (paper)", d.davies_interfaces("A")["max_re"], 5.0, 0.5)
    # Re term makes the large particles settle slower than Stokes
    tz_s = d.top_zones(d.DAVIES_CASES["A"], d.RADII_10, d.PROBLEM_10.with_(re_term=False))
    tz_r = d.top_zones(d.DAVIES_CASES["A"], d.RADII_10, d.PROBLEM_10)
    check("Re term slows mid/large", tz_r.interfaces[0].fall_speed < tz_s.interfaces[0].fall_speed)


def test_table():
    rows = d.reference_table()
    check("table non-empty and finite", len(rows) > 50 and all(math.isfinite(r[2]) for r in rows))


if __name__ == "__main__":
    for name, fn in sorted(globals().items()):
        if name.startswith("test_") and callable(fn):
            try:
                fn()
            except Exception:  # noqa: BLE001
                _failed += 1
                print(f"FAIL {name} raised:")
                traceback.print_exc()
    print(f"{_passed} passed, {_failed} failed")
    sys.exit(1 if _failed else 0)
