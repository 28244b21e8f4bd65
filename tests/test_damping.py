"""Collision damping (damping { type relaxation; }, doc/scheme.md 5.7).

- momentum per cell: with no gravity, drag, gas or solids stress a
  parcel's velocity changes only by the damping (parcels kept away from
  the walls, not sorted), so from the files of consecutive steps
  dP_i = sum_p S_i(x^{n+1}) m_p (v^{n+1} - v^n) is the damping's change of
  the hat-weighted particle momentum of cell i: it must be round-off,
  at most 1e-14 of the cell's sum_p S_i m_p |v_p| (a sum of about 50
  terms, each rounded to 1.1e-16 relative, with a margin), at every step,
  for each time-scale model, on a uniform and a graded column, with three
  sizes of parcel (one with a radius per parcel). The kinetic energy may
  not rise at any step (1e-14 relative: round-off), and must fall by at
  least 1% over the run (the damping acts);
- `damping { type none; }` writes files byte-identical to a case without
  the keyword (problem 8, 3 s);
- stability at the largest time steps the stability matrix holds at
  (validation/stability.py: problem 8 at dt 0.5 to 60 s, the dispersed
  slug at dt 0.4): the run ends, finite, every parcel inside, theta below
  close packing, problem 8's static bed within the matrix's tolerances
  (bedWall 0.5%, level0.35 one cell) and the slug's velocity within its
  0.5% of the drift-flux value;
- a single parcel (problem 8 gas and drag, 1000 particles, 15 s) is its
  own mean: its path with damping equals the undamped one (1e-12 m,
  1e-12 m/s: the damped run forms the fused pass's sums in a separate
  pass, equal to round-off), and it falls at the drift-flux terminal
  velocity (0.5%);
- a settling bed (problem 8 with damping, 40 s, written each 0.5 s; the
  slug has settled at about 21 s): the mean particle kinetic energy, once
  the bed has formed (from the first written time at which it is below 1%
  of its peak), never exceeds its value at that time;
- restart: problem 8 with damping, 2 s, restarted from 1 s, writes at 1.5
  and 2 s files byte-identical to the uninterrupted run's (uniform/time
  but for its time value, which OpenFOAM sums afresh from the restart
  time: tests/test_restart.py).
- parallel: the momentum case on two processors equals the serial run to
  round-off (1e-12 m, m/s).
Bad input of the damping dictionaries is in tests/test_badInput.py.
"""
import filecmp
import math
import os
import shutil

import numpy as np

import testlib
from testlib import check
import foamio
import stability
import test_parallel
import test_restart

ROOT = os.path.join(testlib.SCRATCH, "damping")
RHO = stability.RHO_S


def relaxation(time_scale="nonEquilibrium", e=0.9):
    return {"type": "relaxation",
            "timeScale": {"type": time_scale, "e": e}}


def make(spec):
    return stability.make_case(spec, root=ROOT)


def solve(case, args=()):
    rc, _, log = stability.run_solver(case, args=args)
    return rc, log


def hat(xc, x):
    """Padded-cell index k (cell k - 1) and upper weight w of positions x:
    segment k holds the cell centres below x, S_{k-1} = 1 - w, S_k = w,
    folded into the wall cells."""
    n = xc.size
    k = np.searchsorted(xc, x, side="right")
    w = np.where(k == 0, 1.0, 0.0)
    inner = (k > 0) & (k < n)
    ki = k[inner]
    w[inner] = (x[inner] - xc[ki - 1])/(xc[ki] - xc[ki - 1])
    return k, w


def cell_sums(xc, x, q):
    """sum_p S_i(x_p) q_p per cell i."""
    k, w = hat(xc, x)
    pad = np.zeros(xc.size + 2)
    np.add.at(pad, k, (1 - w)*q)
    np.add.at(pad, k + 1, w*q)
    return pad[1:-1]


def parcel_state(case, t):
    p = foamio.parcels(case, float(t))
    m = RHO*math.pi/6*p["d"]**3*p["nParticle"]
    return p["axialPosition"], p["U"][:, 1], m


def random_table(rng, x0, x1, amplitude, n=120):
    xs = np.linspace(x0, x1, n)
    vs = rng.uniform(-amplitude, amplitude, n)
    return "table (%s)" % " ".join("(%.17g %.17g)" % (a, b)
                                   for a, b in zip(xs, vs))


def momentum_case(name, time_scale, e, grading=1):
    rng = np.random.default_rng(16)
    dt, steps = 2e-3, 40
    spec = stability.base_spec(
        name=name, cells=20, g=0.0, grading=grading,
        species={"large": 1e-3, "small": 5e-4},
        drag={"type": "none"}, stress={"type": "none"},
        gas={"equationOfState": {"type": "none"}, "mu": 2e-2},
        injection=[
            {"species": "large", "nParcels": 200, "start": 0.3, "end": 0.7,
             "nParticle": 20000, "velocity": random_table(rng, 0.3, 0.7, 0.03)},
            {"species": "small", "nParcels": 150, "start": 0.35, "end": 0.65,
             "nParticle": 100000,
             "velocity": random_table(rng, 0.35, 0.65, 0.03)},
            {"species": "large", "nParcels": 40, "start": 0.4, "end": 0.6,
             "nParticle": 5000, "radiusRange": [8e-4, 1.2e-3],
             "velocity": random_table(rng, 0.4, 0.6, 0.03)}],
        dt=dt, endTime=steps*dt, writeInterval=dt,
        cloud={"sortInterval": 0, "damping": relaxation(time_scale, e)})
    return spec


def check_momentum(spec):
    name = spec["name"]
    case = make(spec)
    rc, log = solve(case)
    if not check("damping.%s.runs" % name, rc == 0, "(exit %d)" % rc):
        print(log[-2000:])
        return
    xc = foamio.cell_centres(case)
    order = np.argsort(xc)
    xc = xc[order]
    times = foamio.times(case)
    worst, worstTotal, moved, rise = 0.0, 0.0, 0.0, 0.0
    x0, v0, m = parcel_state(case, times[0])
    ke0 = ke = 0.5*np.sum(m*v0*v0)
    inside = True
    for t in times[1:]:
        x1, v1, m1 = parcel_state(case, t)
        inside = inside and bool(np.all((x1 > 0.05) & (x1 < 0.95)))
        dp = cell_sums(xc, x1, m1*(v1 - v0))
        scale = cell_sums(xc, x1, m1*np.abs(v0))
        occupied = scale > 0
        worst = max(worst, float(np.max(np.abs(dp[occupied])/scale[occupied])))
        worstTotal = max(worstTotal, abs(float(np.sum(m1*(v1 - v0))))
                         / float(np.sum(m1*np.abs(v0))))
        moved = max(moved, float(np.max(np.abs(v1 - v0))))
        ke1 = 0.5*np.sum(m1*v1*v1)
        rise = max(rise, (ke1 - ke)/ke)
        x0, v0, ke = x1, v1, ke1
    check("damping.%s.momentumPerCell" % name, inside and worst <= 1e-14,
          "(max |dP_i|/sum S m |v| %.2e over %d steps, largest parcel "
          "velocity change %.2e m/s; parcels away from the walls: %s)"
          % (worst, len(times) - 1, moved, inside))
    check("damping.%s.momentumTotal" % name, worstTotal <= 1e-14,
          "(max |dP|/sum m |v| %.2e)" % worstTotal)
    check("damping.%s.energyNeverRises" % name, rise <= 1e-14,
          "(largest relative rise of the kinetic energy in a step %.2e)"
          % rise)
    check("damping.%s.energyFalls" % name, ke <= 0.99*ke0,
          "(kinetic energy %.4e -> %.4e J)" % (ke0, ke))


def check_parallel():
    """The momentum case of nonEquilibrium on two processors, the column
    cut at 0.5 m through the parcels (each step writes, so parcels change
    processor every step), against the serial run: the sums are over the
    processors, so the parcels' x and v agree to round-off (1e-12)."""
    serial = os.path.join(ROOT, "momentum_nonEquilibrium")
    spec = momentum_case("momentum_parallel", "nonEquilibrium", 0.5)
    case = make(spec)
    xc = foamio.cell_centres(serial)    # the same mesh, in cell order
    with open(os.path.join(case, "constant", "cellDecomposition"), "w") as f:
        f.write(test_parallel.header("labelList", "cellDecomposition"))
        f.write("%d\n(\n%s\n)\n" % (xc.size, "\n".join(
            "1" if x < 0.5 else "0" for x in xc)))
    with open(os.path.join(case, "system", "decomposeParDict"), "w") as f:
        f.write(test_parallel.header("dictionary", "decomposeParDict")
                + 'numberOfSubdomains 2;\nmethod manual;\n'
                'coeffs { dataFile "cellDecomposition"; }\n')
    test_parallel.run_parallel(case)
    t = foamio.times(serial)[-1]
    xs, vs, _ = parcel_state(serial, t)
    xp, vp, _ = parcel_state(case, t)
    same = xs.size == xp.size
    dx = dv = float("inf")
    if same:
        i, j = np.argsort(xs), np.argsort(xp)
        dx = float(np.max(np.abs(xs[i] - xp[j])))
        dv = float(np.max(np.abs(vs[i] - vp[j])))
    check("damping.parallel", same and dx <= 1e-12 and dv <= 1e-12,
          "(2 processors against serial at %s s: max |dx| %.2e m, |dv| "
          "%.2e m/s)" % (t, dx, dv))


def sed_spec(name, **kw):
    return stability.base_spec(name=name, **kw)


def check_none_identical():
    plain = make(sed_spec("sedPlain", endTime=3, writeInterval=1))
    none = make(sed_spec("sedNone", endTime=3, writeInterval=1,
                         cloud={"damping": {"type": "none"}}))
    rcs = [solve(c)[0] for c in (plain, none)]
    diff = []
    n = 0
    for t in foamio.times(plain):
        for root, _, files in os.walk(os.path.join(plain, t)):
            for f in files:
                a = os.path.join(root, f)
                b = os.path.join(none, os.path.relpath(a, plain))
                n += 1
                if not (os.path.exists(b) and filecmp.cmp(a, b, shallow=False)):
                    diff.append(os.path.relpath(a, plain))
    same_times = foamio.times(plain) == foamio.times(none)
    check("damping.noneIdentical", rcs == [0, 0] and same_times and not diff
          and n > 0, "(exit %s, %d files compared, %d differ%s)"
          % (rcs, n, len(diff), (": " + ", ".join(diff[:5])) if diff else ""))


def check_stability():
    runs = [
        (sed_spec("sedDt0.5", dt=0.5, cloud={"damping": relaxation()}),
         [lambda c, s: stability.static_bed(c, s)]),
        (stability.slug_spec(name="slugDt0.4", dt=0.4,
                             cloud={"damping": relaxation("equilibrium")}),
         [stability.slug_velocity])]
    for spec, checks in runs:
        case = make(spec)
        rc, log = solve(case)
        inv = stability.invariants(case, spec)
        bad = ["%s: %s" % (k, v[1]) for k, v in inv.items()
               if not k.startswith("_") and not v[0]]
        res = []
        for f in checks:
            res += f(case, spec)
        failed = [r["text"] for r in res if not r["ok"]]
        ended = rc == 0 and abs(float(foamio.times(case)[-1])
                                - spec["endTime"]) < 1e-9
        check("damping.stable.%s" % spec["name"],
              ended and not bad and not failed,
              "(exit %d, dt %g, end %s; %s%s)"
              % (rc, spec["dt"], foamio.times(case)[-1],
                 "; ".join(r["text"] for r in res) or "invariants only",
                 ("; broken: " + "; ".join(bad)) if bad else ""))
        if rc != 0:
            print(log[-1500:])


def check_single_parcel():
    one = dict(stress={"type": "none"}, endTime=15,
               injection=[{"species": "particles", "nParcels": 1,
                           "start": 0.9, "end": 1.0, "nParticle": 1000}])
    plain = make(sed_spec("oneParcel", **one))
    damped = make(sed_spec("oneParcelDamped", cloud={"damping":
                                                     relaxation("isotropic")},
                           **one))
    rcs = [solve(c)[0] for c in (plain, damped)]
    dx = dv = 0.0
    for t in foamio.times(plain):
        a, b = foamio.parcels(plain, float(t)), foamio.parcels(damped, float(t))
        dx = max(dx, abs(a["axialPosition"][0] - b["axialPosition"][0]))
        dv = max(dv, abs(a["U"][0, 1] - b["U"][0, 1]))
    check("damping.singleParcel.unaffected", rcs == [0, 0] and dx <= 1e-12
          and dv <= 1e-12, "(exit %s; max |dx| %.2e m, |dv| %.2e m/s against"
          " the undamped run)" % (rcs, dx, dv))
    spec = sed_spec("oneParcelDamped", **one)
    r = stability.single_parcel(damped, spec)
    check("damping.singleParcel.terminal", all(c["ok"] for c in r),
          "(" + "; ".join(c["text"] for c in r) + ")")


def check_settling_energy():
    spec = sed_spec("sedEnergy", endTime=40, writeInterval=0.5,
                    cloud={"damping": relaxation()})
    case = make(spec)
    rc, _ = solve(case)
    r = stability.settling_energy(case, spec)[0]
    check("damping.settlingEnergy", rc == 0 and r["ok"],
          "(exit %d; %s)" % (rc, r["text"]))


def check_restart():
    ref = make(sed_spec("sedRestartRef", endTime=2, writeInterval=0.5,
                        cloud={"damping": relaxation()}))
    rc0, _ = solve(ref)
    case = os.path.join(ROOT, "sedRestart")
    shutil.rmtree(case, ignore_errors=True)
    os.makedirs(case)
    for d in ("constant", "system"):
        shutil.copytree(os.path.join(ref, d), os.path.join(case, d))
    shutil.copytree(os.path.join(ref, "1"), os.path.join(case, "1"))
    rc1, _ = solve(case)
    n, diff = 0, []
    for t in ("1.5", "2"):
        _, nt, dt = test_restart.same_files(ref, case, t)
        n += nt
        diff += [t + "/" + d for d in dt]
    check("damping.restartBitwise", rc0 == 0 and rc1 == 0 and n > 0
          and not diff, "(exit %d, %d; %d files at 1.5 and 2 s, %d differ%s;"
          " uniform/time compared but for its summed time value)"
          % (rc0, rc1, n, len(diff), (": " + ", ".join(diff[:5]))
             if diff else ""))


def main():
    os.makedirs(ROOT, exist_ok=True)
    for ts, e in (("nonEquilibrium", 0.5), ("equilibrium", 0.5),
                  ("isotropic", 0.9)):
        check_momentum(momentum_case("momentum_" + ts, ts, e))
    check_momentum(momentum_case("momentum_graded", "nonEquilibrium", 0.5,
                                 grading=4))
    check_parallel()
    check_none_identical()
    check_single_parcel()
    check_restart()
    check_stability()
    check_settling_energy()
    testlib.finish()


if __name__ == "__main__":
    main()
