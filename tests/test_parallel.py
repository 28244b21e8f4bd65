"""Parallel runs (decomposePar, mpirun -np 2 mppicDenseFoam -parallel,
reconstructPar) against serial runs of the same cases.

Every processor holds the whole column grid and the parcels of its cells;
parcel sums are added over the processors and every processor solves the
same grid system. Results differ from the serial run only by the order of
floating-point sums. Volume fractions: tolerance 1e-10, a hundred times
the differences seen (~1e-12). Parcel positions: 1e-8 m (1e-6 of a cell);
the round-off differences grow from 1e-13 m to about 1e-9 m over 30 s in the
compacting bed, where single parcels levitate on the bed top. Particle
number must be exact.
"""
import filecmp
import os

import numpy as np

import testlib
from testlib import check
import foamio

NP = "2"
MPIRUN = ["mpirun", "--oversubscribe", "-np", NP]

# Sets of one species with different nParticle, one of them with a size
# distribution: nParticle and radius held per parcel. Cut at 0.75 m, each
# processor starts with one set only (its own parcels share one value) and
# receives the other set's parcels as the slug settles
STORED = """
cloudName       particles;
rho             1000;
species { particles { radius 1e-3; } }
drag { type ORourke; ReynoldsTerm false; }
solidsStress { type HarrisCrighton; Ps 5; alphaPacked 0.7; }
injection
{
    lower { species particles; nParcels 250; start 0.5; end 0.75;
            nParticle 47746; }
    upper { species particles; nParcels 500; start 0.75; end 1;
            nParticle 23873; %s}
}
"""

BINARY = """
cloudName       particles;
rho             1000;
species { small { radius 1e-3; } large { radius 2e-3; } }
drag { type ORourke; ReynoldsTerm false; }
solidsStress { type HarrisCrighton; Ps 5; alphaPacked 0.7; }
injection
{
    small { species small; nParcels 250; start 0.5; end 1; nParticle 47760; }
    large { species large; nParcels 250; start 0.5; end 1; nParticle 5970; }
}
"""


def header(cls, obj):
    return ("FoamFile { version 2.0; format ascii; class %s; object %s; }\n"
            % (cls, obj))


def prepare(name, endTime, cloud=None, cut=None, dt=None):
    case = testlib.copy_case("granularSedimentation", name)
    times = {"endTime": endTime, "writeInterval": 5}
    if dt:
        times["deltaT"] = dt
    testlib.set_entries(os.path.join(case, "system", "controlDict"), times)
    if cloud:
        with open(os.path.join(case, "constant", "cloudProperties"), "w") as f:
            f.write(header("dictionary", "cloudProperties") + cloud)
    testlib.run(case, "blockMesh")
    if cut is not None:
        # manual decomposition: cells below the cut on processor 1
        n = 50
        xc = (np.arange(n) + 0.5)/n   # blockMesh numbers cells along y
        with open(os.path.join(case, "constant", "cellDecomposition"), "w") as f:
            f.write(header("labelList", "cellDecomposition"))
            f.write("%d\n(\n%s\n)\n" % (n, "\n".join(
                "1" if xi < cut else "0" for xi in xc)))
        with open(os.path.join(case, "system", "decomposeParDict"), "w") as f:
            f.write(header("dictionary", "decomposeParDict")
                    + 'numberOfSubdomains 2;\nmethod manual;\n'
                    'coeffs { dataFile "cellDecomposition"; }\n')
    return case


def run_serial(case):
    testlib.run(case, "mppicDenseFoam")


def run_parallel(case, log="log.parallel"):
    testlib.run(case, "decomposePar", "-force")
    testlib.run(case, *MPIRUN, "mppicDenseFoam", "-parallel", log=log)
    testlib.run(case, "reconstructPar")


def compare(name, serial, parallel, times, species=("alpha.particles",)):
    worstA = worstX = 0.0
    exact = True
    for t in times:
        td = str(t)
        for f in species:
            a = foamio.read_field(os.path.join(serial, td, f))
            b = foamio.read_field(os.path.join(parallel, td, f))
            worstA = max(worstA, np.abs(a - b).max())
        ps = foamio.parcels(serial, t)
        pp = foamio.parcels(parallel, t)
        xs, xp = np.sort(ps["axialPosition"]), np.sort(pp["axialPosition"])
        if xs.size != xp.size:
            exact = False
            worstX = np.inf
            continue
        worstX = max(worstX, np.abs(xs - xp).max())
        for k in ("nParticle", "d", "typeId"):
            exact = exact and ps[k].sum() == pp[k].sum() and \
                np.array_equal(np.sort(ps[k]), np.sort(pp[k]))
    check(name + ".fields", worstA < 1e-10,
          "(max |alpha serial - alpha parallel| %.2e over times %s)"
          % (worstA, times))
    check(name + ".parcels", worstX < 1e-8,
          "(max |x serial - x parallel| of sorted parcels %.2e)" % worstX)
    check(name + ".particleNumber", exact,
          "(same parcel count, and nParticle, d and typeId of the parcels,"
          " exactly)")


def main():
    # 1. granular sedimentation, the column cut in two halves
    s = prepare("parGranularSerial", 10)
    p = prepare("parGranularSimple", 10)
    run_serial(s)
    run_parallel(p)
    compare("parallel.granularSimple", s, p, [5, 10])

    # 2. a cut through the dense bed (at 0.09 m) to 30 s, when it has formed
    s30 = prepare("parBedSerial", 30)
    p30 = prepare("parBedCut", 30, cut=0.09)
    run_serial(s30)
    run_parallel(p30)
    compare("parallel.cutThroughBed", s30, p30, [10, 20, 30])

    # 3. binary separation (two species)
    sb = prepare("parBinarySerial", 5, cloud=BINARY, dt=5e-4)
    pb = prepare("parBinary", 5, cloud=BINARY, dt=5e-4)
    run_serial(sb)
    run_parallel(pb)
    compare("parallel.binary", sb, pb, [5],
            species=("alpha.particles", "alpha.small", "alpha.large"))

    # 4. restart in parallel: 0-5 s then 5-10 s equals 0-10 s, bitwise
    r = prepare("parRestart", 5)
    testlib.run(r, "decomposePar", "-force")
    testlib.run(r, *MPIRUN, "mppicDenseFoam", "-parallel", log="log.part1")
    testlib.set_entries(os.path.join(r, "system", "controlDict"),
                        {"endTime": 10})
    testlib.run(r, *MPIRUN, "mppicDenseFoam", "-parallel", log="log.part2")
    same = all(
        filecmp.cmp(os.path.join(p, "processor%d" % i, "10", f),
                    os.path.join(r, "processor%d" % i, "10", f), shallow=False)
        for i in range(2)
        for f in ("alpha.particles", "alphaRhoUf.air",
                  "lagrangian/particles/axialPosition"))
    check("parallel.restart", same,
          "(processor fields and parcels at 10 s of 0-5-10 s equal 0-10 s)")

    # 5. nParticle per parcel (the fused pass), and radius too (the drag per
    # parcel in the vector kernels),
    # with parcels moving between processors
    for tag, extra in (("number", ""),
                       ("radius", "radiusRange (8e-4 1.2e-3); ")):
        cloud = STORED % extra
        s5 = prepare("parStored_%s_serial" % tag, 10, cloud=cloud)
        p5 = prepare("parStored_%s" % tag, 10, cloud=cloud, cut=0.75)
        run_serial(s5)
        run_parallel(p5)
        log = open(os.path.join(p5, "log.parallel")).read()
        stored = "nParticle per parcel, radius per %s" % (
            "parcel" if extra else "species")
        check("parallel.stored_%s.log" % tag, stored in log,
              "(the log names the storage: %s)" % stored)
        compare("parallel.stored_%s" % tag, s5, p5, [5, 10])

    # 6. the reconstructed case converts with foamToVTK
    testlib.run(p, "foamToVTK", "-time", "10")
    vtp = os.path.join(p, "VTK", "lagrangian", "particles")
    check("parallel.foamToVTK", os.path.isdir(vtp) and any(
        f.endswith(".vtp") for f in os.listdir(vtp)), "(parcels in VTK)")
    testlib.finish()


if __name__ == "__main__":
    main()
