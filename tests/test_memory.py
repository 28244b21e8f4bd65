"""Memory a parcel takes: the slope of the solver's peak resident set over
the number of parcels (granular sedimentation, 2e5 and 1.2e6 parcels at
theta 0.2, two steps, binary writes of the initial state only):

- one radius and one nParticle per species: at most 24 bytes a parcel
  (x and v, 8 bytes each, and a 2-byte species index: 18), and the log
  names that storage;
- sets of one species with different nParticle: nParticle per parcel (26
  bytes), and with radiusRange the radius too and the drag per parcel,
  whose D the sums keep for the move (38);
- one set with dragVoidFraction interpolated (the drag per parcel without
  the Re term, one radius a species): the move forms D again, none is
  kept (18 bytes);
- in each case the slope within 1 byte of the figure the log names (the
  arrays are the only memory that grows with the parcels: 17.9-18.1
  measured for 18).
"""
import os
import re
import subprocess

import testlib
from testlib import check

SIZES = (200000, 1200000)
SLUG = 500*47746.0      # particles of the tutorial's slug (theta 0.2)


def peak_rss(case, log):
    """Run mppicDenseFoam in case; (peak resident set [bytes], output)."""
    env = dict(os.environ, PWD=os.path.abspath(case))
    with open(os.path.join(case, log), "w") as f:
        p = subprocess.Popen(["mppicDenseFoam"], cwd=case, stdout=f,
                             stderr=subprocess.STDOUT, env=env)
        _, status, usage = os.wait4(p.pid, 0)
    with open(os.path.join(case, log)) as f:
        out = f.read()
    if status != 0:
        raise RuntimeError("mppicDenseFoam failed in %s:\n%s"
                           % (case, out[-3000:]))
    return usage.ru_maxrss*1024, out


def prepare(name, n, sets, cloud=None):
    """Granular sedimentation with n parcels in the given sets (and the
    cloudProperties entries cloud)."""
    case = testlib.copy_case("granularSedimentation", name)
    testlib.paper_coupling(case)
    ctrl = os.path.join(case, "system", "controlDict")
    with open(ctrl) as f:
        text = f.read()
    with open(ctrl, "w") as f:
        f.write(text.replace("#includeFunc singleGraph", ""))
    for key, value in (("deltaT", "2e-3"), ("endTime", "4e-3"),
                       ("writeControl", "timeStep"),
                       ("writeInterval", "1000"),
                       ("writeFormat", "binary")):
        testlib.set_entry(ctrl, key, value)
    cp = os.path.join(case, "constant", "cloudProperties")
    with open(cp) as f:
        text = f.read()
    text = re.sub(r"(?ms)^injection\s*\{.*?^\}",
                  "injection\n{\n%s}" % sets(n), text)
    with open(cp, "w") as f:
        f.write(text)
    if cloud:
        testlib.add_entries(cp, cloud)
    testlib.run(case, "blockMesh")
    return case


def one_set(n):
    return ("    slug { species particles; nParcels %d; start 0.5; end 1;"
            " nParticle %.17g; }\n" % (n, SLUG/n))


def two_sets(extra):
    def sets(n):
        # a third of the parcels below 0.75 m, twice the particles each
        return ("    lower { species particles; nParcels %d; start 0.5;"
                " end 0.75; nParticle %.17g; }\n"
                "    upper { species particles; nParcels %d; start 0.75;"
                " end 1; nParticle %.17g; %s}\n"
                % (n//3, SLUG/2/(n//3), n - n//3, SLUG/2/(n - n//3), extra))
    return sets


def main():
    interpolated = {"dragVoidFraction": "interpolated"}
    cases = (("uniform", one_set, None, 18, "nParticle per species, radius"
              " per species"),
             ("number", two_sets(""), None, 26, "nParticle per parcel,"
              " radius per species"),
             ("radius", two_sets("radiusRange (8e-4 1.2e-3); "), None, 38,
              "nParticle per parcel, radius per parcel, the drag kept for"
              " the move"),
             ("interpolated", one_set, interpolated, 18, "nParticle per"
              " species, radius per species"))
    for tag, sets, cloud, stored, words in cases:
        rss, logs = [], []
        for n in SIZES:
            case = prepare("memory_%s_%d" % (tag, n), n, sets, cloud)
            r, out = peak_rss(case, "log.mppicDenseFoam")
            rss.append(r)
            logs.append(out)
        slope = (rss[1] - rss[0])/(SIZES[1] - SIZES[0])
        expected = "Parcel storage: %d bytes a parcel (%s)" % (stored, words)
        check("memory.%s.log" % tag, all(expected in o for o in logs),
              "(the log says '%s')" % expected)
        if cloud:
            perParcel = "Parcel pass: fused kernels, drag per parcel"
            check("memory.%s.pass" % tag, all(perParcel in o for o in logs),
                  "(the log says '%s')" % perParcel)
        check("memory.%s.slope" % tag, abs(slope - stored) <= 1
              and (stored > 18 or slope <= 24),
              "(peak RSS %.1f and %.1f MB at %d and %d parcels: %.2f bytes"
              " a parcel, %d stored%s)"
              % (rss[0]/2**20, rss[1]/2**20, SIZES[0], SIZES[1], slope,
                 stored, "; at most 24" if stored == 18 else ""))
    testlib.finish()


if __name__ == "__main__":
    main()
