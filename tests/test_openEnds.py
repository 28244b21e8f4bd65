"""Open column ends (issue 13; doc/scheme.md section 4.5): a gas inlet at
the distributor and an outlet at a given pressure.

- (an inlet of superficial velocity 0 against the closed column, bit for
  bit: tests/test_stability.py, run inlet0 of the stability matrix);
- the gas mass balance stored = initial + in - out holds to round-off at
  every written time, recomputed from alphaRho.air and the cell volumes;
- the fluidizationCurve tutorial (U = 2 U_mf) reaches the steady profile
  of validation/fluidization.py: pressure drop p_in - p_out - gas head
  against the ODE's W - tau(0) within 0.5%, theta in the uniform zone
  within 1%, the surface within 1 mm;
- a restart from a written time continues bitwise (every file of the
  last time, the mass balance included);
- 2 processors (a manual decomposition through the bed: parcels on both)
  against serial within 1e-10 (theta, p, a);
- parcels blown out through an outlet whose particles leave: inside +
  left = initial, parcels exactly, particles and mass to round-off;
- bad input stops with a FOAM FATAL IO ERROR naming gasProperties, the
  keyword or patch and the value.
"""
import filecmp
import os
import re
import shutil

import numpy as np

import testlib
from testlib import check

import foamio  # noqa: E402 (validation/, on the path through testlib)
import fluidizationCurve as fc  # noqa: E402

GP = "constant/gasProperties"


def edit(case, rel, old, new):
    path = os.path.join(case, rel)
    with open(path) as f:
        text = f.read()
    if old not in text:
        raise KeyError("%r not in %s" % (old, path))
    with open(path, "w") as f:
        f.write(text.replace(old, new, 1))


def set_ends(case, body):
    """Replace the tutorial's columnEnds by body."""
    path = os.path.join(case, GP)
    with open(path) as f:
        text = f.read()
    i = text.index("columnEnds")
    j = text.index("\n}", i) + 2
    with open(path, "w") as f:
        f.write(text[:i] + body + text[j:])


def fluid_case(name, U=8.5e-4, endTime=None, writeInterval=None, parcels=None):
    case = testlib.copy_case("fluidizationCurve", name)
    testlib.set_entries(os.path.join(case, GP),
                        {"columnEnds/bottom/superficialVelocity":
                         "constant %.17g" % U})
    cd = os.path.join(case, "system", "controlDict")
    if endTime is not None:
        testlib.set_entries(cd, {"endTime": endTime})
    if writeInterval is not None:
        testlib.set_entries(cd, {"writeInterval": writeInterval})
    if parcels is not None:
        testlib.set_entries(os.path.join(case, "constant", "cloudProperties"),
                            {"injection/bed/nParcels": parcels})
    testlib.run(case, "blockMesh")
    return case


def values(case, t, names=("alpha.particles", "alphaRho.air", "p")):
    n = foamio.cell_volumes(case).size
    td = os.path.join(case, foamio.time_dir(case, t))
    return {k: foamio.read_field(os.path.join(td, k), n) for k in names}


def balance(case, t):
    return foamio.uniform_entries(case, t, "gasMassBalance")


def mass_balance(case):
    vol = foamio.cell_volumes(case)
    worst, worst_file = 0.0, 0.0
    for t in foamio.times(case):
        b = balance(case, float(t))
        stored = float(np.sum(values(case, float(t), ("alphaRho.air",))["alphaRho.air"]*vol))
        scale = max(b["initial"], b["in"])
        worst = max(worst, abs(stored - (b["initial"] + b["in"] - b["out"]))/scale)
        worst_file = max(worst_file, abs(b["defect"]))
    check("massBalance.recomputed", worst < 1e-12,
          "(max |stored - (initial + in - out)| / max(initial, in) = %.2e over"
          " %d times, stored from alphaRho.air; the file's defect %.2e; in %.4g kg)"
          % (worst, len(foamio.times(case)), worst_file, b["in"]))
    check("massBalance.throughflow", b["in"] > 0.05 and b["out"] > 0.05,
          "(in %.4g kg, out %.4g kg: gas flows through the column)" % (b["in"], b["out"]))


def steady_bed(case):
    U = 8.5e-4
    m, b = fc.measure(case), fc.reference(U)
    c = fc.compare(m, b)
    check("steadyBed.mixtureBalance", abs(m["balance_err"]) < 5e-3,
          "(dp %.3f Pa against W - tau(distributor) = %.3f Pa with the solver's"
          " stress: %+.4f%%, tolerance 0.5%%)"
          % (m["dp"], b.W - m["tau_in"], 100*m["balance_err"]))
    check("steadyBed.pressureDrop", abs(c["dp_err"]) < 5e-3,
          "(dp = p_in - p_out - gas head %.3f Pa, ODE W - tau(0) - dphi %.3f Pa"
          " (W %.1f, tau(0) %.2f): %+.3f%%, tolerance 0.5%%)"
          % (m["dp"], b.dp_bed, b.W, b.tau0, 100*c["dp_err"]))
    check("steadyBed.uniformZone",
          c["zone_err"] is not None and c["zone_cells"] >= 3 and c["zone_err"] < 1e-2,
          "(max |theta/theta_u - 1| = %s over %d cells of the uniform zone,"
          " theta_u %.5f, tolerance 1%%)" % (c["zone_err"], c["zone_cells"], b.theta_uniform))
    check("steadyBed.surface", abs(c["surface_err"]) < 1e-3,
          "(theta0/2 level %.5f m, of the hat-averaged ODE %.5f m: %+.2f mm,"
          " tolerance 1 mm; exact ODE %.5f m)"
          % (m["surface"], c["surface_ref"], 1e3*c["surface_err"], c["surface_ode"]))


def time_dict(path):
    """Entries of a uniform/time file as strings."""
    with open(path) as f:
        body = f.read().split("}", 1)[1]
    return dict(re.findall(r"(?m)^(\w+)\s+([^;]*);", body))


def restart(full):
    r = testlib.copy_case("fluidizationCurve", "openEnds_restart")
    shutil.rmtree(r)
    shutil.copytree(full, r, ignore=shutil.ignore_patterns("log.*", "postProcessing"))
    ts = foamio.times(r)
    shutil.rmtree(os.path.join(r, ts[-1]))
    shutil.rmtree(os.path.join(r, ts[-2]))
    testlib.run(r, "mppicDenseFoam", log="log.restart")
    cmp = filecmp.dircmp(os.path.join(full, ts[-1]), os.path.join(r, ts[-1]))
    diff, n, shift = [], 0, []

    def walk(d, rel=""):
        nonlocal n
        for f in d.common_files:
            n += 1
            a, b = os.path.join(d.left, f), os.path.join(d.right, f)
            if os.path.join(rel, f) == "uniform/time":
                # OpenFOAM restarts from the directory name's value: the
                # summed time differs by ~1e-13 s (tests/test_restart.py);
                # the index, deltaT and name must agree
                ta, tb = time_dict(a), time_dict(b)
                shift.append(abs(float(ta.pop("value")) - float(tb.pop("value"))))
                if ta != tb or shift[-1] > 1e-9:
                    diff.append("uniform/time")
            elif not filecmp.cmp(a, b, shallow=False):
                diff.append(os.path.join(rel, f))
        diff.extend(os.path.join(rel, f) for f in d.left_only + d.right_only)
        for s, sub in d.subdirs.items():
            walk(sub, os.path.join(rel, s))
    walk(cmp)
    check("restart.bitwise", not diff and n > 10,
          "(restart from %s: %d files of time %s identical, the balance and"
          " parcels included; uniform/time's summed value within %.1e s%s)"
          % (ts[-3], n, ts[-1], max(shift + [0]),
             "; differ: %s" % diff if diff else ""))


def parallel():
    s = fluid_case("openEnds_serial", endTime=20, writeInterval=10)
    testlib.run(s, "mppicDenseFoam")
    p = fluid_case("openEnds_parallel", endTime=20, writeInterval=10)
    # manual decomposition across the bed: the cells below 0.08 m (the
    # distributor and half the bed) on processor 1, the rest (the bed's
    # upper half and the outlet) on processor 0
    with open(os.path.join(p, "system", "blockMeshDict")) as f:
        n = int(re.search(r"(?m)^nCells\s+(\d+);", f.read()).group(1))
    xc = (np.arange(n) + 0.5)/n     # blockMesh numbers the cells along y
    with open(os.path.join(p, "constant", "cellDecomposition"), "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class labelList;"
                " object cellDecomposition; }\n%d\n(\n%s\n)\n" % (
                    xc.size, "\n".join("1" if x < 0.08 else "0" for x in xc)))
    with open(os.path.join(p, "system", "decomposeParDict"), "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class dictionary;"
                " object decomposeParDict; }\nnumberOfSubdomains 2;\n"
                "method manual;\ncoeffs { dataFile \"cellDecomposition\"; }\n")
    testlib.run(p, "decomposePar", "-force")
    testlib.run(p, "mpirun", "--oversubscribe", "-np", "2", "mppicDenseFoam",
                "-parallel", log="log.parallel")
    counts = [foamio.parcels(os.path.join(p, "processor%d" % i), 20.0)
              .get("axialPosition", np.zeros(0)).size for i in (0, 1)]
    check("parallel.split", min(counts) > 0,
          "(parcels on processors 0 and 1 at 20 s: %d and %d)" % tuple(counts))
    testlib.run(p, "reconstructPar")
    worst = 0.0
    for t in ("10", "20"):
        a, b = values(s, float(t)), values(p, float(t))
        for k in a:
            worst = max(worst, float(np.max(np.abs(a[k] - b[k])/np.maximum(np.abs(a[k]), 1))))
    bs, bp = balance(s, 20.0), balance(p, 20.0)
    check("parallel.serial", worst < 1e-10,
          "(2 processors vs serial at 10 and 20 s: max difference %.2e in theta,"
          " a, p (relative where > 1), tolerance 1e-10)" % worst)
    check("parallel.massBalance", abs(bp["defect"]) < 1e-12
          and abs(bp["in"]/bs["in"] - 1) < 1e-10,
          "(defect %.2e, gas in %.12g vs serial %.12g)" % (bp["defect"], bp["in"], bs["in"]))


def leaving():
    # a suspension (theta 0.05 over the top half) under U = 2 v_t: carried
    # out through the top
    case = fluid_case("openEnds_leave", endTime=6, writeInterval=1, parcels=500)
    set_ends(case, "columnEnds\n{\n    bottom { type inlet; superficialVelocity"
             " constant 0.2; }\n    top { type outlet; p constant 1e5;"
             " particles leave; }\n}\n")
    testlib.set_entries(os.path.join(case, "constant", "cloudProperties"),
                        {"injection/bed/start": 0.5, "injection/bed/end": 1.0,
                         "injection/bed/alpha": 0.05})
    testlib.run(case, "mppicDenseFoam")
    p0 = foamio.parcels(case, 0.0)
    n0, N0 = p0["axialPosition"].size, float(p0["nParticle"].sum())
    ok, worst, left_seen = True, 0.0, 0
    for t in foamio.times(case)[1:]:
        pt = foamio.parcels(case, float(t))
        d = foamio.uniform_entries(case, float(t), "particlesLeft")
        inside = pt.get("axialPosition", np.zeros(0)).size
        ok = ok and inside + d["parcels"] == n0
        Nin = float(pt["nParticle"].sum()) if inside else 0.0
        worst = max(worst, abs(Nin + d["particles"] - N0)/N0)
        left_seen = int(d["parcels"])
    check("leave.parcelNumber", ok and left_seen > 0,
          "(inside + left = %d parcels at every written time; %d left by %s s)"
          % (n0, left_seen, foamio.times(case)[-1]))
    check("leave.particleNumber", worst < 1e-12,
          "(|inside + left - initial| / initial particles = %.2e)" % worst)


def bad_inputs():
    base = testlib.copy_case("fluidizationCurve", "openEnds_bad")
    testlib.run(base, "blockMesh")
    cases = [
        ("unknownPatch", "columnEnds { bottm { type inlet; superficialVelocity constant 1e-3; } }",
         ["bottm", "no such patch", "bottom"]),
        ("notAnEnd", "columnEnds { sides { type outlet; p constant 1e5; } }",
         ["sides", "not one end"]),
        ("twoInlets", "columnEnds { bottom { type inlet; massFlux constant 1e-3; }"
         " top { type inlet; massFlux constant -1e-3; } }", ["both", "inlets"]),
        ("negativePressure", "columnEnds { top { type outlet; p constant -5; } }",
         ["'p'", "-5", "> 0"]),
        ("unknownType", "columnEnds { top { type exit; p constant 1e5; } }",
         ["exit", "outlet", "inlet", "wall"]),
        ("misspelt", "columnEnds { top { type outlet; p constant 1e5; particle leave; } }",
         ["particle", "particles"]),
        ("badParticles", "columnEnds { top { type outlet; p constant 1e5; particles vanish; } }",
         ["vanish", "reflect or leave"]),
        ("noPressure", "columnEnds { top { type outlet; } }", ["'p'"]),
        ("bothFluxes", "columnEnds { bottom { type inlet; massFlux constant 1e-3;"
         " superficialVelocity constant 1e-3; } }", ["massFlux", "superficialVelocity", "both"]),
    ]
    for name, body, words in cases:
        c = os.path.join(os.path.dirname(base), "openEnds_bad_" + name)
        shutil.rmtree(c, ignore_errors=True)
        shutil.copytree(base, c)
        set_ends(c, body + "\n")
        rc, out = testlib.run(c, "mppicDenseFoam", check_rc=False)
        i = out.find("FOAM FATAL IO ERROR")
        msg = out[i:i + 1500] if i >= 0 else ""
        missing = [w for w in words if w not in msg]
        named = "gasProperties" in msg and "columnEnds" in msg
        check("badInput." + name, rc != 0 and i >= 0 and named and not missing
              and not foamio.times(c)[1:],
              "(rc %d, FOAM FATAL IO ERROR %s, names gasProperties/columnEnds %s,"
              " missing words %s)" % (rc, i >= 0, named, missing))
    # the closed column's single 'walls' patch holds both ends
    c = testlib.copy_case("granularSedimentation", "openEnds_bad_bothEnds")
    edit(c, GP, "mu              2e-2;",
         "mu              2e-2;\ncolumnEnds { walls { type outlet; p constant 1e5; } }")
    testlib.run(c, "blockMesh")
    rc, out = testlib.run(c, "mppicDenseFoam", check_rc=False)
    check("badInput.patchAtBothEnds", rc != 0 and "not one end" in out and "walls" in out,
          "(rc %d: a patch holding both ends is not one end of the column)" % rc)


def main():
    leaving()
    full = fluid_case("openEnds_fluidized")
    testlib.run(full, "mppicDenseFoam")
    mass_balance(full)
    steady_bed(full)
    restart(full)
    parallel()
    bad_inputs()
    testlib.finish()


if __name__ == "__main__":
    main()
