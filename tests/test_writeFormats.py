"""Write formats and parallel starts of mppicDenseFoam (granular
sedimentation, problem 8: 50 cells, 500 parcels falling from 0.5-1 m).

Write formats: the parcel files of lagrangian/particles follow the case's
writeFormat and writeCompression, as the fields do.
- binary at writePrecision 6, uncompressed and compressed: the parcel files
  are binary (gzipped), foamToVTK reads them, and a restart from every
  written time of a 2 s run writes at every later time files
  byte-identical to the uninterrupted run's (doubles are written as their
  bytes, so the precision does not matter);
- ascii at writePrecision 17 restarts exactly too (tests/test_restart.py
  restarts from every time); at writePrecision 6 the ascii parcel files
  hold 6 digits and a restart is not exact, which the check below shows
  (it is why the tutorials write 17 digits).

Parallel starts with a processor that holds no parcels:
- from decomposePar's output at time 0, where the upper half's processor
  holds all parcels and decomposePar writes no lagrangian folder for the
  other: the run, reconstructed, matches the serial run (tolerances of
  tests/test_parallel.py: volume fractions 1e-10, positions 1e-8 m,
  particle numbers exact);
- from the solver's own written times (a manual decomposition that keeps
  one processor's cells below 0.38 m, empty until the slab arrives): a
  restart from such a time continues the uninterrupted run bitwise; and
  after reconstructPar, a decomposePar of that time (again no lagrangian
  folder for the empty processor) restarts and matches as well;
- parallel restarts in binary at writePrecision 6 are bitwise;
- a processor folder with parcel files but no axialPosition stops with
  FOAM FATAL IO ERROR naming the file.
"""
import filecmp
import os
import re
import shutil

import numpy as np

import testlib
from testlib import check
import foamio
from test_parallel import MPIRUN, compare, header

END, WRITE = 2, 0.5


def setup(name, fmt="ascii", precision=17, compression="off", cut=None):
    """Granular sedimentation, meshed, 0-END s writing every WRITE s, no
    function objects; cut: processor 1 holds the cells below cut."""
    case = testlib.copy_case("granularSedimentation", name)
    ctrl = os.path.join(case, "system", "controlDict")
    testlib.remove_entries(ctrl, "functions")
    testlib.set_entries(ctrl, {
        "endTime": END, "writeInterval": WRITE, "writeControl": "runTime",
        "writeFormat": fmt, "writePrecision": precision,
        "writeCompression": compression})
    testlib.run(case, "blockMesh")
    if cut is not None:
        xc = (np.arange(50) + 0.5)/50   # blockMesh numbers cells along y
        with open(os.path.join(case, "constant", "cellDecomposition"),
                  "w") as f:
            f.write(header("labelList", "cellDecomposition"))
            f.write("50\n(\n%s\n)\n" % "\n".join(
                "1" if x < cut else "0" for x in xc))
        with open(os.path.join(case, "system", "decomposeParDict"), "w") as f:
            f.write(header("dictionary", "decomposeParDict")
                    + 'numberOfSubdomains 2;\nmethod manual;\n'
                    'coeffs { dataFile "cellDecomposition"; }\n')
    return case


def clone(src, name, upto, processors=False):
    """Copy of case src with its times up to upto (of the processor folders
    when processors)."""
    dst = os.path.join(testlib.SCRATCH, name)
    shutil.rmtree(dst, ignore_errors=True)
    shutil.copytree(src, dst, ignore=shutil.ignore_patterns(
        "[0-9]*", "processor*", "log.*"))
    pairs = [(src, dst)]
    if processors:
        pairs = [(os.path.join(src, p), os.path.join(dst, p))
                 for p in sorted(os.listdir(src)) if p.startswith("processor")]
        for _, d in pairs:
            os.makedirs(d)
            shutil.copytree(os.path.join(_, "constant"),
                            os.path.join(d, "constant"))
    for s, d in pairs:
        for t in foamio.times(s):
            if float(t) <= upto + 1e-12:
                shutil.copytree(os.path.join(s, t), os.path.join(d, t))
    return dst


def differing(ref, case, t):
    """Files of time t (fields, parcels) that differ from ref's; uniform/
    time is left out (a restart counts time from the directory's name, so
    its value differs by round-off, see tests/test_restart.py)."""
    base = os.path.join(ref, t)
    diff, n = [], 0
    for root, _, files in os.walk(base):
        for f in files:
            rel = os.path.relpath(os.path.join(root, f), base)
            if rel == os.path.join("uniform", "time"):
                continue
            n += 1
            other = os.path.join(case, t, rel)
            if not (os.path.exists(other) and filecmp.cmp(
                    os.path.join(root, f), other, shallow=False)):
                diff.append(rel)
    return diff if n else ["nothing written at " + t]


def restarts_exactly(name, ref, what, processors=False):
    """Restart from every written time but the last of ref: the later times
    byte-identical to ref's."""
    ts = foamio.times(os.path.join(ref, "processor0") if processors else ref)
    bad = []
    for t in ts[:-1]:
        case = clone(ref, name + "From", float(t), processors)
        if processors:
            testlib.run(case, *MPIRUN, "mppicDenseFoam", "-parallel",
                        log="log.restart")
        else:
            testlib.run(case, "mppicDenseFoam", log="log.restart")
        for s in ts:
            if float(s) > float(t):
                pairs = ([(os.path.join(ref, "processor%d" % i),
                           os.path.join(case, "processor%d" % i))
                          for i in range(2)] if processors else [(ref, case)])
                for a, b in pairs:
                    d = differing(a, b, s)
                    if d:
                        bad.append("%s -> %s: %s" % (t, s, ", ".join(d[:3])))
    return check(name, not bad,
                 "(%s: restarts from %s equal the uninterrupted run at every "
                 "later time%s)" % (what, ", ".join(ts[:-1]),
                                    "" if not bad else "; DIFFER: "
                                    + "; ".join(bad[:3])))


def vtk_points(case, t):
    """Number of points foamToVTK writes for the parcels of time t."""
    testlib.run(case, "foamToVTK", "-time", str(t), log="log.foamToVTK")
    d = os.path.join(case, "VTK", "lagrangian", "particles")
    vtp = [f for f in os.listdir(d) if f.endswith(".vtp")]
    with open(os.path.join(d, vtp[0]), "rb") as f:
        m = re.search(rb"NumberOfPoints='(\d+)'", f.read(4000))
    return int(m.group(1)) if m else -1


# ---------------------------------------------------------------------------
def test_binary():
    # OpenFOAM compresses no binary files (it turns writeCompression off
    # for them, with a warning): compression is tested in ascii, 17 digits
    for fmt, precision, compression in (("binary", 6, "off"),
                                        ("ascii", 17, "on")):
        tag = fmt + ("Compressed" if compression == "on" else "")
        ref = setup("fmt_" + tag, fmt, precision, compression)
        testlib.run(ref, "mppicDenseFoam")
        suffix = ".gz" if compression == "on" else ""
        lag = os.path.join(ref, "1", "lagrangian", "particles")
        fmts = {f: foamio.header(os.path.join(lag, f + suffix))["format"]
                if os.path.exists(os.path.join(lag, f + suffix)) else None
                for f in ("positions", "axialPosition", "U", "d",
                          "nParticle", "typeId")}
        check("writeFormat." + tag + ".parcelFiles",
              all(v == fmt for v in fmts.values()),
              "(format of the parcel files%s at 1 s: %s)"
              % (" (.gz)" if suffix else "", fmts))
        n = vtk_points(ref, 1)
        check("writeFormat." + tag + ".foamToVTK", n == 500,
              "(foamToVTK reads %d of 500 parcels from the %s files)"
              % (n, tag))
        restarts_exactly("writeFormat." + tag + ".restart", ref,
                         "writeFormat %s, writePrecision %d, "
                         "writeCompression %s" % (fmt, precision, compression))


def test_ascii6():
    # ascii with 6 digits: the restart reads rounded positions; the check is
    # that it differs (the reason the tutorials write 17 digits), so that
    # the exact binary restarts above are not an artefact of the test
    ref = setup("fmt_ascii6", "ascii", 6)
    testlib.run(ref, "mppicDenseFoam")
    case = clone(ref, "fmt_ascii6From", 1.0)
    testlib.run(case, "mppicDenseFoam", log="log.restart")
    d = differing(ref, case, "2")
    check("writeFormat.ascii6.restartNotExact",
          "lagrangian/particles/axialPosition" in d,
          "(ascii at 6 digits: the restart from 1 s differs at 2 s in %s)"
          % (", ".join(d) or "nothing"))


def test_empty_processor_decomposePar():
    serial = setup("emptyProc_serial")
    testlib.run(serial, "mppicDenseFoam")
    # only time 0, as the solver writes it, decomposed: the lower half's
    # processor holds no parcels and decomposePar writes no lagrangian
    # folder for it
    par = clone(serial, "emptyProc_parallel", 0.0)
    testlib.run(par, "decomposePar")
    lag = [os.path.isdir(os.path.join(par, "processor%d" % i, "0",
                                      "lagrangian", "particles"))
           for i in range(2)]
    check("emptyProcessor.decomposePar.noFolder", lag.count(False) == 1,
          "(lagrangian/particles at 0 in processor0, processor1: %s)" % lag)
    rc, out = testlib.run(par, *MPIRUN, "mppicDenseFoam", "-parallel",
                          log="log.parallel", check_rc=False)
    check("emptyProcessor.decomposePar.runs", rc == 0,
          "(mpirun -np 2 from decomposePar's time 0: exit %d%s)"
          % (rc, "" if rc == 0 else ", " + " ".join(
              out[out.find("FOAM FATAL"):].split())[:200]))
    if rc == 0:
        testlib.run(par, "reconstructPar")
        compare("emptyProcessor.decomposePar", serial, par, [1, 2])


def test_empty_processor_restart():
    # processor 1: the cells below 0.38 m, empty until the slab's front
    # arrives there
    ref = setup("emptyOwn_ref", cut=0.38)
    testlib.run(ref, "decomposePar")
    testlib.run(ref, *MPIRUN, "mppicDenseFoam", "-parallel", log="log.parallel")
    counts = {}
    for t in foamio.times(os.path.join(ref, "processor1")):
        counts[t] = foamio.read_field(os.path.join(
            ref, "processor1", t, "lagrangian", "particles",
            "axialPosition")).size
    empty = [t for t, n in counts.items() if n == 0 and 0 < float(t) < END]
    check("emptyProcessor.ownWrite.empty", bool(empty) and counts[str(END)] > 0,
          "(parcels on processor 1 at the written times: %s; a restart "
          "from an empty one must fill it)" % counts)
    if not empty:
        return
    t0 = empty[-1]
    case = clone(ref, "emptyOwn_restart", float(t0), processors=True)
    testlib.run(case, *MPIRUN, "mppicDenseFoam", "-parallel", log="log.restart")
    bad = [d for i in range(2) for d in differing(
        os.path.join(ref, "processor%d" % i),
        os.path.join(case, "processor%d" % i), str(END))]
    check("emptyProcessor.ownWrite.restart", not bad,
          "(restart from %s s, processor 1 empty: %s at %s s)"
          % (t0, "bitwise equal to the uninterrupted run" if not bad
             else "DIFFERS in " + ", ".join(bad[:4]), END))

    # reconstruct that time, decompose it again (decomposePar writes no
    # lagrangian folder for the empty processor), run on and compare with
    # the uninterrupted parallel run
    testlib.run(ref, "reconstructPar")
    again = clone(ref, "emptyOwn_redecomposed", float(t0))
    testlib.run(again, "decomposePar")
    folder = os.path.isdir(os.path.join(again, "processor1", t0,
                                        "lagrangian", "particles"))
    rc, out = testlib.run(again, *MPIRUN, "mppicDenseFoam", "-parallel",
                          log="log.parallel", check_rc=False)
    check("emptyProcessor.redecomposed.runs", rc == 0 and not folder,
          "(decomposePar of %s s: lagrangian folder on processor 1: %s; "
          "mpirun exit %d)" % (t0, folder, rc))
    if rc == 0:
        testlib.run(again, "reconstructPar")
        compare("emptyProcessor.redecomposed", ref, again, [END])


def test_parallel_binary():
    ref = setup("fmt_parBinary", "binary", 6)
    testlib.run(ref, "decomposePar")
    testlib.run(ref, *MPIRUN, "mppicDenseFoam", "-parallel", log="log.parallel")
    restarts_exactly("writeFormat.binary.parallelRestart", ref,
                     "2 processors, writeFormat binary, writePrecision 6",
                     processors=True)


def test_incomplete():
    ref = os.path.join(testlib.SCRATCH, "emptyOwn_ref")
    case = clone(ref, "emptyOwn_incomplete", 1.0, processors=True)
    lag = os.path.join(case, "processor0", "1", "lagrangian", "particles")
    os.remove(os.path.join(lag, "axialPosition"))
    rc, out = testlib.run(case, *MPIRUN, "mppicDenseFoam", "-parallel",
                          log="log.parallel", check_rc=False)
    # the message after the error's head (Open MPI's abort notice, on the
    # other stream, can come between its lines when the machine is busy)
    i = out.find("FOAM FATAL IO ERROR")
    msg = " ".join(out[i:].split()) if i >= 0 else ""
    check("emptyProcessor.incompleteStops",
          rc != 0 and i >= 0 and "processor0/1/lagrangian/particles" in msg
          and "axialPosition" in msg,
          "(processor0/1 without axialPosition: exit %d, %s)"
          % (rc, msg[:240] or "no FOAM FATAL IO ERROR"))


def main():
    test_binary()
    test_ascii6()
    test_empty_processor_decomposePar()
    test_empty_processor_restart()
    test_parallel_binary()
    test_incomplete()
    testlib.finish()


if __name__ == "__main__":
    main()
