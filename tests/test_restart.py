"""Write safety and restart of mppicDenseFoam (granular sedimentation,
problem 8, 50 cells, 500 parcels, ascii writePrecision 17).

- restart from EVERY written time of a 5 s run (writes every 0.5 s): each
  restarted run writes, at every later time, files byte-identical to the
  uninterrupted run's (fields, parcels, uniform/time);
- SIGKILL mid-run (writing every step, so that the kill usually lands
  inside a write): every time directory but the latest is complete (each
  file present and ending with OpenFOAM's end divider; the last complete
  ones parse to the right sizes), and a restart from the latest complete
  one ends bitwise equal to the uninterrupted run;
- with 50000 parcels (the fused kernel's one-loop path), a restart from
  1 s writes at 2 s files byte-identical to the uninterrupted run's;
- parcels whose nParticle or radius is held per parcel (sets of one
  species with different nParticle, one with radiusRange): a restart
  from 1 s writes at 2 s files byte-identical to the uninterrupted run's,
  and holds them as the uninterrupted run does;
- restart from a half-written latest time: the solver must either stop
  with FOAM FATAL or continue exactly (bitwise equal at 3 s); running on
  from a wrong state without a word is a failure.  Besides whatever the
  kills leave, each half-written state a kill can leave is made
  deterministically from a complete time (the write order is: parcels as
  lagrangian/particles/positions, axialPosition, U, d, nParticle, typeId,
  then the fields and uniform/time).
"""
import filecmp
import os
import random
import re
import shutil
import signal
import subprocess
import time

import testlib
from testlib import check
import foamio

CELLS, PARCELS = 50, 500
FIELDS = ["alpha.particles", "alphaRho.air", "alphaRhoUf.air", "p",
          "U.air", "rho.air"]
LAGR = ["positions", "axialPosition", "U", "d", "nParticle", "typeId"]
EXPECTED = (FIELDS + ["lagrangian/particles/" + f for f in LAGR]
            + ["uniform/time"])
DIVIDER = "// ************************************************************************* //"


def setup(name, end, write):
    """Granular sedimentation tutorial, meshed, no function objects."""
    case = testlib.copy_case("granularSedimentation", name)
    testlib.remove_entries(os.path.join(case, "system", "controlDict"),
                           "functions")
    set_times(case, end, write)
    testlib.run(case, "blockMesh")
    return case


def set_times(case, end, write):
    testlib.set_entries(os.path.join(case, "system", "controlDict"),
                        {"endTime": "%.12g" % end,
                         "writeInterval": "%.12g" % write,
                         "writeControl": "runTime"})


def clone(src, name, upto=None, exclude=()):
    """Copy of case src (mesh, dictionaries) with its time directories up
    to upto (all when None) except those in exclude."""
    dst = os.path.join(testlib.SCRATCH, name)
    shutil.rmtree(dst, ignore_errors=True)
    os.makedirs(dst)
    for d in ("constant", "system"):
        shutil.copytree(os.path.join(src, d), os.path.join(dst, d))
    for t in foamio.times(src):
        if (upto is None or float(t) <= upto + 1e-12) and t not in exclude:
            shutil.copytree(os.path.join(src, t), os.path.join(dst, t))
    return dst


def same_files(ref, case, t, skip=()):
    """(all equal, number compared, differing files) of time t."""
    base = os.path.join(ref, t)
    n, diff = 0, []
    for root, _, files in os.walk(base):
        for f in files:
            rel = os.path.relpath(os.path.join(root, f), base)
            if rel in skip:
                continue
            other = os.path.join(case, t, rel)
            n += 1
            if rel == "uniform/time" and os.path.exists(other):
                # the time value: OpenFOAM restarts from the directory
                # name's value (e.g. exactly 4.5, where the uninterrupted
                # run has summed 4500 steps to 4.50000000000000355), so
                # the later sums differ by ~1e-13 s; the step index,
                # deltaT and name must agree
                a, b = time_dict(os.path.join(root, f)), time_dict(other)
                TIME_SHIFT.append(abs(float(a.pop("value"))
                                      - float(b.pop("value"))))
                if a != b:
                    diff.append(rel)
            elif not (os.path.exists(other)
                      and filecmp.cmp(os.path.join(root, f), other,
                                      shallow=False)):
                diff.append(rel)
    return not diff and n > 0, n, diff


TIME_SHIFT = []


def time_dict(path):
    """Entries of a uniform/time file as strings."""
    with open(path) as f:
        body = f.read().split("}", 1)[1]
    return dict(re.findall(r"(?m)^(\w+)\s+([^;]*);", body))


def completeness(case, t):
    """Files of time t that are missing or do not end with the divider."""
    bad = []
    for rel in EXPECTED:
        path = os.path.join(case, t, rel)
        if not os.path.exists(path):
            bad.append(rel + " (missing)")
            continue
        with open(path, "rb") as f:
            f.seek(0, 2)
            size = f.tell()
            f.seek(max(0, size - 200))
            tail = f.read().decode(errors="replace")
        if size == 0:
            bad.append(rel + " (empty)")
        elif DIVIDER not in tail:
            bad.append(rel + " (truncated, %d bytes)" % size)
    return bad


def parses(case, t):
    """True when the fields and parcels of time t read with the right sizes."""
    try:
        d = os.path.join(case, t)
        ok = all(foamio.read_field(os.path.join(d, f), CELLS).shape[0] == CELLS
                 for f in FIELDS if f != "alphaRhoUf.air")
        ok = ok and foamio.read_field(
            os.path.join(d, "alphaRhoUf.air")).shape[0] == CELLS - 1
        p = foamio.parcels(case, float(t))
        return ok and all(p[k].shape[0] == PARCELS for k in
                          ("axialPosition", "U", "d", "nParticle", "typeId"))
    except Exception:
        return False


def restart_to(case, t0, end):
    """Continue case from its latest time t0 to end, writing only end;
    (return code, log)."""
    set_times(case, end, end - t0)
    return testlib.run(case, "mppicDenseFoam", log="log.restart",
                       check_rc=False)


def judge(name, case, ref, t0, end, what, may_stop=True):
    """Restart from the latest time: exact; or, from a half-written one
    (may_stop), a stop with FOAM FATAL is right too."""
    rc, out = restart_to(case, t0, end)
    tend = "%.12g" % end
    if rc != 0:
        i = out.find("FOAM FATAL")
        msg = " ".join(out[i:].split("\n")[1:4]).strip() if i >= 0 else ""
        return check(name, may_stop and i >= 0,
                     "(%s: restart stops with %s: %s%s)"
                     % (what, "FOAM FATAL" if i >= 0 else
                        "exit %d and no FOAM FATAL" % rc, msg[:200],
                        "" if may_stop else "; a complete time must restart"))
    # the state: fields and parcels (uniform/time holds the step index,
    # which a restart without uniform/time counts afresh)
    ok, n, diff = (same_files(ref, case, tend, ["uniform/time"]) if os.path.isdir(
        os.path.join(case, tend)) else (False, 0, ["no time " + tend]))
    note = ""
    if "Initialised %d parcels from cloudProperties" % PARCELS in out:
        note = "; the solver re-injected the initial parcels at t = %g" % t0
    return check(name, ok,
                 "(%s: restart ran to %s s; %s%s)"
                 % (what, tend, "bitwise equal to the uninterrupted run"
                    if ok else "DIFFERS from the uninterrupted run, "
                    "no error (%d of %d files differ)" % (len(diff), n), note))


# ---------------------------------------------------------------------------
def test_every_time():
    full = setup("restartFull", 5, 0.5)
    testlib.run(full, "mppicDenseFoam")
    ts = foamio.times(full)
    results = []
    for t in ts[:-1]:
        case = clone(full, "restartFrom", upto=float(t))
        testlib.run(case, "mppicDenseFoam", log="log.restart")
        later = [s for s in ts if float(s) > float(t)]
        eq = [same_files(full, case, s) for s in later]
        ok = all(e[0] for e in eq)
        n = sum(e[1] for e in eq)
        bad = [s for s, e in zip(later, eq) if not e[0]]
        results.append(ok)
        check("restart.from_%s" % t, ok,
              "(restart from %s s: %d files of %d later times byte-identical"
              " to the uninterrupted run%s)"
              % (t, n, len(later), "" if ok else "; differ at %s: %s"
                 % (bad, [e[2][:3] for e in eq if not e[0]])))
    print("INFO: uniform/time 'value' of restarted runs differs from the "
          "uninterrupted run's by up to %.3g s (OpenFOAM restarts the time "
          "sum from the directory name); fields, parcels, step index equal"
          % max(TIME_SHIFT or [0]))
    return full


def test_kill(ref3):
    """SIGKILL a run that writes every step; up to 6 attempts, to catch a
    half-written time as well as a clean one."""
    rng = random.Random(1)
    seen_half = False
    for attempt in range(6):
        case = setup("killed", 3, 1e-3)
        env = dict(os.environ, PWD=case)
        p = subprocess.Popen(["mppicDenseFoam"], cwd=case, env=env,
                             stdout=subprocess.DEVNULL,
                             stderr=subprocess.STDOUT)
        t0 = time.time()
        while not os.path.isdir(os.path.join(case, "0.05")) and \
                time.time() - t0 < 30 and p.poll() is None:
            time.sleep(0.01)
        time.sleep(rng.uniform(0.05, 0.5))
        p.send_signal(signal.SIGKILL)
        p.wait()
        ts = foamio.times(case)
        latest = ts[-1]
        bad_latest = completeness(case, latest)
        earlier_bad = {t: completeness(case, t) for t in ts[:-1]}
        earlier_bad = {t: b for t, b in earlier_bad.items() if b}
        tag = "kill%d" % attempt
        check(tag + ".earlierComplete", not earlier_bad,
              "(killed at %s s: %d earlier time directories complete%s)"
              % (latest, len(ts) - 1, "" if not earlier_bad else
                 "; incomplete: %s" % list(earlier_bad.items())[:3]))
        complete = [t for t in ts if not completeness(case, t)]
        last_ok = complete[-1]
        check(tag + ".latestCompleteParses",
              all(parses(case, t) for t in complete[-3:]),
              "(the last complete times %s read with %d cells, %d parcels)"
              % (complete[-3:], CELLS, PARCELS))
        # restart from the latest complete time (the half-written one moved
        # aside, as a user would)
        again = clone(case, "killedRestart", exclude=[t for t in ts
                                                      if t not in complete])
        judge(tag + ".restartLatestComplete", again, ref3, float(last_ok), 3,
              "from the latest complete time %s" % last_ok, may_stop=False)
        if bad_latest:
            seen_half = True
            judge(tag + ".restartHalfWritten", case, ref3, float(latest), 3,
                  "from the half-written %s [%s]" % (latest,
                                                     ", ".join(bad_latest)))
            break
        else:
            print("INFO: kill %d landed between writes (latest %s complete)"
                  % (attempt, latest))
    if not seen_half:
        print("INFO: no kill left a half-written time; see the made-up ones")


def test_half_written(ref3):
    """Half-written latest times made from the complete 1.5 s of ref3."""
    t = "1.5"
    d = lambda c: os.path.join(c, t)  # noqa: E731
    lp = "lagrangian/particles/"

    def empty(c):
        shutil.rmtree(d(c))
        os.makedirs(d(c))

    def keep_only(c, keep, empty_files=()):
        for root, _, files in os.walk(d(c)):
            for f in files:
                rel = os.path.relpath(os.path.join(root, f), d(c))
                if rel not in keep and rel not in empty_files:
                    os.remove(os.path.join(root, f))
        for rel in empty_files:
            open(os.path.join(d(c), rel), "w").close()

    def truncate(c, rel, frac=0.5):
        path = os.path.join(d(c), rel)
        with open(path) as f:
            text = f.read()
        with open(path, "w") as f:
            f.write(text[:int(frac*len(text))])

    scenarios = [
        ("emptyDir", "empty time directory (killed after mkdir)", empty),
        ("positionsEmpty", "only an empty lagrangian/particles/positions and"
         " uniform/lagrangian (what most kills above left)",
         lambda c: keep_only(c, ["uniform/lagrangian/particles/"
                                 "cloudProperties"], [lp + "positions"])),
        ("positionsOnly", "parcels' positions written, axialPosition not",
         lambda c: keep_only(c, [lp + "positions", "uniform/lagrangian/"
                                 "particles/cloudProperties"])),
        ("axialPositionTruncated", "axialPosition cut in half",
         lambda c: (keep_only(c, [lp + "positions", lp + "axialPosition"]),
                    truncate(c, lp + "axialPosition"))),
        ("typeIdEmpty", "parcels written but typeId empty",
         lambda c: keep_only(c, [lp + f for f in LAGR[:-1]],
                             [lp + "typeId"])),
        ("UTruncated", "parcel velocities U cut in half",
         lambda c: truncate(c, lp + "U")),
        ("lagrangianOnly", "parcels complete, no fields",
         lambda c: keep_only(c, [lp + f for f in LAGR])),
        ("alphaRhoTruncated", "gas mass field alphaRho.air cut in half",
         lambda c: truncate(c, "alphaRho.air")),
        ("alphaRhoUfEmpty", "gas mass flux alphaRhoUf.air empty",
         lambda c: keep_only(c, [lp + f for f in LAGR] + FIELDS,
                             ["alphaRhoUf.air"])),
        ("noUniformTime", "everything but uniform/time",
         lambda c: os.remove(os.path.join(d(c), "uniform", "time"))),
    ]
    for name, what, make in scenarios:
        case = clone(ref3, "halfWritten", upto=1.5)
        make(case)
        judge("halfWritten." + name, case, ref3, 1.5, 3, what)


def test_dense():
    """50000 parcels (2000 a cell in the bed): the fused kernel's one-loop
    path sums theta in lanes; a restart recomputes theta from the parcels
    by thetaRunSum, which must give the same bits."""
    full = setup("restartDense", 2, 1)
    testlib.paper_coupling(full)    # the fused pass, its lanes
    testlib.set_entries(os.path.join(full, "constant", "cloudProperties"),
                        {"injection/slug/nParcels": 50000,
                         "injection/slug/nParticle": 477.46})
    testlib.run(full, "mppicDenseFoam")
    case = clone(full, "restartDenseFrom", upto=1)
    rc, out = testlib.run(case, "mppicDenseFoam", log="log.restart")
    m = re.search(r"fused pass: ([\d.e+-]+)% of", out)
    share = float(m.group(1)) if m else 0.0
    ok, n, diff = same_files(full, case, "2")
    check("restart.dense", ok and share > 90,
          "(50000 parcels, restart from 1 s: %d files at 2 s %s; %.1f%% of "
          "chunk moves in one loop)"
          % (n, "byte-identical" if ok else "DIFFER: %s" % diff[:3], share))


def test_storage():
    """nParticle, and with radiusRange the radius, per parcel: the restart
    reads them back from nParticle and d and finds them varying again."""
    for tag, extra in (("number", ""),
                       ("radius", "radiusRange (8e-4 1.2e-3); ")):
        full = setup("restartStored_" + tag, 2, 1)
        with open(os.path.join(full, "constant", "cloudProperties")) as f:
            text = f.read()
        text = re.sub(
            r"(?ms)^injection\s*\{.*?^\}",
            "injection\n{\n"
            "    lower { species particles; nParcels 250; start 0.5;"
            " end 0.75; nParticle 47746; }\n"
            "    upper { species particles; nParcels 500; start 0.75;"
            " end 1; nParticle 23873; %s}\n}" % extra, text)
        with open(os.path.join(full, "constant", "cloudProperties"), "w") as f:
            f.write(text)
        _, out = testlib.run(full, "mppicDenseFoam")
        case = clone(full, "restartStored_%s_from" % tag, upto=1)
        _, out2 = testlib.run(case, "mppicDenseFoam", log="log.restart")
        ok, n, diff = same_files(full, case, "2")
        stored = re.findall(r"Parcel storage: (.*)", out)
        check("restart.stored_" + tag,
              ok and stored and stored == re.findall(r"Parcel storage: (.*)",
                                                     out2)
              and "nParticle per parcel" in stored[0],
              "(restart from 1 s: %d files at 2 s %s; storage %s, on restart"
              " %s)" % (n, "byte-identical" if ok else "DIFFER: %s" % diff[:3],
                        stored, re.findall(r"Parcel storage: (.*)", out2)))


if __name__ == "__main__":
    test_storage()
    test_dense()
    test_every_time()
    ref3 = setup("restartRef3", 3, 0.5)
    testlib.run(ref3, "mppicDenseFoam")
    test_half_written(ref3)
    test_kill(ref3)
    testlib.finish()
