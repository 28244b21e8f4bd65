"""The solver's own command-line options, on the dispersed slug (problem 7).

- -dry-run: reads the case on its own column mesh, runs one time step,
  exits 0 and writes no time directory;
- -dry-run-write: the same, writing the initial state and that step's time,
  which equal the first step of a normal run byte for byte (but for
  uniform/functionObjects, which names the dry run's postProcessing-dry-run);
- -dry-run on a case with a bad entry stops with the FOAM FATAL IO ERROR
  the normal run gives (the dry run checks the real set-up);
- -postProcess -func singleGraph on the written times gives the profiles
  the run's own singleGraph wrote (numerically equal: the run samples the
  fields in memory, -postProcess reads them back from 17-digit files).
"""
import filecmp
import os
import shutil

import numpy as np

import testlib
from testlib import check
import foamio


def case(name, end=None, write=None):
    c = testlib.copy_case("dispersedSlug", name)
    entries = {k: v for k, v in (("endTime", end), ("writeInterval", write))
               if v is not None}
    if entries:
        testlib.set_entries(os.path.join(c, "system", "controlDict"), entries)
    testlib.run(c, "blockMesh")
    return c


def deltaT(c):
    return testlib.get_entry(os.path.join(c, "system", "controlDict"),
                             "deltaT")


def main():
    # -dry-run: nothing written
    c = case("optDryRun")
    rc, out = testlib.run(c, "mppicDenseFoam", "-dry-run", check_rc=False)
    steps = out.count("\nTime = ")
    written = foamio.times(c)
    check("options.dryRun", rc == 0 and steps == 1 and not written
          and "dry-run" in out,
          "(exit %d, %d time step(s), time directories written: %s)"
          % (rc, steps, written or "none"))

    # -dry-run-write: the initial state and one step, as a normal run
    # writes them
    c = case("optDryRunWrite")
    rc, out = testlib.run(c, "mppicDenseFoam", "-dry-run-write",
                          check_rc=False)
    dt = deltaT(c)
    ref = case("optOneStep", end=dt, write=dt)
    testlib.run(ref, "mppicDenseFoam")
    same, n = True, 0
    for t in foamio.times(ref):
        for root, _, files in os.walk(os.path.join(ref, t)):
            for f in files:
                a = os.path.join(root, f)
                rel = os.path.relpath(a, ref)
                if "functionObjects" in rel:
                    continue   # where the function objects wrote: they
                    # write to postProcessing-dry-run in a dry run
                b = os.path.join(c, rel)
                n += 1
                same = same and os.path.exists(b) and filecmp.cmp(
                    a, b, shallow=False)
    check("options.dryRunWrite",
          rc == 0 and foamio.times(c) == foamio.times(ref) and same and n > 0,
          "(exit %d, times %s, %d files %s those of a one-step run, times %s)"
          % (rc, foamio.times(c), n, "equal to" if same else "DIFFER from",
             foamio.times(ref)))

    # -dry-run checks the real set-up: a bad value stops it
    c = case("optDryRunBad")
    cloud = os.path.join(c, "constant", "cloudProperties")
    testlib.set_entry(cloud, "rho", -1000)
    rc, out = testlib.run(c, "mppicDenseFoam", "-dry-run", check_rc=False)
    i = out.find("FOAM FATAL IO ERROR")
    msg = " ".join(out[i:i + 800].split()) if i >= 0 else ""
    check("options.dryRunBadInput",
          rc != 0 and i >= 0 and "cloudProperties" in msg
          and "rho" in msg and "-1000" in msg,
          "(rho -1000: exit %d, %s)" % (rc, msg[:200] or "no FOAM FATAL"))

    # -postProcess: the run's own singleGraph profiles from the written
    # times
    c = case("optPostProcess", end=0.1, write=0.05)
    testlib.run(c, "mppicDenseFoam")
    run_pp = os.path.join(c, "postProcessing.run")
    shutil.move(os.path.join(c, "postProcessing"), run_pp)
    rc, out = testlib.run(c, "mppicDenseFoam", "-postProcess", "-func",
                          "singleGraph", check_rc=False)
    worst, compared = 0.0, 0
    for t in sorted(os.listdir(os.path.join(run_pp, "singleGraph"))):
        d = os.path.join(run_pp, "singleGraph", t)
        for f in os.listdir(d):
            a = np.loadtxt(os.path.join(d, f))
            p = os.path.join(c, "postProcessing", "singleGraph", t, f)
            if not os.path.exists(p):
                worst = np.inf
                continue
            b = np.loadtxt(p)
            worst = max(worst, np.abs(a - b).max()/max(np.abs(a).max(), 1e-300)
                        if a.shape == b.shape else np.inf)
            compared += 1
    check("options.postProcess", rc == 0 and compared >= 4 and worst < 1e-14,
          "(exit %d, %d profiles compared with the run's, largest relative "
          "difference %.1e)" % (rc, compared, worst))

    rc, out = testlib.run(c, "mppicDenseFoam", "-help", check_rc=False)
    check("options.help", rc == 0 and all(
        "-" + o in out for o in ("dry-run", "dry-run-write", "postProcess",
                                 "parallel")),
          "(-help lists -dry-run, -dry-run-write, -postProcess, -parallel)")
    testlib.finish()


if __name__ == "__main__":
    main()
