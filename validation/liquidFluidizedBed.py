#!/usr/bin/python3
"""A liquid-fluidized bed (issue 13): glass beads (1 mm diameter, 2500
kg/m3, 0.06 m3/m2) in water (1000 kg/m3, 1e-3 Pa s), drag [6] with the
Re^(2/3) term, Harris-Crighton stress [7] (P_s 50 Pa, alphaPacked 0.6), at
superficial velocities between U_mf (16 mm/s with this stress) and 0.8 of
the terminal velocity v_t (0.146 m/s, Re_t 146).

Runs tutorials/liquidFluidizedBed (200 cells over 1 m, 6000 parcels, dt
1e-3 s, 20 s, the stress force filtered and the drag's void fraction
interpolated; water as the stiff isentropic state pRef 1e8 Pa, gamma 1.4)
once per U; from 0.7 v_t on the bed's top reaches the outlet of the 1 m
column, so those run a 2 m column of 400 cells (the same 5 mm) for 80 s.
The bed is steady but not still (its parcels move by a fraction of a
cell), so every measure is averaged over the written times (every 1 s) of
the last AVERAGE part of the run, against the steady bed of the same drag
and stress (fluidization.steady_bed with the case's state and the inlet's
superficial velocity at the density of the bottom cell,
fluidizationCurve.reference):
- theta in the uniform zone against the drift-flux theta_u of the same
  drag law, U = eps w(eps) (every cell within 0.5%): the cells where the
  hat-averaged ODE is within 0.1% of theta_u and two cells or more below
  the surface, the distributor's included;
- the expanded bed height, the theta_u/2 level of the cell profile, against
  the same level of the ODE profile averaged with the solver's hat weights
  (within 1%);
- the pressure drop p_in - p_out - g int rho_G dx against W - tau_in with
  the solver's stress on the distributor (reported);
- Richardson & Zaki's U = v_t eps^n with n(Re_t) of Richardson & Zaki
  (1954), Rowe (1987) and Khan & Richardson (1989), v_t of Schiller &
  Naumann: the experimental anchor, reported beside the model (not
  asserted: [6] is not the standard drag curve).
Writes results/liquidFluidizedBed.json and results/liquidFluidizedBed.png.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import caselib  # noqa: E402
import fluidization as fz  # noqa: E402
import fluidizationCurve as fc  # noqa: E402

P = "liquid fluidized bed"
TUTORIAL = "liquidFluidizedBed"
MEDIUM, R, V = fz.WATER_GLASS, fz.LIQUID_RADIUS, fz.LIQUID_INVENTORY
GAS, STRESS = fz.WATER_SOFT, fz.LIQUID_BED_STRESS
P_OUT = 1.0e8
VT = fz.terminal_velocity(R, MEDIUM)
#: superficial velocities as fractions of v_t (0.2 v_t = 1.8 U_mf)
FRACTIONS = [0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8]
#: from this fraction on, the bed's exponential top (length P_s
#: theta_cp/(W/V)) reaches the outlet of the tutorial's 1 m column: a 2 m
#: column of 400 cells, run for TALL_END s (the bed expands from the
#: tutorial's 0.15 m for about 40 s at 0.8 v_t)
TALL_FROM = 0.65
TALL_MESH = {"length": 2, "nCells": 400}
TALL_END = 80
#: the part of the run averaged (its written times, the last included)
AVERAGE = 0.5
ZONE_TOL = 5e-3
HEIGHT_TOL = 1e-2


def column(frac):
    """(blockMeshDict entries or None, end time or None, column length) of
    the run at frac v_t."""
    if frac >= TALL_FROM:
        return TALL_MESH, TALL_END, float(TALL_MESH["length"])
    return None, None, 1.0


def reference(U, length=1.0):
    return fc.reference(U, V, R, MEDIUM, STRESS, GAS, P_OUT, length)


def measure(case, t=None):
    return fc.measure(case, t, MEDIUM, STRESS, P_OUT, V)


def measure_average(case):
    """fc.measure averaged over the written times of the last AVERAGE of
    the run (theta, p, p_in, dp, tau_in; x, xf of the mesh)."""
    ts = [float(t) for t in fc.foamio.times(case)]
    ms = [measure(case, t) for t in ts if t >= (1 - AVERAGE)*ts[-1] - 1e-9]
    m = dict(ms[-1], times=[mi["t"] for mi in ms])
    for key in ("theta", "p", "p_in", "dp", "tau_in"):
        m[key] = np.mean([mi[key] for mi in ms], axis=0)
    m["balance_err"] = m["dp"]/(m["W"] - m["tau_in"]) - 1
    return m


def run_case(U, name, endTime=None, parcels=None, cloud=None, mesh=None):
    return fc.run_case(U, name, endTime, parcels, tutorial=TUTORIAL,
                       cloud=cloud, mesh=mesh)


def evaluate(case, U):
    """(time-averaged measurement, reference bed, comparison) of a finished
    run at U: the uniform zone and the theta_u/2 height."""
    m = measure_average(case)
    x, th = m["x"], m["theta"]
    b = reference(U, m["xf"][-1])
    c = fc.compare(m, b)
    ref = b.hat_average(m["xf"])
    dx = x[1] - x[0]
    half = 0.5*b.theta_uniform
    c["height"] = fc.foamio.level_from_top(x, th, half)
    c["height_ref"] = fc.foamio.level_from_top(x, ref, half)
    c["height_err"] = c["height"]/c["height_ref"] - 1
    zone = ((np.abs(ref/b.theta_uniform - 1) < 1e-3)
            & (x < c["height_ref"] - 2*dx))
    c["zone_cells"] = int(zone.sum())
    c["zone_theta"] = float(th[zone].mean()) if zone.any() else None
    c["zone_err"] = (float(np.max(np.abs(th[zone]/b.theta_uniform - 1)))
                     if zone.any() else None)
    return m, b, c


def richardson_zaki():
    """n of the three correlations at this bead's Re_t and Ar, and the
    Schiller-Naumann terminal velocity."""
    re_t = fz.terminal_reynolds(R, MEDIUM)
    ar = fz.archimedes(R, MEDIUM)
    return (fz.schiller_naumann_terminal(R, MEDIUM),
            {"Richardson-Zaki 1954": fz.rz_exponent_richardson_zaki(re_t),
             "Rowe 1987": fz.rz_exponent_rowe(re_t),
             "Khan-Richardson 1989": fz.rz_exponent_khan_richardson(ar)})


def main():
    rows = []
    vt_sn, ns = richardson_zaki()
    results = []
    ok = True
    for frac in FRACTIONS:
        U = frac*VT
        mesh, end, length = column(frac)
        case, wall = run_case(U, "liquidFluidizedBed_%.1fvt" % frac,
                              endTime=end, mesh=mesh)
        m, b, c = evaluate(case, U)
        results.append((frac, U, m, b, c))
        label = "U %.1f v_t = %.4g m/s%s" % (frac, U, "" if mesh is None
                                             else ", %g m column" % length)
        zone = c["zone_theta"]
        rows.append(caselib.row(P, "theta uniform zone, mean (vs drift flux)", label,
                                b.theta_uniform, None, zone, wall))
        rows.append(caselib.row(P, "bed height theta_u/2 level [m] (vs ODE)",
                                label, c["height_ref"], None, c["height"]))
        rows.append(caselib.row(P, "dp vs W - tau_in (own stress) [Pa]", label,
                                b.W - m["tau_in"], None, m["dp"]))
        rows.append(caselib.row(P, "theta uniform zone, max |theta/theta_u - 1|",
                                label, None, None, c["zone_err"]))
        # the model's uniform zone is stable at the cell-pair wavelength
        # 2 dx (and at every longer one)
        dx = m["x"][1] - m["x"][0]
        growth = fz.uniform_zone_growth_rate(U, np.pi/dx, R, MEDIUM, STRESS)
        rows.append(caselib.row(P, "uniform zone growth rate at k = pi/dx "
                                "(linear stability of the model) [1/s]", label,
                                None, None, growth))
        n_eff = fz.effective_exponent(b.theta_uniform, R, MEDIUM)
        rz = fz.rz_theta(U, vt_sn, ns["Rowe 1987"])
        rows.append(caselib.row(P, "theta, Richardson-Zaki (Rowe n %.3f; model n_eff %.3f)"
                                % (ns["Rowe 1987"], n_eff), label, rz, None, zone))
        good = (c["zone_err"] is not None and c["zone_err"] < ZONE_TOL
                and abs(c["height_err"]) < HEIGHT_TOL)
        ok = ok and good
        print("U %.4g (%.1f v_t, %g m column; averaged over %d writes, %g-%g s):"
              " zone %d cells, max |theta/theta_u - 1| %s (theta_u %.5f);"
              " height %.5f vs %.5f (%+.3f%%); dp %.3f vs W - tau_in %.3f (%+.3f%%);"
              " RZ-Rowe theta %.4f%s" % (
                  U, frac, length, len(m["times"]), m["times"][0], m["times"][-1],
                  c["zone_cells"], c["zone_err"], b.theta_uniform,
                  c["height"], c["height_ref"], 100*c["height_err"], m["dp"],
                  b.W - m["tau_in"], 100*m["balance_err"], rz,
                  "" if good else "  OUTSIDE TOLERANCE"),
              flush=True)
    rows.append(caselib.row(P, "terminal velocity [6] [m/s] (vs Schiller-Naumann)",
                            "Re_t %.4g" % fz.terminal_reynolds(R, MEDIUM), vt_sn, None, VT))
    for name, n in ns.items():
        rows.append(caselib.row(P, "RZ exponent n (%s)" % name, "Re_t %.4g"
                                % fz.terminal_reynolds(R, MEDIUM), n, None, None))
    caselib.save("liquidFluidizedBed", rows)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.4))
    Us = np.linspace(0.03, 0.9, 60)*VT
    ax[0].plot(Us, [fz.uniform_theta(U, R, MEDIUM) for U in Us], "k-",
               label="drift flux of [6] (U = eps w(eps))")
    for (name, n), ls in zip(ns.items(), ("--", "-.", ":")):
        ax[0].plot(Us, [fz.rz_theta(U, vt_sn, n) for U in Us], ls,
                   label="Richardson-Zaki n = %.2f (%s)" % (n, name))
    ax[0].plot([U for _, U, *_ in results],
               [c["zone_theta"] for *_, m, b, c in results], "ro",
               label="mppicDenseFoam (uniform zone)")
    ax[0].axvline(fz.minimum_fluidization_velocity(V, R, MEDIUM, STRESS), color="g",
                  ls=":", lw=0.8, label="U_mf")
    ax[0].set_xlabel("superficial velocity U [m/s]")
    ax[0].set_ylabel("theta")
    ax[0].set_title("1 mm glass beads in water")
    ax[0].legend(fontsize=7)
    for frac, U, m, b, c in results:
        xs = np.linspace(0, m["xf"][-1], 1600)
        line, = ax[1].plot(xs, b.theta(xs), "-", lw=0.8)
        ax[1].plot(m["x"], m["theta"], "o", ms=2.5, color=line.get_color(),
                   label="U = %.1f v_t" % frac)
    ax[1].set_xlabel("height [m]")
    ax[1].set_ylabel("theta")
    ax[1].set_title("bed profiles, time-averaged (lines: steady ODE)")
    ax[1].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(caselib.RESULTS, "liquidFluidizedBed.png"), dpi=110)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
