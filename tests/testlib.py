"""Small helpers shared by the case tests in tests/.

Each test script prints one line per check, 'PASS: <name> <detail>' or
'FAIL: <name> <detail>', and exits non-zero when any check failed.
Alltest counts the lines. Cases run in a scratch copy under build/tests/.
"""
import os
import shutil
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "validation"))
from caselib import (set_entries, set_entry, add_entries,  # noqa: E402,F401
                     remove_entries, set_selectors, get_entry, keywords)
SCRATCH = os.path.join(ROOT, "build", "tests")

_failures = []


def check(name, ok, detail=""):
    """Record and print one check."""
    print("%s: %s %s" % ("PASS" if ok else "FAIL", name, detail), flush=True)
    if not ok:
        _failures.append(name)
    return ok


def finish():
    """Exit with the status of the checks so far."""
    sys.exit(1 if _failures else 0)


def copy_case(tutorial, name=None):
    """Fresh copy of tutorials/<tutorial> in the scratch folder."""
    dst = os.path.join(SCRATCH, name or tutorial)
    shutil.rmtree(dst, ignore_errors=True)
    shutil.copytree(os.path.join(ROOT, "tutorials", tutorial), dst,
                    ignore=shutil.ignore_patterns("[0-9]*", "log.*",
                                                  "postProcessing", "VTK",
                                                  "polyMesh", "processor*"))
    return dst


def paper_coupling(case):
    """State the paper's stress coupling in the case's cloudProperties
    (stressInterpolation face, whose default dragVoidFraction is upwind):
    the drag per species and cell, hence the fused pass, for the tests of
    that pass and its kernels; the default coupling (conservative with the
    interpolated drag void fraction) takes the per-parcel drag kernels.
    Appended as text: foamDictionary cannot edit a file with $variable
    entries (the tertiary tutorial's) without expanding it."""
    with open(os.path.join(case, "constant", "cloudProperties"), "a") as f:
        f.write("\nstressInterpolation face;\n")


def run(case, *cmd, log=None, check_rc=True):
    """Run an OpenFOAM application in a case; return (rc, output)."""
    env = dict(os.environ, PWD=os.path.abspath(case))
    p = subprocess.run(list(cmd), cwd=case, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, universal_newlines=True,
                       env=env)
    with open(os.path.join(case, log or "log." + cmd[0]), "w") as f:
        f.write(p.stdout)
    if check_rc and p.returncode != 0:
        raise RuntimeError("%s failed in %s:\n%s" % (cmd[0], case,
                                                   p.stdout[-3000:]))
    return p.returncode, p.stdout


def conserved(case, column=(0.0, 1.0)):
    """Conservation figures of a finished case, read from its files:
    per-species particle numbers unchanged at every written time (exact),
    the largest relative change of the gas mass sum(alphaRho.air V), and
    the parcel positions outside the column."""
    import numpy as np
    import foamio
    times = foamio.times(case)
    vol = foamio.cell_volumes(case)

    def gas(t):
        a = foamio.read_field(os.path.join(case, t, "alphaRho.air"), vol.size)
        return float(np.sum(a*vol))

    p0 = foamio.parcels(case, float(times[0]))
    ids = np.unique(p0["typeId"])
    n0 = {k: np.sort(p0["nParticle"][p0["typeId"] == k]) for k in ids}
    m0 = gas(times[0])
    exact, drift, outside = True, 0.0, 0
    for t in times:
        p = foamio.parcels(case, float(t))
        for k in ids:
            nk = np.sort(p["nParticle"][p["typeId"] == k])
            exact = exact and nk.size == n0[k].size and np.array_equal(nk, n0[k])
        if m0 > 0:
            drift = max(drift, abs(gas(t)/m0 - 1))
        x = p["axialPosition"]
        outside += int(((x < column[0]) | (x > column[1])).sum())
    return {"exact": exact, "drift": drift, "outside": outside,
            "times": len(times), "species": len(ids),
            "particles": float(sum(v.sum() for v in n0.values()))}


def check_conservation(case, name, nSpecies=None):
    """The three conservation checks of a finished case.

    Particles: parcels carry a fixed nParticle, written with 17 digits, so
    the same numbers at every time, per species, is exact conservation.
    Gas: continuity in flux form telescopes over the closed column, so the
    mass changes by round-off only (~1e-16 per step, seen up to 2e-15
    after 60000 steps); 1e-12 still catches any flux through a wall.
    Walls reflect parcels: none may ever be outside the column."""
    c = conserved(case)
    ok = c["exact"] and (nSpecies is None or c["species"] == nSpecies)
    check(name + ".particleNumber", ok,
          "(%g real particles of %d species unchanged at %d times)"
          % (c["particles"], c["species"], c["times"]))
    check(name + ".gasMass", c["drift"] < 1e-12,
          "(max relative change of the gas mass %.2e)" % c["drift"])
    check(name + ".inside", c["outside"] == 0,
          "(%d parcel positions outside the column)" % c["outside"])
    return c
