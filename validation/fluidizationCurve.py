#!/usr/bin/python3
"""The fluidization curve (issue 13): a bed of the paper's table-1
particles (problem 8: r 1 mm, rho_s 1000 kg/m3, 0.1 m3/m2) on a
distributor under a series of steady superficial gas velocities U from 0 to
2 U_mf.

Runs tutorials/fluidizationCurve (100 cells, 4000 parcels, dt 5e-4, 120 s)
once per U and measures at the last written time, against the steady bed
of the same drag [6] and stress [7] (fluidization.steady_bed, with the
isentropic gas of the case and the inlet's superficial velocity at the
density of the bottom cell):
- the pressure drop across the bed, dp = p_in - p_out - g int rho_G dx,
  with p_in the pressure on the distributor face (doc/scheme.md 4.5: [15]
  over the half cell below the bottom cell centre, with its parcels'
  weight and share of the stress gradient), against W - tau_in with the
  solver's own stress on the distributor (the mixture balance of a bed at
  rest; within 0.5%), and against the ODE's W - tau(0) - dphi (reported:
  below U_mf the stiff stress near packing makes tau(0) sensitive to
  theta to 35000 Pa per unit theta);
- theta in the uniform zone (U >= U_mf) against the drift-flux theta_u of
  the same drag law (within 1%);
- the surface (theta = theta0/2 level of the cell profile) against the
  same level of the ODE profile averaged with the solver's hat weights
  (within 1 mm);
- U_mf: the U at which theta at the distributor (the bottom cell, against
  the hat-averaged uniform theta) comes within 1% of theta_u, interpolated
  in the measured curve, against the ODE's (within 2%): the ODE's theta at
  x = 0 (root found), and the ODE bed measured as the solver is (its
  bottom cell's hat average, interpolated between the same U).
Writes results/fluidizationCurve.json and results/fluidizationCurve.png.
"""
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import caselib  # noqa: E402
import fluidization as fz  # noqa: E402
import foamio  # noqa: E402

P = "fluidization curve"
MEDIUM, R, V = fz.CURVE_MEDIUM, fz.CURVE_RADIUS, fz.CURVE_INVENTORY
GAS, STRESS = fz.CURVE_GAS, fz.TABLE1_STRESS
P_OUT = 1.0e5
US = [0.0, 1e-4, 2e-4, 3e-4, 4e-4, 5e-4, 6e-4, 7e-4, 8.5e-4]


def reference(U, inventory=V, r=R, medium=MEDIUM, stress=STRESS, gas=GAS,
              p_out=P_OUT, column_length=1.0):
    """Steady bed of the velocity inlet: the mass flux U rho_G at the
    distributor's own pressure (fixed point on p(0)); the table-1 bed of
    this tutorial unless told otherwise."""
    rho_in = gas.rho_ref
    for _ in range(4):
        b = fz.steady_bed(U, inventory, r, medium, stress, gas=gas,
                          column_length=column_length, p_out=p_out,
                          rho_in=rho_in)
        rho_in = gas.rho(b.p0)
    return b


def measure(case, t=None, medium=MEDIUM, stress=STRESS, p_out=P_OUT,
            inventory=V):
    """What the solver wrote at time t (default the last): cell centres and
    faces, theta, p, the distributor pressure p_in, the pressure drop and
    the buoyant bed weight W (uniform cells from x = 0)."""
    t = float(foamio.times(case)[-1]) if t is None else t
    x, th = foamio.profile(case, t)
    td = os.path.join(case, foamio.time_dir(case, t))
    n = x.size
    p = foamio.read_field(os.path.join(td, "p"), n)
    rhoG = foamio.read_field(os.path.join(td, "rho.air"), n)
    a = foamio.read_field(os.path.join(td, "alphaRho.air"), n)
    dx = np.full(n, (x[0] + x[-1])/n)
    xf = np.concatenate([[0.0], np.cumsum(dx)])
    g = medium.g
    # Parcels of the distributor's half cell (segment 0) and of segment 1
    pc = foamio.parcels(case, t)
    xp = pc["axialPosition"]
    vol = pc["nParticle"]*np.pi/6*pc["d"]**3
    h0, h1 = x[0] - xf[0], x[1] - x[0]
    thf0 = vol[xp < x[0]].sum()/h0
    thf1 = vol[(xp >= x[0]) & (xp < x[1])].sum()/h1
    tau = stress.tau(th)
    stressShare = (thf0/thf1)*(tau[1] - tau[0])/h1 if thf1 > 0 else 0.0
    p_in = p[0] + h0*(thf0*medium.rho_s*g + stressShare + a[0]*g)
    dp = p_in - p_out - g*np.sum(rhoG*dx)
    # The solver's stress on the distributor face: tau_0 continued across
    # the half cell with the stress force its parcels take from face 1
    tau_in = tau[0] - h0*stressShare
    W = medium.rho_s*g*medium.buoyancy*inventory
    return dict(t=t, x=x, xf=xf, theta=th, p=p, p_in=p_in, dp=dp,
                tau_in=tau_in, W=W, balance_err=dp/(W - tau_in) - 1,
                surface=foamio.level_from_top(x, th, 0.5*th[0]))


def compare(m, b):
    """Solver against the steady bed b: dp, uniform zone, surface."""
    ref = b.hat_average(m["xf"])
    out = dict(dp_ref=b.dp_bed, W=b.W, tau0=b.tau0,
               dp_err=m["dp"]/b.dp_bed - 1,
               surface_ref=foamio.level_from_top(m["x"], ref, 0.5*ref[0]),
               surface_ode=b.surface_level, theta0_ref=ref[0],
               theta_u=b.theta_uniform)
    out["surface_err"] = m["surface"] - out["surface_ref"]
    # uniform zone: cells where the hat-averaged ODE is within 0.1% of
    # theta_u, two cells or more below the surface
    zone = ((np.abs(ref/b.theta_uniform - 1) < 1e-3)
            & (m["x"] < out["surface_ref"] - 2*(m["x"][1] - m["x"][0])))
    out["zone_cells"] = int(zone.sum())
    out["zone_err"] = (float(np.max(np.abs(m["theta"][zone]/b.theta_uniform - 1)))
                       if zone.any() else None)
    return out


def run_case(U, name, endTime=None, parcels=None, tutorial="fluidizationCurve",
             cloud=None, mesh=None):
    """The tutorial at inlet velocity U, run; cloud: cloudProperties entries
    added to the tutorial's; mesh: blockMeshDict entries changed."""
    case = caselib.copy_case(tutorial, name)
    if mesh:
        caselib.set_entries(os.path.join(case, "system", "blockMeshDict"),
                            mesh)
    caselib.set_entries(os.path.join(case, "constant", "gasProperties"),
                        {"columnEnds/bottom/superficialVelocity":
                         "constant %.17g" % U})
    if endTime is not None:
        caselib.set_entries(os.path.join(case, "system", "controlDict"),
                            {"endTime": endTime})
    if parcels is not None:
        caselib.set_entries(os.path.join(case, "constant", "cloudProperties"),
                            {"injection/bed/nParcels": parcels})
    if cloud:
        caselib.add_entries(os.path.join(case, "constant", "cloudProperties"),
                            cloud)
    caselib.run(case, "blockMesh")
    wall = caselib.run(case, "mppicDenseFoam")
    return case, wall


def umf_from_curve(Us, ratio):
    """U where theta(bottom)/theta_u first reaches 0.99 (linear between the
    measured points)."""
    for i in range(1, len(Us)):
        if ratio[i - 1] < 0.99 <= ratio[i]:
            return Us[i - 1] + (0.99 - ratio[i - 1])*(Us[i] - Us[i - 1])/(ratio[i] - ratio[i - 1])
    return None


def main():
    rows = []
    meas, refs, cmps, walls = [], [], [], []
    for U in US:
        case, wall = run_case(U, "fluidizationCurve_U%g" % U)
        m, b = measure(case), reference(U)
        c = compare(m, b)
        meas.append(m); refs.append(b); cmps.append(c); walls.append(wall)
        label = "U %.3g mm/s" % (1e3*U)
        if U > 0:
            rows.append(caselib.row(P, "dp vs W - tau_in (own stress) [Pa]", label,
                                    b.W - m["tau_in"], None, m["dp"], wall))
            rows.append(caselib.row(P, "dp vs ODE W - tau(0) [Pa]", label,
                                    b.dp_bed, None, m["dp"]))
        else:
            # no flow: both sides of the balance are zero, so the row is
            # the pressure drop against the bed weight it would carry
            rows.append(caselib.row(P, "dp/W (no flow: 0)", label, None, None,
                                    m["dp"]/b.W, wall))
        if c["zone_err"] is not None:
            zone = np.mean(m["theta"][:3])
            rows.append(caselib.row(P, "theta uniform zone", label,
                                    b.theta_uniform, None, float(zone)))
        rows.append(caselib.row(P, "surface (theta0/2) [m]", label,
                                c["surface_ref"], None, m["surface"]))
        print("U %.4g: dp %.3f vs W - tau_in %+.3f%%; ref %.3f (%+.3f%%), W - tau0 %.3f; surface %.4f ref %.4f"
              " (%+.2f mm); zone %s cells, max err %s" % (
                  U, m["dp"], 100*m["balance_err"], b.dp_bed, 100*c["dp_err"], b.W - b.tau0,
                  m["surface"], c["surface_ref"], 1e3*c["surface_err"],
                  c["zone_cells"], c["zone_err"]), flush=True)
    # U_mf: theta at the bottom cell against the hat average of theta_u
    ratio = [m["theta"][0]/c["theta_u"] if U > 0 else 0.0
             for U, m, c in zip(US, meas, cmps)]
    umf = umf_from_curve(US, ratio)
    umf_ode = fz.minimum_fluidization_velocity(V, R, MEDIUM, STRESS, gas=GAS,
                                               rho_in=GAS.rho(P_OUT + 800))
    # the same measurement of the ODE bed: its profile averaged with the
    # bottom cell's hat weights, interpolated between the same U
    ratio_hat = [c["theta0_ref"]/c["theta_u"] if U > 0 else 0.0
                 for U, c in zip(US, cmps)]
    umf_hat = umf_from_curve(US, ratio_hat)
    rows.append(caselib.row(P, "U_mf [m/s] (vs the ODE's theta at x = 0)",
                            "theta(0) = 0.99 theta_u", umf_ode, None, umf))
    rows.append(caselib.row(P, "U_mf [m/s] (vs the ODE bed on the bottom "
                            "cell, same U points)", "theta(0) = 0.99 theta_u",
                            umf_hat, None, umf))
    print("U_mf %s; ODE %.6g (theta at x = 0), %.6g (bottom cell's hat "
          "average, same U points)" % (umf, umf_ode, umf_hat))
    caselib.save("fluidizationCurve", rows)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    Uf = np.linspace(0, US[-1], 60)
    curve = [reference(U) for U in Uf]
    ax[0].plot(1e3*Uf, [b.dp_bed for b in curve], "k-", label="steady ODE: W - tau(0)")
    ax[0].plot(1e3*np.array(US), [m["dp"] for m in meas], "ro", label="mppicDenseFoam")
    ax[0].axhline(refs[0].W, color="b", ls="--", label="W = M g (1 - rho_G/rho_s)/A")
    ax[0].axvline(1e3*umf_ode, color="g", ls=":", label="U_mf (ODE)")
    ax[0].set_xlabel("superficial velocity U [mm/s]")
    ax[0].set_ylabel("pressure drop across the bed [Pa]")
    ax[0].legend(fontsize=8)
    for U, m, b in list(zip(US, meas, refs))[::2]:
        xs = np.linspace(0, 0.25, 400)
        ax[1].plot(xs, b.theta(xs), "-", lw=0.8)
        ax[1].plot(m["x"], m["theta"], "o", ms=3, label="U %.2g mm/s" % (1e3*U))
    ax[1].set_xlim(0, 0.25)
    ax[1].set_xlabel("height [m]")
    ax[1].set_ylabel("theta")
    ax[1].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(caselib.RESULTS, "fluidizationCurve.png"), dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main())
