"""The face stress force's uncoupled cells are reported, not silent.

With the paper's force (stressInterpolation face) an empty segment between
two occupied ones leaves its two cells uncoupled. The solver warns at each
write when such a gap carries a stress jump of more than a tenth of the
weight it would hold (mppicColumn::stressGaps), five or more of them (one
to a few are single parcels levitating above a bed top, a known artefact,
doc/scheme.md 7.2):
- Ps = 500 (granular sedimentation, 500 parcels, 60 s): the bed rests on a
  saw-tooth stress, wall theta 0.31 against the static bed's 0.44; the
  warning is in the log; with stressInterpolation sparse the bed is the
  static one (wall theta within 1%: 10 parcels per cell) and no warning;
- 1600 cells, 16000 parcels, 1 s: the warning at every write;
- the paper's problem 8 (Ps = 5, 60 s, written every second) gives no
  warning.
"""
import os

import testlib
from testlib import check, set_entries, add_entries
import foamio
import stability

WARNING = "empty segment(s) between occupied ones carry a solids-stress jump"


def run(name, ps=5, n=500, cells=50, end=60.0, write=10.0, force="face"):
    case = testlib.copy_case("granularSedimentation", "gaps_" + name)
    set_entries(os.path.join(case, "system", "blockMeshDict"),
                {"nCells": cells})
    cp = os.path.join(case, "constant", "cloudProperties")
    set_entries(cp, {"solidsStress/Ps": ps, "injection/slug/nParcels": n,
                     "injection/slug/nParticle": 47746.0*500/n})
    add_entries(cp, {"stressInterpolation": force})
    set_entries(os.path.join(case, "system", "controlDict"),
                {"endTime": end, "writeInterval": write})
    testlib.run(case, "blockMesh")
    rc, out = testlib.run(case, "mppicDenseFoam")
    return case, out.count(WARNING)


def main():
    case, n = run("Ps500_face", ps=500)
    x, a = foamio.profile(case, 60)
    # the wall cell of the static bed at Ps 500 (validation/stability.py:
    # the stress balance [7] sampled by the solver's hat weights)
    wall_ref = stability.hat_sampled(
        case, lambda z: stability.bed_profile(z, 0.1, 500, 0.7))[1][0]
    check("stressGaps.Ps500.face.warned", n > 0,
          "(%d warning(s); wall theta %.4f, static bed %.4f)"
          % (n, a[0], wall_ref))
    case, n = run("Ps500_sparse", ps=500, force="sparse")
    x, a = foamio.profile(case, 60)
    check("stressGaps.Ps500.sparse.bed", abs(a[0]/wall_ref - 1) < 0.01,
          "(wall theta %.4f vs %.4f, tol 1%%)" % (a[0], wall_ref))
    check("stressGaps.Ps500.sparse.silent", n == 0, "(%d warning(s))" % n)
    case, n = run("fine1600_face", cells=1600, n=16000, end=1.0, write=0.25)
    writes = len(foamio.times(case)) - 1
    check("stressGaps.fine1600.face.warned", n == writes,
          "(%d warning(s) at %d writes)" % (n, writes))
    case, n = run("problem8", write=1.0)
    check("stressGaps.problem8.silent", n == 0, "(%d warning(s))" % n)
    testlib.finish()


if __name__ == "__main__":
    main()
