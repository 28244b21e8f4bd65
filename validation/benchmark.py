#!/usr/bin/python3
"""Benchmark of mppicDenseFoam (a script that reports figures; no asserts).

- parcel work in ns per parcel-step and peak memory per parcel, for the
  granular sedimentation column (50 cells, theta 0.2 over the top half)
  scaled to 1e4 .. 1e7 parcels, on 1 and 2 MPI ranks; on 1 rank the fused
  parcel pass (the default) against the two-pass scheme (fusedParcelPass
  false) in the same run, as their ratio;
- the grid solve in us per step and ns per cell for 1e2 .. 1e6 cells;
- each parcel-loop path this processor runs (MPPIC_SIMD avx512, avx2,
  sse2, scalar) at 1e6 and 1e7 parcels on one rank, against the bound of
  this machine's memory bandwidth measured in the same run: the fused move
  reads and writes x and v, 32 bytes per parcel-step, and the bound is
  32 B / (the best single-core in-place bandwidth of numpy's a += 1 over
  256 MB, beyond the caches; 16 bytes per element moved), so ratio =
  parcel work / bound;
- the cost of writing 1e6 parcels, ascii with 17 digits and binary: the
  CPU time of a one-step run from a written time that writes at its end
  minus that of the same run that does not (median of three pairs run in
  turn).
- the drag per parcel (the Re^(2/3) term, ReynoldsTerm true, and radii
  spread over radiusRange (0.9 1.1) mm in the one species) against the
  drag per species and cell (ReynoldsTerm false, one radius), 1e6 parcels
  on one rank, run in turn under MPPIC_SIMD avx512 and avx2, as the ratio
  to the latter;
- the small case per step: the granularSedimentation tutorial as it is
  (problem 8: 500 parcels, 50 cells, 60,000 steps; 10,000 with --quick)
  with its normal log every step, the solver's "Time loop" figure (the
  whole loop: the step, the fields, the log, the time stepping).

The solver times its stages itself (printed at the end of the log: the
parcel sums and move, and the grid solve); wall time and peak resident
memory come from /usr/bin/time. Runs are short (tens of steps) and start
from the dictionaries; the initial write and the first step (which waits
for every rank to start and locates the parcels once more) are excluded
from the per-step figures; besides the mean over the steps, the fastest step is reported
(the figure least disturbed by other load on a shared machine). Usage:
    validation/benchmark.py [--quick] [--ranks 1,2] [--small] [--drag]
(--small: the small case only, --drag: the drag rows only; printed,
nothing written).
Writes validation/results/benchmark.md and .json.
"""
import json
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import caselib  # noqa: E402
import numpy as np  # noqa: E402


def measured(case, cmd, log):
    """Run cmd in case under /usr/bin/time -v, its output to log; (output,
    peak resident set [bytes], wall [s], user + system CPU [s])."""
    env = dict(os.environ, PWD=os.path.abspath(case))
    p = subprocess.run(["/usr/bin/time", "-v"] + cmd, cwd=case,
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True, env=env)
    with open(os.path.join(case, log), "w") as f:
        f.write(p.stdout)
    if p.returncode:
        raise RuntimeError("%s failed:\n%s" % (cmd, p.stdout[-2000:]))
    rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)",
                        p.stderr).group(1))
    wall = re.search(r"Elapsed \(wall clock\) time.*: (\S+)", p.stderr).group(1)
    parts = [float(x) for x in wall.split(":")]
    secs = sum(x*60**i for i, x in enumerate(reversed(parts)))
    cpu = sum(float(re.search(r"%s time \(seconds\): (\S+)" % k,
                              p.stderr).group(1)) for k in ("User", "System"))
    return p.stdout, rss*1024, secs, cpu


def timed(case, cmd, log):
    """(output, peak resident set [bytes], wall [s]) of cmd in case."""
    return measured(case, cmd, log)[:3]


def timed_on(case, path):
    """The log of the solver in case under MPPIC_SIMD=path; None when this
    processor cannot run the path."""
    os.environ["MPPIC_SIMD"] = path
    try:
        return timed(case, ["mppicDenseFoam"], "log.run")[0]
    except RuntimeError:
        return None
    finally:
        del os.environ["MPPIC_SIMD"]


def parse_timing(out):
    m = re.search(r"parcel work ([\d.e+-]+) ns per parcel-step \(sums "
                  r"([\d.e+-]+), move ([\d.e+-]+)", out)
    g = re.search(r"grid solve ([\d.e+-]+) us per step, ([\d.e+-]+) ns "
                  r"per cell", out)
    return (float(m.group(1)), float(m.group(2)), float(m.group(3)),
            float(g.group(1)), float(g.group(2)))


def fastest_step(out):
    return float(re.search(r"fastest step ([\d.e+-]+) ns", out).group(1))


def balanced_decomposition(case, ncells, ranks):
    """Manual decomposition giving each rank an equal share of the slug
    (0.5-1 m); the empty lower half goes to rank 0."""
    xc = (np.arange(ncells) + 0.5)/ncells
    proc = np.clip(((xc - 0.5)/0.5*ranks).astype(int), 0, ranks - 1)
    hdr = "FoamFile { version 2.0; format ascii; class %s; object %s; }\n"
    with open(os.path.join(case, "constant", "cellDecomposition"), "w") as f:
        f.write(hdr % ("labelList", "cellDecomposition"))
        f.write("%d\n(\n%s\n)\n" % (ncells, "\n".join(str(p) for p in proc)))
    with open(os.path.join(case, "system", "decomposeParDict"), "w") as f:
        f.write(hdr % ("dictionary", "decomposeParDict"))
        f.write("numberOfSubdomains %d;\nmethod manual;\n"
                'coeffs { dataFile "cellDecomposition"; }\n' % ranks)


def cpu_model():
    """The processor's model name and the vector extensions of its flags."""
    model, flags = "unknown", set()
    with open("/proc/cpuinfo") as f:
        for line in f:
            k, _, v = line.partition(":")
            if k.strip() == "model name" and model == "unknown":
                model = v.strip()
            elif k.strip() in ("flags", "Features") and not flags:
                flags = set(v.split())
    ext = [e for e in ("avx512f", "avx2", "sse2", "asimd") if e in flags]
    return model, ext


def bandwidth(mbytes=256, repeats=8):
    """Best single-core in-place bandwidth [bytes/s]: a += 1 over mbytes of
    doubles reads and writes each element once (16 bytes moved)."""
    import time
    a = np.zeros(mbytes*2**20//8)
    best = np.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        np.add(a, 1.0, out=a)
        best = min(best, time.perf_counter() - t0)
    return 16*a.size/best


def loop_path(out):
    """The parcel-loop path the log names."""
    m = re.search(r"Parcel loops: (\w+)", out)
    return m.group(1) if m else "?"


def write_cost(n, fmt, pairs=3):
    """CPU seconds to write n parcels in fmt (ascii: 17 digits): a one-step
    restart that writes at its end minus one that does not, median of
    pairs run in turn."""
    import shutil
    case = setup("benchwrite_%s" % fmt, 50, n, 1, dt=2e-3)
    ctrl = os.path.join(case, "system", "controlDict")
    caselib.set_entries(ctrl, {"writeFormat": fmt, "writePrecision": 17,
                               "writeControl": "timeStep",
                               "writeInterval": 1000})
    caselib.run(case, "mppicDenseFoam")     # writes time 0 only
    later = os.path.join(case, "%g" % 2e-3)
    diffs = []
    for _ in range(pairs):
        costs = []
        for interval in (1, 1000):
            shutil.rmtree(later, ignore_errors=True)
            caselib.set_entries(ctrl, {"writeInterval": interval})
            costs.append(measured(case, ["mppicDenseFoam"], "log.write")[3])
        diffs.append(costs[0] - costs[1])
    return float(np.median(diffs)), diffs


#: the coupling the parcel-kernel rows run: the paper's face force, whose
#: fused pass is the kernel at the bandwidth bound; the default coupling
#: (conservative) has rows of its own (coupling_rows, the small case)
PAPER = {"stressInterpolation": "face"}


def setup(name, ncells, nparcels, steps, dt=1e-3, fused=True, cloud=PAPER):
    case = caselib.copy_case("granularSedimentation", name)
    cp = os.path.join(case, "constant", "cloudProperties")
    caselib.add_entries(cp, dict(cloud, fusedParcelPass=fused))
    caselib.set_entries(cp, {"injection/slug/nParcels": nparcels,
                             "injection/slug/nParticle": 47746.0*500/nparcels})
    caselib.set_entries(os.path.join(case, "system", "blockMeshDict"),
                        {"nCells": ncells})
    ctrl = os.path.join(case, "system", "controlDict")
    caselib.set_entries(ctrl, {"deltaT": dt, "endTime": steps*dt,
                               "writeInterval": 1e6, "writeFormat": "binary"})
    # no singleGraph: only the solver is timed
    caselib.remove_entries(ctrl, "functions")
    caselib.run(case, "blockMesh")
    return case


def small_case(quick, cloud=None):
    """Problem 8 as the tutorial runs it (normal log, singleGraph; with the
    cloudProperties entries cloud, e.g. PAPER): the wall time per step of
    the time loop, the parcel-loop path and the CPU."""
    case = caselib.copy_case("granularSedimentation",
                             "bench_small" + ("_face" if cloud else ""))
    if quick:
        caselib.set_entry(os.path.join(case, "system", "controlDict"),
                          "endTime", 10)
    if cloud:
        caselib.add_entries(os.path.join(case, "constant", "cloudProperties"),
                            cloud)
    caselib.run(case, "blockMesh")
    out, rss, wall = timed(case, ["mppicDenseFoam"], "log.run")
    us = float(re.search(r"Time loop ([\d.e+-]+) us per step \(wall, over "
                         r"(\d+) steps", out).group(1))
    steps = int(re.search(r"Time loop \S+ us per step \(wall, over (\d+)",
                          out).group(1))
    row = {"usPerStep": us, "steps": steps, "path": loop_path(out),
           "cpu": cpu_model()[0], "wall": wall,
           "coupling": "face" if cloud else "default"}
    print(row, flush=True)
    return row


DRAG_VARIANTS = [
    ("per species and cell", {}, {}),
    ("ReynoldsTerm true", {"drag/ReynoldsTerm": "true"}, {}),
    ("radiusRange (0.9 1.1) mm", {},
     {"injection/slug/radiusRange": "(0.9e-3 1.1e-3)"}),
]


def drag_rows(n=10**6, paths=("avx512", "avx2")):
    """Parcel work of the drag per parcel against the drag per species and
    cell (the first variant), 1 rank, per forced path, in turn."""
    rows = []
    steps = max(25, min(200, int(3e7/n)))
    for path in paths:
        base = None
        for label, changed, added in DRAG_VARIANTS:
            case = setup("benchdrag_%s_%d" % (path, len(rows)), 50, n, steps)
            cp = os.path.join(case, "constant", "cloudProperties")
            if changed:
                caselib.set_entries(cp, changed)
            if added:
                caselib.add_entries(cp, added)
            out = timed_on(case, path)
            if out is None:
                break           # a path this processor cannot run
            ns, sums, move = parse_timing(out)[:3]
            fast = fastest_step(out)
            if base is None:
                base = (ns, fast)
            m = re.search(r"Parcel pass: (\w+(?: \w+)?)", out)
            rows.append({"parcels": n, "path": loop_path(out), "drag": label,
                         "pass": m.group(1) if m else "?",
                         "nsPerParcelStep": ns, "fastest": fast,
                         "sums": sums, "move": move,
                         "ratio": ns/base[0], "ratioFastest": fast/base[1]})
            print(rows[-1], flush=True)
    return rows


def drag_lines(rows):
    lines = ["", "The drag per parcel against the drag per species and cell"
             " (1e6 parcels, 1 rank, each path in turn; ratio to the first"
             " row of the path, mean over the steps and fastest step):", "",
             "| path | drag | pass | parcel work [ns/parcel-step] | sums |"
             " move | fastest step | ratio | ratio, fastest step |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append("| %s | %s | %s | %.2f | %.2f | %.2f | %.2f | %.1fx |"
                     " %.1fx |" % (r["path"], r["drag"], r["pass"],
                                   r["nsPerParcelStep"], r["sums"],
                                   r["move"], r["fastest"], r["ratio"],
                                   r["ratioFastest"]))
    return lines


def main():
    quick = "--quick" in sys.argv
    if "--small" in sys.argv:
        small_case(quick)
        return
    if "--drag" in sys.argv:
        print("\n".join(drag_lines(drag_rows())))
        return
    ranks = [1, 2]
    if "--ranks" in sys.argv:
        ranks = [int(r) for r in sys.argv[sys.argv.index("--ranks") + 1].split(",")]
    sizes = [10**4, 10**5, 10**6] + ([] if quick else [10**7])
    rows = []
    for n in sizes:
        # at least 21 steps: the scheduled sort check (every 20) is timed
        steps = max(25, min(200, int(3e7/n)))
        runs = [(1, False), (1, True)] + [(r, True) for r in ranks if r > 1]
        for r, fused in runs:
            if r not in ranks:
                continue
            case = setup("bench_%d_%d_%s" % (n, r, "fused" if fused else "two"),
                         50, n, steps, fused=fused)
            if r == 1:
                out, rss, wall = timed(case, ["mppicDenseFoam"], "log.run")
            else:
                # balance the parcels: the slug fills 0.5-1 m, so the ranks
                # get equal parts of it (a cut at 0.5 m would give one rank
                # every parcel)
                balanced_decomposition(case, 50, r)
                caselib.run(case, "decomposePar", "-force")
                out, rss, wall = timed(
                    case, ["mpirun", "--oversubscribe", "-np", str(r),
                           "mppicDenseFoam", "-parallel"], "log.run")
            ns, sums, move, gridUs, gridNs = parse_timing(out)
            rows.append({"parcels": n, "ranks": r, "steps": steps,
                         "path": loop_path(out),
                         "pass": "fused" if fused else "two-pass",
                         "nsPerParcelStep": ns, "fastest": fastest_step(out),
                         "sums": sums, "move": move,
                         "gridUsPerStep": gridUs, "wall": wall,
                         "peakRSS_MB": rss/2**20,
                         "bytesPerParcel": rss/n*r})
            print(rows[-1], flush=True)
    grid = []
    for ncells in [100, 1000, 10**4, 10**5] + ([] if quick else [10**6]):
        steps = 20
        # 4 parcels per cell of the slug: the grid work dominates
        # dt keeps the parcel Courant number at 0.2 (terminal 0.1 m/s)
        case = setup("benchgrid_%d" % ncells, ncells, max(1000, 2*ncells),
                     steps, dt=min(1e-3, 2.0/ncells))
        out, rss, wall = timed(case, ["mppicDenseFoam"], "log.run")
        ns, sums, move, gridUs, gridNs = parse_timing(out)
        grid.append({"cells": ncells, "gridUsPerStep": gridUs,
                     "nsPerCell": gridNs})
        print(grid[-1], flush=True)
    small = [small_case(quick), small_case(quick, PAPER)]
    # the default coupling against the paper's at 1e6 parcels, fused, 1 rank
    coupling = []
    for tag, cloud in (("default (conservative)", {}), ("face", PAPER)):
        case = setup("benchcoupling_%s" % tag.split()[0], 50, 10**6, 30,
                     cloud=cloud)
        out, rss, wall = timed(case, ["mppicDenseFoam"], "log.run")
        coupling.append({"coupling": tag, "nsPerParcelStep":
                         parse_timing(out)[0], "fastest": fastest_step(out),
                         "path": loop_path(out)})
        print(coupling[-1], flush=True)

    model, ext = cpu_model()
    bw = bandwidth()
    # bytes per parcel-step: the fused pass reads and writes x and v (32);
    # the default coupling's weight pass reads them once more for its
    # check of each chunk's x~ range (48; its sums are formed for the few
    # chunks near dilute segments)
    BYTES = {"face": 32, "default": 48}
    bound = BYTES["face"]/bw*1e9
    paths = []
    for n in [10**6] + ([] if quick else [10**7]):
        steps = max(25, min(200, int(3e7/n)))
        for cpl, path in [("face", p) for p in
                               ("avx512", "avx2", "sse2", "scalar")] \
                + [("default", p) for p in ("avx512", "avx2")]:
            case = setup("benchpath_%d_%s_%s" % (n, path, cpl), 50, n,
                         steps, cloud=PAPER if cpl == "face" else {})
            out = timed_on(case, path)
            if out is None:
                continue        # a path this processor cannot run
            ns = parse_timing(out)[0]
            b = BYTES[cpl]/bw*1e9
            paths.append({"parcels": n, "path": loop_path(out),
                          "coupling": cpl, "bytes": BYTES[cpl],
                          "nsPerParcelStep": ns, "fastest": fastest_step(out),
                          "boundNs": b, "ratio": ns/b,
                          "ratioFastest": fastest_step(out)/b})
            print(paths[-1], flush=True)
    drag = drag_rows()
    # bandwidth again after the runs: the machine's speed drifts
    bw2 = bandwidth()
    writes = []
    for fmt in ("ascii", "binary"):
        cost, diffs = write_cost(10**6, fmt)
        writes.append({"parcels": 10**6, "format": fmt, "cpuSeconds": cost,
                       "pairs": diffs})
        print(writes[-1], flush=True)

    lines = ["# Benchmark: granular sedimentation column (50 cells)", "",
             "The parcel-kernel rows run the paper's stress coupling "
             "(`stressInterpolation face`); the bandwidth table and the end "
             "compare it with the default coupling (`conservative`, "
             "doc/scheme.md 5.2.3), and the small case runs both.", "",
             "Processor: %s (%s; %d cores); the default parcel-loop path"
             " here: %s." % (model, ", ".join(ext) or "no vector flags",
                             os.cpu_count(),
                             rows[0].get("path", "?") if rows else "?"), "",
             "Timings on this shared virtual machine vary by up to +-50%"
             " between runs of the same binary; compare figures of one run.",
             "",
             "Generated by `validation/benchmark.py`%s on this machine "
             "(%d cores). Parcel work = the solver's own timing of the parcel"
             " sums and the parcel move per parcel-step (the slowest rank;"
             " all steps but the first, which waits for every rank to start"
             " and locates the parcels once more);"
             " memory = peak resident set of one rank (for 2 ranks: the"
             " largest rank x 2, divided by the parcels). Fastest step:"
             " rank 0's fastest step per its own parcels (with 2 ranks it"
             " includes the waiting at the per-step reductions)." % (
                 " --quick" if quick else "", os.cpu_count()), "",
             "| parcels | ranks | pass | steps | parcel work [ns/parcel-step] "
             "| fastest step | sums | move | grid [us/step] | wall [s] | "
             "peak RSS [MB] | bytes/parcel |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append("| %.0e | %d | %s | %d | %.2f | %.2f | %.2f | %.2f | "
                     "%.1f | %.1f | %.0f | %.0f |" % (
                         r["parcels"], r["ranks"], r["pass"], r["steps"],
                         r["nsPerParcelStep"], r["fastest"], r["sums"],
                         r["move"], r["gridUsPerStep"], r["wall"],
                         r["peakRSS_MB"], r["bytesPerParcel"]))
    lines += ["", "Fused against two-pass, 1 rank, same run (mean over the "
              "steps; fastest step):", "",
              "| parcels | two-pass [ns] | fused [ns] | speed-up | "
              "speed-up, fastest step |", "|---|---|---|---|---|"]
    for n in sizes:
        two = [r for r in rows if r["parcels"] == n and r["ranks"] == 1
               and r["pass"] == "two-pass"]
        fus = [r for r in rows if r["parcels"] == n and r["ranks"] == 1
               and r["pass"] == "fused"]
        if two and fus:
            a, b = two[0], fus[0]
            lines.append("| %.0e | %.2f | %.2f | %.2fx | %.2fx |" % (
                n, a["nsPerParcelStep"], b["nsPerParcelStep"],
                a["nsPerParcelStep"]/b["nsPerParcelStep"],
                a["fastest"]/b["fastest"]))
    # Memory per parcel: the slope of the peak resident set between the
    # two largest sizes (1 rank), free of the solver's fixed part; the
    # scheduled sort (every 20 steps) holds a key of 4 bytes a parcel
    big = sorted(set(r["parcels"] for r in rows))[-2:]
    lines += ["", "Memory per parcel, 1 rank: slope of the peak resident set"
              " between %.0e and %.0e parcels (one radius and nParticle per"
              " species: x, v and a 2-byte species index, 18 bytes, and the"
              " sort's key, 4):" % tuple(big), "",
              "| pass | bytes/parcel |", "|---|---|"]
    for kind in ("two-pass", "fused"):
        ends = [[r for r in rows if r["parcels"] == n and r["ranks"] == 1
                 and r["pass"] == kind] for n in big]
        if all(ends):
            lines.append("| %s | %.1f |" % (kind, (
                ends[1][0]["peakRSS_MB"] - ends[0][0]["peakRSS_MB"])*2**20
                / (big[1] - big[0])))
    lines += ["", "| cells | grid solve [us/step] | [ns/cell] |",
              "|---|---|---|"]
    for g in grid:
        lines.append("| %.0e | %.1f | %.1f |" % (g["cells"], g["gridUsPerStep"],
                                                g["nsPerCell"]))
    lines += ["", "Parcel-loop paths against this machine's memory bandwidth"
              " (same run; fused pass, 1 rank). Bandwidth: best in-place"
              " a += 1 over 256 MB, %.1f GB/s before the path runs and %.1f"
              " after; bound = bytes per parcel-step / %.1f GB/s (face, the"
              " paper's coupling: 32 bytes, x and v read and written, %.2f"
              " ns; default: 48, the weight pass's check reads x and v"
              " again):" % (bw/1e9, bw2/1e9, bw/1e9, bound), "",
              "| parcels | coupling | path | parcel work [ns/parcel-step] |"
              " fastest step | bytes | bound [ns] | ratio | ratio, fastest"
              " step |",
              "|---|---|---|---|---|---|---|---|---|"]
    for r in paths:
        lines.append("| %.0e | %s | %s | %.2f | %.2f | %d | %.2f | %.2f |"
                     " %.2f |" % (
                         r["parcels"], r["coupling"], r["path"],
                         r["nsPerParcelStep"], r["fastest"], r["bytes"],
                         r["boundNs"], r["ratio"], r["ratioFastest"]))
    lines += drag_lines(drag)
    lines += ["", "Writing 1e6 parcels (CPU seconds of the write: a one-step"
              " run that writes minus one that does not, median of three"
              " pairs):", "", "| format | CPU [s] | the three pairs [s] |",
              "|---|---|---|"]
    for w in writes:
        lines.append("| %s | %.2f | %s |" % (
            w["format"] + (" (17 digits)" if w["format"] == "ascii" else ""),
            w["cpuSeconds"], ", ".join("%.2f" % d for d in w["pairs"])))
    lines += ["", "Stress coupling, 1e6 parcels, 50 cells, fused, 1 rank, "
              "same run:", "",
              "| coupling | parcel work [ns/parcel-step] | fastest step | "
              "path |", "|---|---|---|---|"]
    for c in coupling:
        lines.append("| %s | %.2f | %.2f | %s |" % (
            c["coupling"], c["nsPerParcelStep"], c["fastest"], c["path"]))
    lines += ["", "Small case: the granularSedimentation tutorial as it is "
              "(problem 8: 500 parcels, 50 cells, dt 1e-3; the default "
              "coupling) and with `stressInterpolation face`, with its normal "
              "log every step; the solver's time loop per step (wall, all "
              "but the first step).", "",
              "| coupling | steps | time loop [us/step] | parcel loops | CPU |",
              "|---|---|---|---|---|"]
    for sm in small:
        lines.append("| %s | %d | %.1f | %s | %s |" % (
            sm["coupling"], sm["steps"], sm["usPerStep"], sm["path"],
            sm["cpu"]))
    os.makedirs(caselib.RESULTS, exist_ok=True)
    with open(os.path.join(caselib.RESULTS, "benchmark.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(os.path.join(caselib.RESULTS, "benchmark.json"), "w") as f:
        json.dump({"cpu": model, "extensions": ext, "bandwidth": [bw, bw2],
                   "parcels": rows, "grid": grid, "paths": paths,
                   "drag": drag,
                   "writes": writes, "small": small, "coupling": coupling},
                  f, indent=1)
    print("\n".join(lines))


if __name__ == "__main__":
    main()
