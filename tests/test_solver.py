"""Whole-solver checks of mppicDenseFoam on the paper's problems 7 and 8.

- dispersed slug (problem 7): fall velocity within 0.5% of the drift-flux
  value 0.09966 m/s, step profile kept;
- granular sedimentation (problem 8) to 60 s: bed at rest, every parcel
  inside, theta < alphaPacked, wall volume fraction of the static bed;
- conservation, read from the written files: real particles exactly, gas
  mass to round-off;
- restart: 0 -> 4 s in one run equals 0 -> 2 s then 2 -> 4 s, bitwise;
- the slug's log: every step's lines (the log is flushed once a second,
  at writes and at the end: none may be lost), its numbers as printf's %g
  writes them, the timing summary.
"""
import filecmp
import os
import re

import numpy as np

import testlib
from testlib import check
import foamio
import driftflux
import dispersedSlug


conservation = testlib.check_conservation


def test_slug():
    case = testlib.copy_case("dispersedSlug")
    testlib.run(case, "blockMesh")
    testlib.run(case, "mppicDenseFoam")
    # The theta-weighted centroid from 2 to 4 s (validation/dispersedSlug.py)
    v = dispersedSlug.fall_velocity(case)
    ref = driftflux.slug_fall_speed()
    err = v/ref - 1
    # 0.5%: the tolerance and the paper's own error (0.0991 vs 0.1)
    check("slug.velocity", abs(err) < 5e-3,
          "(%.5f m/s vs drift flux %.5f, error %+.3f%%)" % (v, ref, 100*err))

    # Step shape kept: the slug translates 5 cells in 2 s; the profile at
    # 4 s equals the one at 2 s moved down by 2 v (linear interpolation)
    x, a2 = foamio.profile(case, 2)
    _, a4 = foamio.profile(case, 4)
    shifted = np.interp(x - 2*v, x, a4, left=0, right=0)
    diff = np.abs(shifted - a2).sum()/a2.sum()
    # one cell of smearing would give a relative L1 change of order
    # dx/slug length = 0.04/0.5 = 8%; a kept step stays well below it
    check("slug.shapeKept", diff < 0.02,
          "(relative L1 change of the profile 2 s -> 4 s: %.4f)" % diff)
    conservation(case, "slug")

    # Post-processing reads the results unchanged: foamToVTK converts the
    # fields and the parcels, singleGraph samples every cell
    testlib.run(case, "foamToVTK", "-time", "4")
    vtp = os.path.join(case, "VTK", "lagrangian", "particles")
    files = os.listdir(vtp) if os.path.isdir(vtp) else []
    ok = False
    for f in files:
        if f.endswith(".vtp"):
            with open(os.path.join(vtp, f), "rb") as fh:
                text = fh.read()
            ok = b"nParticle" in text and b"NumberOfPoints='200'" in text
    check("slug.foamToVTK", ok, "(VTK parcels with nParticle: %s)" % files)
    testlib.run(case, "postProcess", "-func", "singleGraph", "-time", "4")
    xy = os.path.join(case, "postProcessing", "singleGraph", "4",
                      "line_alpha.particles_p_rho.air.xy")
    n = sum(1 for _ in open(xy)) if os.path.exists(xy) else 0
    check("slug.singleGraph", n == 25, "(%d sampled cells of 25)" % n)
    return case


def test_granular():
    case = testlib.copy_case("granularSedimentation")
    testlib.run(case, "blockMesh")
    testlib.run(case, "mppicDenseFoam")
    p = foamio.parcels(case, 60)
    vmax = np.abs(p["U"][:, 1]).max()
    check("granular.atRest60s", vmax < 1e-4,
          "(max parcel speed at 60 s %.2e m/s)" % vmax)
    inside = all(
        ((q := foamio.parcels(case, float(t))["axialPosition"]) >= 0).all()
        and (q <= 1).all() for t in foamio.times(case))
    check("granular.inside", inside, "(every parcel in [0, 1] m at every time)")
    tmax = max(foamio.profile(case, float(t))[1].max()
               for t in foamio.times(case))
    check("granular.belowPacking", tmax < 0.7,
          "(max theta over all times %.4f < 0.7)" % tmax)
    x, a = foamio.profile(case, 60)
    ref = driftflux.static_bed_wall_theta()
    # the static bed balances weight and stress: 0.6961 at the wall; the
    # wall cell averages over dx = 0.02 m of a steep profile: 0.5% margin
    check("granular.bedWallTheta", abs(a[0]/ref - 1) < 5e-3,
          "(wall cell theta %.4f vs static bed %.4f)" % (a[0], ref))
    conservation(case, "granular")

    # Early fronts against the drift-flux solution [53]-[54]: the top edge
    # A (theta0/2 level) within one cell; the lower profile (rarefaction
    # fan) by its 0.75 and 0.1 theta0 levels within the one-cell smearing of
    # the first-order [33] and the S weights (doc/scheme.md 8.5)
    import granularSedimentation as gs
    dx = 1.0/50
    for t in (2, 5):
        x, a = foamio.profile(case, t)
        xa = foamio.level_from_top(x, a, 0.1)
        ref = driftflux.sedimentation_fronts(t).x_a
        check("granular.A%ds" % t, abs(xa - ref) < dx,
              "(%.4f m vs drift flux %.4f m)" % (xa, ref))
    x, a = foamio.profile(case, 2)
    xa = foamio.level_from_top(x, a, 0.1)
    for frac in (0.75, 0.1):
        got = gs.fan_level(x, a, frac*0.2, xa - 0.05)
        ref = gs.analytic_level(2, frac*0.2)
        check("granular.lowerProfile%.2f" % frac, abs(got - ref) < dx,
              "(theta %.3f level at 2 s: %.4f m vs [54] %.4f m)"
              % (frac*0.2, got, ref))


def test_restart(full):
    case = testlib.copy_case("dispersedSlug", "dispersedSlugRestart")
    ctrl = os.path.join(case, "system", "controlDict")
    testlib.run(case, "blockMesh")
    testlib.set_entries(ctrl, {"endTime": 2})
    testlib.run(case, "mppicDenseFoam", log="log.part1")
    testlib.set_entries(ctrl, {"endTime": 4})
    testlib.run(case, "mppicDenseFoam", log="log.part2")
    same = []
    for rel in ("alpha.particles", "alphaRho.air", "alphaRhoUf.air", "p",
                "lagrangian/particles/axialPosition",
                "lagrangian/particles/U"):
        same.append(filecmp.cmp(os.path.join(full, "4", rel),
                                os.path.join(case, "4", rel), shallow=False))
    check("restart.bitwise", all(same),
          "(fields and parcels at 4 s of 0-2-4 s equal those of 0-4 s: %s)"
          % same)


def test_log(case, steps=2000):
    with open(os.path.join(case, "log.mppicDenseFoam")) as f:
        text = f.read()
    heads = ("Time = ", "Courant Number parcels max: ", "alpha.particles min: ",
             "blockThomas:  Solving for", "ExecutionTime = ")
    counts = [len(re.findall("(?m)^" + re.escape(h), text)) for h in heads]
    check("log.everyStep", counts == [steps]*len(heads),
          "(%s lines of %d steps)" % (counts, steps))
    cpu = [float(c) for c in re.findall(r"(?m)^ExecutionTime = (\S+) s", text)]
    check("log.executionTime", len(cpu) == steps and
          all(b >= a for a, b in zip(cpu, cpu[1:])),
          "(CPU times never decrease: %s .. %s s)" % (cpu[:1], cpu[-1:]))
    numbers = re.findall(
        r"(?m)(?:^Courant Number parcels max: | gas max: | acoustic max: |"
        r"^alpha\.particles min: | max: |Final residual = )([-+0-9.e]+)", text)
    bad = [s for s in numbers if "%g" % float(s) != s]
    check("log.numbers", len(numbers) == 6*steps and not bad,
          "(%d numbers, %d not as printf's %%g writes them%s)"
          % (len(numbers), len(bad), ": %s" % bad[:3] if bad else ""))
    summary = re.search(r"Time loop (\S+) us per step", text)
    check("log.summary", summary is not None and float(summary.group(1)) > 0
          and text.rstrip().endswith("End"),
          "(time loop %s us per step; log ends with End)"
          % (summary.group(1) if summary else "-"))


if __name__ == "__main__":
    full = test_slug()
    test_log(full)
    test_restart(full)
    test_granular()
    testlib.finish()
