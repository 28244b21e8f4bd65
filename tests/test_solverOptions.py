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
  fields in memory, -postProcess reads them back from 17-digit files);
- the output fields formed at write times only (singleGraph executes at
  write times, or -noFunctionObjects) are written byte for byte as with a
  function object that reads them every step (probes: the fields formed
  after every step), and the probe's last value is the written p there.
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


def written_files(c):
    """Relative paths of the files of the written times, but for
    uniform/functionObjects (where the function objects keep their state)."""
    files = []
    for t in foamio.times(c):
        for root, _, names in os.walk(os.path.join(c, t)):
            files += [os.path.relpath(os.path.join(root, f), c) for f in names
                      if "functionObjects" not in root]
    return sorted(files)


def fields_at_write_times():
    lazy = case("optFieldsLazy", end=0.1, write=0.05)
    _, out = testlib.run(lazy, "mppicDenseFoam")
    bare = case("optFieldsBare", end=0.1, write=0.05)
    testlib.run(bare, "mppicDenseFoam", "-noFunctionObjects")
    eager = case("optFieldsEager", end=0.1, write=0.05)
    with open(os.path.join(eager, "system", "controlDict"), "a") as f:
        f.write("\nfunctions\n{\n    pMid\n    {\n        type probes;"
                "\n        libs (\"libsampling.so\");\n        fields (p);"
                "\n        probeLocations ((0.5 0.51 0.5));\n    }\n}\n")
    testlib.run(eager, "mppicDenseFoam")
    files = written_files(eager)
    differ = [f for f in files for c in (lazy, bare)
              if not os.path.exists(os.path.join(c, f))
              or not filecmp.cmp(os.path.join(eager, f), os.path.join(c, f),
                                 shallow=False)]
    steps = out.count("\nTime = ")
    check("options.fieldsAtWriteTimes",
          len(files) > 10 and written_files(lazy) == files
          and written_files(bare) == files and not differ,
          "(%d files of %s written alike with fields formed at write times"
          " only and with probes reading them each step; %d differ: %s)"
          % (len(files), foamio.times(eager), len(differ), differ[:3]))

    # the probe read fields formed every step: a new value each step (p
    # changes every step there; fields of the last write time would
    # repeat), and at the last step the p written then at its cell
    dat = os.path.join(eager, "postProcessing", "pMid", "0", "p")
    rows = np.loadtxt(dat, comments="#", ndmin=2) if os.path.exists(dat) \
        else np.zeros((0, 2))
    t = foamio.times(eager)[-1]
    p = foamio.read_field(os.path.join(eager, t, "p"))
    cell = int(np.argmin(np.abs(foamio.cell_centres(eager) - 0.51)))
    changed = int(np.count_nonzero(np.diff(rows[:, 1])))
    ok = (len(rows) == steps and changed == steps - 1
          and abs(rows[-1, 1] - p[cell]) <= 1e-12*abs(p[cell]))
    check("options.probesEachStep", ok,
          "(%d probe rows for %d steps, %d changed from the step before; "
          "last %s, written p %s)" % (len(rows), steps, changed,
                                      rows[-1, 1] if len(rows) else None,
                                      p[cell]))


def main():
    fields_at_write_times()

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
