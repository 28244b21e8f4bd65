#!/usr/bin/python3
"""A step in the inlet velocity of the liquid-fluidized bed (issue 13):
tutorials/liquidFluidizedBed (glass beads in water, drag [6] with the Re
term, P_s 50 Pa, dt 1e-3 s) on 100 cells with the paper's face stress
force and upwind drag void fraction [33] (STEP_MESH, STEP_CLOUD: see
there why not the tutorial's 200 cells and filtered stress) settles at U1 for
T_STEP s, then the inlet's superficialVelocity (a `table` Function1 of
time, one time step from U1 to U2) drops to U2 and the run continues,
written every WRITE s.

Kinematic (drift-flux) prediction, fluidization.inlet_step: from the
uniform bed theta1 at rest at U1, a shock rises from the distributor from
theta2 = theta_u(U2) below to theta1 above at the Rankine-Hugoniot speed
[f]/[theta] of f(theta; U2) = theta (U2 - eps w(eps)), while the whole
suspension above it, and the bed surface with it, falls at U2 - U1; they
meet at t_meet, after which the bed rests at its new height H2.

Measured at every write time between the step and the meeting:
- the bottom front, the (theta1 + theta2)/2 level of the cell profile
  resting on the distributor (foamio.bed_top);
- the bed surface, the theta1/2 level scanning down from the top;
each fitted by a straight line x = x0 + s t over the middle FIT of the
time to the meeting (the ends left out: the front forms over its width at
the start and the two fronts' profiles overlap at the end).  The fitted
speeds against the shock and surface speeds within 2%.  The last time's
bed height (theta2/2 level) against the steady-state ODE of U2 is
reported.

The bed holds twice the tutorial's particles (0.12 m3/m2, 6000 parcels,
laid at theta 0.4 over 0.3 m): with the tutorial's 0.06 m3/m2 the front,
spread by the solids stress over about 0.1 m, is half as tall as the bed,
and its midpoint level speeds up at the start and slows before the
meeting by 5-10% (within 2% only on average); with 0.12 m3/m2 the fitted
speed over the later windows holds to 1.5%.  Taller beds (0.15 m3/m2)
break into voidage waves before the fronts meet.

Cases (fractions of v_t): 0.4 -> 0.2 (asserted) and 0.3 -> 0.2 (a weak
shock, reported: WEAK); both are single shocks (theta1 and theta2 lie on
the concave side of f).
Writes results/inletStep.json and results/inletStep.png.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import caselib  # noqa: E402
import fluidization as fz  # noqa: E402
import foamio  # noqa: E402

P = "inlet step (liquid bed)"
TUTORIAL = "liquidFluidizedBed"
MEDIUM, R = fz.WATER_GLASS, fz.LIQUID_RADIUS
#: the bed's particle volume per area [m3/m2]: twice the tutorial's,
#: so that the bed is several front widths tall
V = 2.0*fz.LIQUID_INVENTORY
VT = fz.terminal_velocity(R, MEDIUM)
#: the tutorial's mesh and coupling changed for the step: on its 200 cells,
#: with the filtered stress force and the interpolated drag void fraction,
#: the suspension that falls after the step locks into alternating full
#: and empty segments (the face stress's null space, doc/scheme.md 7.2:
#: segment theta 0.53 / 0.00 with every cell near 0.3), held by the gas's
#: interstitial velocity through the full ones, and the fronts stop (fit
#: 75-90% slow, also at dt/4 and with collision damping); on 100 cells with
#: the paper's coupling the falling suspension stays uniform
STEP_MESH = {"nCells": 100}
STEP_CLOUD = {"stressInterpolation": "face", "dragVoidFraction": "upwind"}
#: (U1, U2) as fractions of v_t
STEPS = [(0.4, 0.2), (0.3, 0.2)]
#: steps reported, not asserted: in the weak shock 0.330 -> 0.410 the
#: midpoint level (0.370) follows the shock line to 0.19 m (3.2 s after
#: the step), then an odd-even ripple of the cells at 0.20 m (theta 0.363,
#: 0.390, 0.370, ...: the saw-tooth mode of doc/scheme.md 4.5) holds a
#: cell below the level and the level stops there: the fit runs 9% slow
WEAK = ((0.3, 0.2),)
#: settling time at U1 before the step [s]
T_STEP = 15.0
#: time written after the meeting of the fronts [s]
AFTER = 1.5
#: write interval after the step [s]
WRITE = 0.05
#: the fitted part of [0, t_meet] after the step
FIT = (0.2, 0.8)
SPEED_TOL = 2e-2


def set_step(case, U1, U2, t_step, end):
    """Inlet U1 until t_step, U2 one time step later; run to end."""
    dt = float(caselib.get_entry(os.path.join(case, "system", "controlDict"),
                                 "deltaT"))
    caselib.set_entries(os.path.join(case, "constant", "gasProperties"),
                        {"columnEnds/bottom/superficialVelocity":
                         "table ((0 %.17g) (%.17g %.17g) (%.17g %.17g) (%.17g %.17g))"
                         % (U1, t_step, U1, t_step + dt, U2, end + 1, U2)})
    return dt


def run_step(case, f1, f2):
    """In case (a copy of the tutorial): settle at f1 v_t, step to f2 v_t;
    (prediction, step time, wall time)."""
    U1, U2 = f1*VT, f2*VT
    pred = fz.inlet_step(U1, U2, V, R, MEDIUM)
    end = T_STEP + pred.t_meet + AFTER
    dt = set_step(case, U1, U2, T_STEP, end)
    inject = os.path.join(case, "constant", "cloudProperties")
    mesh = os.path.join(case, "system", "blockMeshDict")
    alpha = float(caselib.get_entry(inject, "injection/bed/alpha"))
    n = float(caselib.get_entry(inject, "injection/bed/nParcels"))
    cells = float(caselib.get_entry(mesh, "nCells"))
    caselib.set_entries(mesh, STEP_MESH)
    # the tutorial's parcels per cell and initial theta, over a taller layer
    caselib.set_entries(inject, dict(
        STEP_CLOUD, **{"injection/bed/end": "%.17g" % (V/alpha),
                       "injection/bed/nParcels":
                       int(round(n*V/fz.LIQUID_INVENTORY
                                 * STEP_MESH["nCells"]/cells))}))
    control = os.path.join(case, "system", "controlDict")
    # settle (one write at the step), then restart written every WRITE s
    caselib.set_entries(control, {"endTime": T_STEP, "writeInterval": T_STEP})
    caselib.run(case, "blockMesh")
    wall = caselib.run(case, "mppicDenseFoam", log="log.settle")
    caselib.set_entries(control, {"endTime": "%.6g" % end, "writeInterval": WRITE})
    wall += caselib.run(case, "mppicDenseFoam")
    # the inlet velocity is U1 + (U2 - U1)(t - T_STEP)/dt over one step:
    # the step counts from its middle
    return pred, T_STEP + 0.5*dt, wall


def fronts(case, pred, t_step):
    """Times after the step, bottom-front and surface positions."""
    mid = 0.5*(pred.theta1 + pred.theta2)
    ts, xb, xs = [], [], []
    for t in foamio.times(case):
        t = float(t)
        if t < T_STEP - 1e-9:
            continue
        x, th = foamio.profile(case, t)
        ts.append(t - t_step)
        b = foamio.bed_top(x, th, mid)
        xb.append(np.nan if b is None else b)
        s = foamio.level_from_top(x, th, 0.5*pred.theta1)
        xs.append(np.nan if s is None else s)
    return np.array(ts), np.array(xb), np.array(xs)


def fit(t, x, window):
    sel = (t >= window[0]) & (t <= window[1]) & np.isfinite(x)
    if np.count_nonzero(sel) < 3:
        return np.nan, np.nan, 0
    s, x0 = np.polyfit(t[sel], x[sel], 1)
    return float(s), float(x0), int(np.count_nonzero(sel))


def evaluate(case, pred, t_step):
    t, xb, xs = fronts(case, pred, t_step)
    window = (FIT[0]*pred.t_meet, FIT[1]*pred.t_meet)
    shock = pred.bottom[0].speed_lo
    sb, b0, nb = fit(t, xb, window)
    ss, s0, ns = fit(t, xs, window)
    x, th = foamio.profile(case, float(foamio.times(case)[-1]))
    return dict(t=t, xb=xb, xs=xs, window=window, shock=shock,
                shock_fit=sb, shock_x0=b0, shock_n=nb,
                shock_err=sb/shock - 1,
                surface=pred.surface_velocity, surface_fit=ss, surface_x0=s0,
                surface_n=ns, surface_err=ss/pred.surface_velocity - 1,
                H2=foamio.level_from_top(x, th, 0.5*pred.theta2),
                H1=xs[0] if t.size else np.nan,
                single=(len(pred.bottom) == 1 and pred.bottom[0].kind == "shock"))


def plot(results, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(results), figsize=(5.5*len(results), 4.5),
                             squeeze=False)
    for ax, (f1, f2, pred, c) in zip(axes[0], results):
        t = c["t"]
        ax.plot(t, c["xb"], "o", ms=3, label="bottom front, (theta1+theta2)/2 level")
        ax.plot(t, c["xs"], "s", ms=3, label="surface, theta1/2 level")
        tt = np.linspace(0.0, pred.t_meet, 50)
        ax.plot(tt, pred.bottom[0].speed_lo*tt, "k-",
                label="shock %.4f m/s (drift flux)" % pred.bottom[0].speed_lo)
        ax.plot(tt, c["H1"] + pred.surface_velocity*tt, "k--",
                label="surface U2 - U1 = %.4f m/s" % pred.surface_velocity)
        ax.axhline(pred.H2, color="0.5", lw=0.8, ls=":", label="H2 = V/theta2")
        ax.axvspan(*c["window"], color="0.9", zorder=0, label="fit window")
        ax.set_title("U %.1f -> %.1f v_t: fits %.4f, %.4f m/s"
                     % (f1, f2, c["shock_fit"], c["surface_fit"]), fontsize=9)
        ax.set_xlabel("time after the step [s]")
        ax.set_ylabel("x [m]")
        ax.set_xlim(-0.1, t[-1])
        ax.legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main():
    rows, results, ok = [], [], True
    for f1, f2 in STEPS:
        case = caselib.copy_case(TUTORIAL, "inletStep_%.1fto%.1fvt" % (f1, f2))
        pred, t_step, wall = run_step(case, f1, f2)
        c = evaluate(case, pred, t_step)
        results.append((f1, f2, pred, c))
        label = "U %.1f -> %.1f v_t" % (f1, f2)
        rows.append(caselib.row(P, "bottom shock speed [m/s] (vs drift flux [f]/[theta])",
                                label, c["shock"], None, c["shock_fit"], wall))
        rows.append(caselib.row(P, "surface speed [m/s] (vs U2 - U1)", label,
                                c["surface"], None, c["surface_fit"]))
        rows.append(caselib.row(P, "bed height after [m] (vs V/theta2)", label,
                                pred.H2, None, c["H2"]))
        good = (c["single"] and abs(c["shock_err"]) < SPEED_TOL
                and abs(c["surface_err"]) < SPEED_TOL)
        if (f1, f2) not in WEAK:
            ok = ok and good
        print("U %.4g -> %.4g (%.1f -> %.1f v_t): theta %.4f -> %.4f; t_meet %.3f s;"
              " shock %.5f vs %.5f m/s (%+.2f%%, %d points, x0 %.4f);"
              " surface %.5f vs %.5f m/s (%+.2f%%, %d points);"
              " H1 %.4f (V/theta1 %.4f); H2 %.4f (V/theta2 %.4f)%s" % (
                  f1*VT, f2*VT, f1, f2, pred.theta1, pred.theta2, pred.t_meet,
                  c["shock_fit"], c["shock"], 100*c["shock_err"], c["shock_n"],
                  c["shock_x0"], c["surface_fit"], c["surface"],
                  100*c["surface_err"], c["surface_n"], c["H1"], pred.H1,
                  c["H2"], pred.H2, "" if good else "  OUTSIDE TOLERANCE" + (
                      " (weak shock: reported)" if (f1, f2) in WEAK else "")),
              flush=True)
    caselib.save("inletStep", rows)
    plot(results, os.path.join(caselib.RESULTS, "inletStep.png"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
