"""What the tests of a stress coupling (tests/test_filteredStress.py,
test_conservativeStress.py) run alike: the stability matrix's runs and
checks under a name prefix, the 1 mm level of a static bed, a 2 s run of
problem 8, its exact restart and its two-processor run against serial."""
import filecmp
import os
import shutil

import numpy as np

import testlib
from testlib import check
import foamio
import stability


class Coupling:
    """The runs of one coupling: check names start with prefix, cases go
    to root, cloud is the cloudProperties entries of the coupling."""

    def __init__(self, prefix, root, cloud):
        self.prefix, self.root, self.cloud = prefix, root, cloud

    def run(self, spec):
        res = stability.run_one(spec, root=self.root)
        ok = res["rc"] == 0 and res["outcome"] == "holds"
        check("%s.%s.runs" % (self.prefix, spec["name"]), ok, res["outcome"])
        return res

    def analytic(self, res, name):
        for a in res["analytic"]:
            check("%s.%s.%s" % (self.prefix, name, a["label"]), a["ok"],
                  a["text"])

    def two_seconds(self, name, cloud=None, **kw):
        spec = stability.base_spec(name=name, endTime=2, writeInterval=1,
                                   cloud=self.cloud if cloud is None
                                   else cloud, **kw)
        case = stability.make_case(spec, root=self.root)
        rc, _, _ = stability.run_solver(case)
        check("%s.%s.runs" % (self.prefix, name), rc == 0, "(exit %d)" % rc)
        return case, spec

    def same_theta(self, name, a_case, b_case, tol=1e-12):
        """theta at 1 and 2 s of two 2 s runs within tol."""
        for t in (1, 2):
            a = foamio.profile(a_case, t)[1]
            b = foamio.profile(b_case, t)[1]
            d = float(np.max(np.abs(a - b)))
            check("%s.%s.theta(%gs)" % (self.prefix, name, t), d <= tol,
                  "max |dtheta| %.3g (tol %g)" % (d, tol))

    def restart(self):
        """2 s restarted from 1 s: theta, positions and velocities at 2 s
        byte-identical to the uninterrupted run's."""
        ref, _ = self.two_seconds("restartRef")
        case = os.path.join(self.root, "restart")
        shutil.rmtree(case, ignore_errors=True)
        shutil.copytree(ref, case, ignore=shutil.ignore_patterns("2", "log.*"))
        rc, _, _ = stability.run_solver(case)
        check("%s.restart.runs" % self.prefix, rc == 0, "(exit %d)" % rc)
        for rel in ("alpha.particles", "lagrangian/particles/positions",
                    "lagrangian/particles/U"):
            a, b = os.path.join(ref, "2", rel), os.path.join(case, "2", rel)
            same = os.path.exists(b) and filecmp.cmp(a, b, shallow=False)
            check("%s.restart.%s" % (self.prefix, rel.split("/")[-1]), same,
                  "byte-identical at 2 s after a restart at 1 s")

    def parallel(self, entries):
        """2 s of the granularSedimentation tutorial with the
        cloudProperties text entries added, on two processors (the slug
        split at 0.75 m) against serial: theta within 1e-12."""
        import test_parallel
        with open(os.path.join(testlib.ROOT, "tutorials",
                               "granularSedimentation", "constant",
                               "cloudProperties")) as f:
            text = f.read()
        cloud = text[text.index("}") + 1:] + "\n" + entries
        name = self.prefix
        serial = test_parallel.prepare(name + "Serial", 2, cloud=cloud,
                                       cut=0.75)
        par = test_parallel.prepare(name + "Parallel", 2, cloud=cloud,
                                    cut=0.75)
        for case in (serial, par):
            testlib.set_entries(os.path.join(case, "system", "controlDict"),
                                {"writeInterval": 1})
        test_parallel.run_serial(serial)
        test_parallel.run_parallel(par)
        a = foamio.profile(serial, 2)[1]
        b = foamio.profile(par, 2)[1]
        d = float(np.max(np.abs(a - b)))
        check("%s.parallel.theta(2s)" % self.prefix, d <= 1e-12,
              "max |dtheta| %.3g against serial, the slug split at 0.75 m "
              "(tol 1e-12)" % d)


def level_within_mm(case, spec):
    """The theta = 0.35 level within 1 mm of the hat-sampled profile's."""
    out = stability.static_bed(case, spec)
    for o in out:
        if o["label"] == "level0.35" and o["ours"] is not None:
            o["ok"] = bool(abs(o["ours"] - o["ref"]) <= 1e-3)
            o["text"] = "level0.35 %.5g vs %.5g m (tol 1 mm)" % (
                o["ours"], o["ref"])
    return out


def fine1600(coupling):
    """Problem 8 on 1600 cells (16000 parcels, 1 s): std theta over the
    slab at 1 s (0.62-0.85 m) at most 0.02."""
    n = 16000
    spec = stability.base_spec(
        name="fine1600", cells=1600, endTime=1, writeInterval=0.25,
        cloud=coupling.cloud,
        injection=[{"species": "particles", "nParcels": n, "start": 0.5,
                    "end": 1.0, "nParticle": 47746.0*500/n}],
        checks=[lambda c, s: stability.smooth_slug(c, s, tol=0.02)])
    coupling.analytic(coupling.run(spec), "fine1600")
