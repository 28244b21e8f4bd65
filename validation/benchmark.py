#!/usr/bin/python3
"""Benchmark of mppicDenseFoam (a script that reports figures; no asserts).

- parcel work in ns per parcel-step and peak memory per parcel, for the
  granular sedimentation column (50 cells, theta 0.2 over the top half)
  scaled to 1e4 .. 1e7 parcels, on 1 and 2 MPI ranks; on 1 rank the fused
  parcel pass (the default) against the two-pass scheme (fusedParcelPass
  false) in the same run, as their ratio;
- the grid solve in us per step and ns per cell for 1e2 .. 1e6 cells.

The solver times its stages itself (printed at the end of the log: the
parcel sums and move, and the grid solve); wall time and peak resident
memory come from /usr/bin/time. Runs are short (tens of steps) and start
from the dictionaries; the initial write and the first step (which waits
for every rank to start and locates the parcels once more) are excluded
from the per-step figures; besides the mean over the steps, the fastest step is reported
(the figure least disturbed by other load on a shared machine). Usage:
    validation/benchmark.py [--quick] [--ranks 1,2]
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


def timed(case, cmd, log):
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
    return p.stdout, rss*1024, secs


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


def setup(name, ncells, nparcels, steps, dt=1e-3, fused=True):
    case = caselib.copy_case("granularSedimentation", name)
    with open(os.path.join(case, "constant", "cloudProperties"), "a") as f:
        f.write("\nfusedParcelPass %s;\n" % ("true" if fused else "false"))
    caselib.set_entry(os.path.join(case, "system", "blockMeshDict"),
                      "nCells", ncells)
    cp = os.path.join(case, "constant", "cloudProperties")
    caselib.set_entry(cp, "nParcels", nparcels)
    caselib.set_entry(cp, "nParticle", 47746.0*500/nparcels)
    ctrl = os.path.join(case, "system", "controlDict")
    caselib.set_entry(ctrl, "deltaT", dt)
    caselib.set_entry(ctrl, "endTime", steps*dt)
    caselib.set_entry(ctrl, "writeInterval", 1e6)
    caselib.set_entry(ctrl, "writeFormat", "binary")
    with open(ctrl) as f:
        text = f.read()
    with open(ctrl, "w") as f:
        f.write(text.replace("#includeFunc singleGraph", ""))
    caselib.run(case, "blockMesh")
    return case


def main():
    quick = "--quick" in sys.argv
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

    lines = ["# Benchmark: granular sedimentation column (50 cells)", "",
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
    os.makedirs(caselib.RESULTS, exist_ok=True)
    with open(os.path.join(caselib.RESULTS, "benchmark.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(os.path.join(caselib.RESULTS, "benchmark.json"), "w") as f:
        json.dump({"parcels": rows, "grid": grid}, f, indent=1)
    print("\n".join(lines))


if __name__ == "__main__":
    main()
