"""Self-test of fluidization.py (style of test_driftflux.py).

Run: /usr/bin/python3 test_fluidization.py
Every check can fail: the drag against the ORourke coding and driftflux.py,
the Richardson-Zaki n = 4.65 limit, the steady ODE against the static bed of
driftflux.py (U = 0) and against the drift-flux uniform zone far from the
distributor, the mixture balance to round-off, the definition of U_mf, the
jump conditions and tangencies of the kinematic waves, a finite-volume
solution of the same conservation law, and the limits of the correlations.
Prints "N passed, M failed" and exits 1 on any failure.
"""

import math
import os
import sys
import traceback

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fluidization as fz  # noqa: E402

df = fz.df
P = fz.CURVE_MEDIUM
R = fz.CURVE_RADIUS
V = fz.CURVE_INVENTORY
ST = fz.TABLE1_STRESS
LM, LR, LS, LV = fz.WATER_GLASS, fz.LIQUID_RADIUS, fz.LIQUID_STRESS, fz.LIQUID_INVENTORY

_passed = 0
_failed = 0


def check(name, cond, detail=""):
    global _passed, _failed
    if cond:
        _passed += 1
        print(f"PASS: {name} {detail}")
    else:
        _failed += 1
        print(f"FAIL: {name} {detail}")


def near(name, value, target, tol):
    check(name, abs(value - target) <= tol, f"got {value:.12g}, want {target:.12g} +- {tol:g}")


# --------------------------------------------------------------------------
def test_drag_as_coded():
    for med in (P, P.with_(re_term=True), LM):
        for r in (55e-6, 0.5e-3, 1e-3):
            for eps in (1.0, 0.9, 0.45):
                for slip in (1e-4, 0.05, 0.3):
                    a = fz.orourke_drag(r, eps, slip, med.rho_g, med)
                    b = df.drag_function(r, eps, slip, med)
                    check(f"drag re={med.re_term} r={r} eps={eps} w={slip}",
                          abs(a - b) <= 1e-13 * b, f"{a:.15g} vs {b:.15g}")
    # single-precision radius as stored: D_s changes by < 2e-7 only
    ds = fz.orourke_drag(fz.stored_radius(1e-3), 0.6, 0.01, 1.0, P) / fz.orourke_drag(1e-3, 0.6, 0.01, 1.0, P)
    check("stored radius effect < 2e-7", abs(ds - 1) < 2e-7 and ds != 1.0, f"{ds - 1:.3g}")


def test_richardson_zaki_limit():
    check("model exponent 2 + n1 = 4.65", abs(fz.model_rz_exponent(P) - 4.65) < 1e-15)
    vt = fz.terminal_velocity(R, P)
    for th in (0.05, 0.3, 0.6, 0.69):
        u = fz.uniform_velocity(th, R, P)
        near(f"U = v_t eps^4.65 at theta {th}", u / (vt * (1 - th) ** 4.65), 1.0, 1e-13)
        near(f"local exponent 4.65 at theta {th}", fz.effective_exponent(th, R, P), 4.65, 1e-9)
        near(f"uniform_theta inverts at {th}", fz.uniform_theta(u, R, P), th, 1e-13)
    # with the Re term the exponent lies between the high-Re limit
    # 1 + 3 (1 + n2)/5 and 2 + n1 and falls with U
    n_inf = 1 + 3 * (1 + fz.N2) / 5
    ns = [fz.effective_exponent(th, LR, LM) for th in (0.5, 0.3, 0.1)]
    check("Re-term exponent in (2.668, 4.65), falling with U",
          all(n_inf < n < 4.65 for n in ns) and ns[0] > ns[1] > ns[2], str(ns))
    big = fz.Medium(rho_s=2500.0, rho_g=1000.0, mu=1e-3, g=9.81, re_term=True)
    near("Re-term exponent -> 1 + 3 (1 + n2)/5 at large Re",
         fz.effective_exponent(0.05, 0.05, big), n_inf, 0.02)
    # slip residual at the uniform state, Re term on: D(eps, U/eps) U/eps = eps g b
    th = fz.uniform_theta(0.05, LR, LM)
    eps = 1 - th
    u = 0.05 / eps
    res = fz.orourke_drag(LR, eps, u, LM.rho_g, LM) * u - eps * LM.g * LM.buoyancy
    check("uniform zone drag balance (Re term)", abs(res) < 1e-12 * LM.g, f"{res:.3g}")
    check("uniform_theta rejects U >= v_t", _raises(lambda: fz.uniform_theta(1.0, LR, LM)))


def _raises(fn):
    try:
        fn()
    except ValueError:
        return True
    return False


def test_static_limit():
    b = fz.steady_bed(0.0, V, R, P, ST)
    near("U=0 distributor theta = static bed wall theta", b.theta0,
         df.static_bed_wall_theta(V, ST.p_s, ST.theta_cp, P), 1e-11)
    near("U=0 theta 0.35 level = static bed", b.level(0.35),
         df.static_bed_level_height(0.35, V, ST.p_s, ST.theta_cp, P), 1e-10)
    near("U=0 stress carries the buoyant weight", b.tau0, b.W, 1e-9 * b.W)


def test_uniform_zone():
    for med, r, st, inv, U in ((P, R, ST, V, 0.002), (P, R, ST, V, 0.01), (P, R, ST, V, 0.03),
                               (LM, LR, LS, LV, 0.03), (LM, LR, LS, LV, 0.1)):
        b = fz.steady_bed(U, inv, r, med, st)
        thu = fz.uniform_theta(U, r, med)
        near(f"theta0 = drift-flux theta_u, U={U} re={med.re_term}", b.theta0, thu, 1e-9)
        near(f"mid-bed theta = theta_u, U={U}", b.theta(0.5 * b.equivalent_height), thu, 1e-9)
        check(f"surface within 1 mm of V/theta_u, U={U}",
              abs(b.surface_level - b.equivalent_height) < 1e-3,
              f"{b.surface_level:.6f} vs {b.equivalent_height:.6f}")
        cells = b.hat_average(np.linspace(0.0, 1.0, 51))
        near(f"hat averages hold the inventory, U={U}", float(np.sum(cells) * 0.02), inv, 1e-9 * inv)
        near(f"hat average of a uniform-zone cell, U={U}", cells[1], thu, 1e-8)


def test_mixture_balance():
    cases = [(U, P, R, ST, V, None) for U in (0.0, 1e-4, 4e-4, 0.005, 0.03)]
    cases += [(U, LM, LR, LS, LV, None) for U in (0.01, 0.06, 0.11)]
    cases += [(0.01, P, R, ST, V, fz.CURVE_GAS), (0.06, LM, LR, LS, LV, fz.WATER_SOFT)]
    for U, med, r, st, inv, gas in cases:
        b = fz.steady_bed(U, inv, r, med, st, gas=gas)
        tol = 1e-10 * b.W + 1e-15 * abs(b.p0) * 16
        check(f"mixture dp = W_local - tau0 - dphi, U={U} gas={gas is not None}",
              abs(b.mixture_residual) <= tol, f"resid {b.mixture_residual:.3g} Pa (tol {tol:.2g})")
        if gas is None:
            near(f"W_local = W (inventory reached exactly), U={U}", b.W_local, b.W, 1e-12 * b.W)
            check(f"dp = W - tau0 - dphi, U={U}",
                  abs(b.dp_bed - (b.W - b.tau0 - b.dphi)) <= 1e-10 * b.W,
                  f"{b.dp_bed:.12g} vs {b.W - b.tau0 - b.dphi:.12g}")
    # gas inertia only moves dp by dphi (uniform zone unchanged)
    bi = fz.steady_bed(0.06, LV, LR, LM, LS)
    bn = fz.steady_bed(0.06, LV, LR, LM, LS, inertia=False)
    near("inertia leaves theta0", bi.theta0, bn.theta0, 1e-10)
    near("inertia moves dp by dphi", bn.dp_bed - bi.dp_bed, bi.dphi, 1e-8 * bi.W)


def test_umf():
    umf = fz.minimum_fluidization_velocity(V, R, P, ST)
    near("ratio at U_mf = 0.99", fz.distributor_ratio(umf, V, R, P, ST), 0.99, 1e-9)
    check("ratio below 0.99 under U_mf", fz.distributor_ratio(0.98 * umf, V, R, P, ST) < 0.99)
    check("ratio above 0.99 over U_mf", fz.distributor_ratio(1.02 * umf, V, R, P, ST) > 0.99)
    ucp = fz.uniform_velocity(ST.theta_cp, R, P)
    check("U_mf above the U holding theta_cp (stress-held below)", umf > ucp, f"{umf:.6g} > {ucp:.6g}")
    # dp rises monotonically to the plateau W - tau(theta_u)
    dps = [fz.steady_bed(U, V, R, P, ST).dp_bed for U in np.linspace(0, 3 * umf, 8)]
    check("dp increasing in U up to 3 U_mf", all(a < b for a, b in zip(dps, dps[1:])))
    b = fz.steady_bed(10 * umf, V, R, P, ST)
    near("plateau dp = W - tau(theta_u)", b.dp_bed, b.W - ST.tau(b.theta_uniform), 1e-6 * b.W)
    lumf = fz.minimum_fluidization_velocity(LV, LR, LM, LS)
    near("liquid ratio at U_mf = 0.99", fz.distributor_ratio(lumf, LV, LR, LM, LS), 0.99, 1e-9)


def test_waves():
    for med, r, U1, U2 in ((P, R, 0.01, 0.02), (P, R, 0.02, 0.01), (P, R, 0.005, 0.01),
                           (P, R, 0.01, 0.005), (P, R, 0.02, 0.03),
                           (LM, LR, 0.03, 0.06), (LM, LR, 0.06, 0.03)):
        s = fz.inlet_step(U1, U2, 0.1, r, med)
        tag = f"{U1}->{U2} re={med.re_term}"
        near(f"f(theta1; U1) = 0 {tag}", fz.bed_flux(s.theta1, U1, r, med), 0.0, 1e-15)
        near(f"f(theta2; U2) = 0 {tag}", fz.bed_flux(s.theta2, U2, r, med), 0.0, 1e-15)
        ws = s.bottom
        ok = abs(ws[0].theta_lo - s.theta2) < 1e-15 and abs(ws[-1].theta_hi - s.theta1) < 1e-15
        ok = ok and all(abs(a.theta_hi - b.theta_lo) < 1e-15 for a, b in zip(ws, ws[1:]))
        check(f"bottom waves connect theta2 to theta1 {tag}", ok)
        check(f"wave speeds ordered {tag}",
              all(a.speed_hi <= b.speed_lo + 1e-14 for a, b in zip(ws, ws[1:]))
              and all(w.speed_lo <= w.speed_hi + 1e-14 for w in ws))
        for w in ws:
            if w.kind == "shock":
                rh = (fz.bed_flux(w.theta_hi, U2, r, med) - fz.bed_flux(w.theta_lo, U2, r, med)
                      - w.speed_lo * (w.theta_hi - w.theta_lo))
                check(f"shock Rankine-Hugoniot {tag}", abs(rh) < 1e-15, f"{rh:.2g}")
            else:
                h = 1e-6
                fd = (fz.bed_flux(w.theta_lo + h, U2, r, med) - fz.bed_flux(w.theta_lo - h, U2, r, med)) / (2 * h)
                near(f"fan edge = f' (finite difference) {tag}", w.speed_lo, fd, 1e-8)
        for a, b in zip(ws, ws[1:]):  # compound: shock tangent to the fan
            near(f"compound tangency {tag}", a.speed_hi, b.speed_lo, 1e-10)
        near(f"mass H2 theta2 = H1 theta1 {tag}", s.H2 * s.theta2, s.H1 * s.theta1, 1e-15)
        near(f"surface moves with the bulk {tag}", s.top[0].speed_lo, U2 - U1, 1e-15)


def _godunov(U, th0, dx, t_end, vt, n=4.65):
    """First-order Godunov for theta_t + f_x = 0, f = theta (U - v_t eps^n),
    zero flux at both ends; flux extrema from a fine table between the states."""
    tab = np.linspace(0.0, 0.7, 70001)
    ftab = tab * (U - vt * (1 - tab) ** n)
    th = th0.copy()
    t = 0.0
    fmax = 0.06
    dt = 0.45 * dx / fmax
    while t < t_end - 1e-12:
        h = min(dt, t_end - t)
        a, b = th[:-1], th[1:]
        ia = np.rint(a / 1e-5).astype(int)
        ib = np.rint(b / 1e-5).astype(int)
        fl = np.empty(len(a))
        for j in range(len(a)):
            lo, hi = (ia[j], ib[j]) if ia[j] <= ib[j] else (ib[j], ia[j])
            seg = ftab[lo:hi + 1]
            fl[j] = seg.min() if ia[j] <= ib[j] else seg.max()
        flux = np.concatenate([[0.0], fl, [0.0]])
        th = th - h / dx * (flux[1:] - flux[:-1])
        t += h
    return th


def test_finite_volume_front():
    vt = fz.terminal_velocity(R, P)
    U1, U2 = 0.005, 0.01
    s = fz.inlet_step(U1, U2, V, R, P)
    n = 600
    dx = 0.3 / n
    xc = (np.arange(n) + 0.5) * dx
    th0 = np.where(xc < s.H1, s.theta1, 0.0)
    t = 4.0
    th = _godunov(U2, th0, dx, t, vt)
    mid = 0.5 * (s.theta1 + s.theta2)
    i = int(np.argmax(th > mid))  # first cell above the bottom front level
    x_front = xc[i - 1] + (mid - th[i - 1]) / (th[i] - th[i - 1]) * dx
    speed = x_front / t
    check("finite-volume bottom shock speed within 2%",
          abs(speed / s.bottom[0].speed_lo - 1) < 0.02,
          f"{speed:.5g} vs {s.bottom[0].speed_lo:.5g}")
    half = 0.5 * s.theta1
    j = int(np.where(th > half)[0][-1])
    x_surf = xc[j] + (th[j] - half) / (th[j] - th[j + 1]) * dx
    check("finite-volume surface speed within 2%",
          abs((x_surf - s.H1) / t / s.surface_velocity - 1) < 0.02,
          f"{(x_surf - s.H1) / t:.5g} vs {s.surface_velocity:.5g}")
    near("finite-volume conserves particles", float(th.sum() * dx), float(th0.sum() * dx), 1e-12)


def test_correlations():
    near("Rowe n -> 4.7 at Re 0", fz.rz_exponent_rowe(1e-12), 4.7, 1e-6)
    near("Rowe n -> 0.41/0.175 at large Re", fz.rz_exponent_rowe(1e12), 0.41 / 0.175, 1e-6)
    near("Khan-Richardson n -> 4.8 at Ar 0", fz.rz_exponent_khan_richardson(1e-12), 4.8, 1e-6)
    near("Khan-Richardson n -> 2.4 at large Ar", fz.rz_exponent_khan_richardson(1e14), 2.4, 1e-5)
    near("Richardson-Zaki n(Re<0.2) = 4.65", fz.rz_exponent_richardson_zaki(0.01), 4.65, 0.0)
    near("Richardson-Zaki n(Re>500) = 2.39", fz.rz_exponent_richardson_zaki(800.0), 2.39, 0.0)
    # table-1 particles: Re_t ~ 1e-2, all correlations near the model's 4.65
    ret = fz.terminal_reynolds(R, P)
    check("table-1 Re_t about 1e-2", 5e-3 < ret < 2e-2, f"{ret:.3g}")
    near("Rowe n for table-1 particles ~ 4.65", fz.rz_exponent_rowe(ret), 4.65, 0.1)
    # Schiller-Naumann -> Stokes at low Re
    small = fz.Medium(rho_s=2500.0, rho_g=1000.0, mu=1e-3, g=9.81)
    r = 1e-6
    vs = (small.rho_s - small.rho_g) * small.g * (2 * r) ** 2 / (18 * small.mu)
    near("Schiller-Naumann -> Stokes at Re << 1", fz.schiller_naumann_terminal(r, small) / vs, 1.0, 1e-3)
    # the model's v_t ([6], Putnam) close to the standard drag curve for 1 mm glass in water
    vt_m, vt_sn = fz.terminal_velocity(LR, LM), fz.schiller_naumann_terminal(LR, LM)
    check("v_t of [6] within 2% of Schiller-Naumann (1 mm glass/water)",
          abs(vt_m / vt_sn - 1) < 0.02, f"{vt_m:.5g} vs {vt_sn:.5g}")


def test_uniform_zone_stability():
    """Linear stability of the uniform zone (uniform_zone_modes)."""
    vt = fz.terminal_velocity(LR, LM)

    class NoStress:
        def slope(self, theta):
            return 0.0
    for frac in (0.2, 0.5):
        U = frac * vt
        th = fz.uniform_theta(U, LR, LM)
        # long waves: the slow root moves at the kinematic speed f'(theta)
        # of the drift flux (exp(ikx + st): speed -Im(s)/k), to 1e-3 at k 1/m
        k = 1.0
        s = fz.uniform_zone_modes(U, k, LR, LM, fz.LIQUID_BED_STRESS)
        slow = s[np.argmin(np.abs(s))]
        c = fz.bed_flux_derivative(th, U, LR, LM)
        check(f"slow mode at the kinematic speed, {frac} v_t",
              abs(-slow.imag / k / c - 1) < 1e-3, f"{-slow.imag / k:.6g} vs {c:.6g}")
        # without a stress the uniform bed is unstable (Jackson 1963)
        check(f"unstable without a stress, {frac} v_t",
              fz.uniform_zone_growth_rate(U, np.pi / 0.01, LR, LM, NoStress()) > 0)
    # the liquid bed's Ps 50 Pa holds it stable at the grid scale of its
    # tutorial (dx 5 mm) and of the paper's coarser grids up to 0.8 v_t
    for frac, dx in ((0.2, 0.005), (0.4, 0.005), (0.6, 0.005), (0.8, 0.005),
                     (0.4, 0.01), (0.8, 0.01)):
        g = fz.uniform_zone_growth_rate(frac * vt, np.pi / dx, LR, LM, fz.LIQUID_BED_STRESS)
        check(f"liquid bed stable at k = pi/dx, dx {dx}, {frac} v_t", g < 0, f"{g:.4g} 1/s")


def test_input():
    check("steady_bed rejects U >= v_t", _raises(lambda: fz.steady_bed(0.2, V, R, P, ST)))
    check("steady_bed rejects inventory <= 0", _raises(lambda: fz.steady_bed(0.01, 0.0, R, P, ST)))
    check("steady_bed rejects a bed taller than the column",
          _raises(lambda: fz.steady_bed(0.09, V, R, P, ST, column_length=1.0)))


if __name__ == "__main__":
    for name, fn in sorted(globals().items()):
        if name.startswith("test_") and callable(fn):
            try:
                fn()
            except Exception:  # noqa: BLE001
                _failed += 1
                print(f"FAIL: {name} raised:")
                traceback.print_exc()
    print(f"{_passed} passed, {_failed} failed")
    sys.exit(1 if _failed else 0)
