"""Bad input: each malformed dictionary a user can plausibly write stops
mppicDenseFoam with a FOAM FATAL (IO) ERROR that names the file and the
keyword (and the bad value where there is one), exits non-zero, and leaves
the existing time directories as they were.
"""
import hashlib
import os
import re
import shutil

import testlib
from testlib import check

BASE = "dispersedSlug"


def digest(case):
    """Checksum of every file in the case's time directories."""
    h = hashlib.sha1()
    for t in sorted(d for d in os.listdir(case) if re.match(r"^[0-9.e+-]+$", d)):
        for root, _, files in sorted(os.walk(os.path.join(case, t))):
            for f in sorted(files):
                with open(os.path.join(root, f), "rb") as fh:
                    h.update(f.encode() + fh.read())
    return h.hexdigest()


def edit(case, rel, old, new):
    path = os.path.join(case, rel)
    with open(path) as f:
        text = f.read()
    if old not in text:
        raise KeyError("%r not in %s" % (old, path))
    with open(path, "w") as f:
        f.write(text.replace(old, new, 1))


CP = "constant/cloudProperties"
GP = "constant/gasProperties"

# name, file, old text, new text, words the message must contain
CASES = [
    ("missingKeyword", CP, "rho             1000;", "", ["cloudProperties", "rho"]),
    ("wrongType", CP, "rho             1000;", "rho heavy;", ["cloudProperties", "rho"]),
    ("negativeDensity", CP, "rho             1000;", "rho -1000;", ["cloudProperties", "rho", "-1000"]),
    ("zeroRadius", CP, "radius 1e-3;", "radius 0;", ["cloudProperties", "radius", "0"]),
    ("negativeNParticle", CP, "alpha       5.22e-4;", "nParticle -5;", ["cloudProperties", "nParticle", "-5"]),
    ("unknownDrag", CP, "type            ORourke;", "type SchillerNaumann;", ["cloudProperties", "SchillerNaumann", "ORourke"]),
    ("unknownStress", CP, "type            none;", "type Lun;", ["cloudProperties", "Lun", "HarrisCrighton"]),
    ("unknownEquationOfState", GP, "type        adiabaticPerfectGas;", "type idealGas;", ["gasProperties", "idealGas", "adiabaticPerfectGas"]),
    ("unknownSpecies", CP, "species     particles;", "species sand;", ["cloudProperties", "sand", "particles"]),
    ("speciesNotDict", CP, "particles { radius 1e-3; }", "particles 1e-3;", ["cloudProperties", "particles"]),
    ("parcelsBelowDomain", CP, "start       0.5;", "start -0.5;", ["cloudProperties", "start", "-0.5"]),
    ("parcelsAboveDomain", CP, "end         1.0;", "end 2;", ["cloudProperties", "end", "2"]),
    ("endBelowStart", CP, "end         1.0;", "end 0.4;", ["cloudProperties", "end", "0.4"]),
    ("zeroParcels", CP, "nParcels    200;", "nParcels 0;", ["cloudProperties", "nParcels", "0"]),
    ("alphaAboveOne", CP, "alpha       5.22e-4;", "alpha 1.5;", ["cloudProperties", "alpha", "1.5"]),
    ("missingGasViscosity", GP, "mu              2e-2;", "", ["gasProperties", "mu"]),
    ("negativePRef", GP, "pRef        1e5;", "pRef -1e5;", ["gasProperties", "pRef", "-100000"]),
    ("dragInVacuum", GP, "type        adiabaticPerfectGas;", "type none;", ["cloudProperties", "drag", "ORourke"]),
    ("restitutionAboveOne", CP, "rho             1000;", "rho 1000; restitution 1.5;", ["cloudProperties", "restitution", "1.5"]),
    ("unknownStressInterpolation", CP, "rho             1000;", "rho 1000; stressInterpolation smooth;", ["cloudProperties", "stressInterpolation", "smooth", "sparse"]),
    ("fusedParcelPassNotBool", CP, "rho             1000;", "rho 1000; fusedParcelPass often;", ["cloudProperties", "fusedParcelPass", "often"]),
    ("packingOutOfRange", CP, "solidsStress\n{\n    type            none;\n}",
     "solidsStress { type HarrisCrighton; Ps 5; alphaPacked 1.2; }", ["cloudProperties", "alphaPacked", "1.2"]),
    ("zeroPs", CP, "solidsStress\n{\n    type            none;\n}",
     "solidsStress { type HarrisCrighton; Ps 0; alphaPacked 0.7; }", ["cloudProperties", "Ps", "0"]),
    ("initialPackingTooHigh", CP, "solidsStress\n{\n    type            none;\n}",
     "solidsStress { type HarrisCrighton; Ps 5; alphaPacked 0.7; }",
     ["cloudProperties", "alphaPacked", "0.7"], ("alpha       5.22e-4;", "alpha 0.75;")),
]


def expect_failure(name, case, words, before=None):
    rc, out = testlib.run(case, "mppicDenseFoam", log="log." + name,
                          check_rc=False)
    fatal = "FOAM FATAL" in out
    missing = [w for w in words if w not in out]
    ok = rc != 0 and fatal and not missing
    detail = "(exit %d%s%s)" % (rc, "" if fatal else ", no FOAM FATAL",
                               ", message lacks %s" % missing if missing else "")
    if before is not None:
        intact = digest(case) == before
        ok = ok and intact
        detail += "" if intact else " time directories changed"
    check("badInput." + name, ok, detail)
    if not ok:
        print(out[-1500:])


def main():
    base = testlib.copy_case(BASE, "badInputBase")
    testlib.run(base, "blockMesh")
    # a written time to protect: the first 0.1 s of the slug
    testlib.set_entry(os.path.join(base, "system/controlDict"), "endTime", 0.1)
    testlib.set_entry(os.path.join(base, "system/controlDict"), "writeInterval", 0.05)
    testlib.run(base, "mppicDenseFoam")

    for name, rel, old, new, words, *more in CASES:
        case = os.path.join(testlib.SCRATCH, "badInput", name)
        shutil.rmtree(case, ignore_errors=True)
        shutil.copytree(base, case)
        # from scratch: no restart time, so the dictionaries are read
        for t in os.listdir(case):
            if re.match(r"^[0-9.]+$", t):
                shutil.rmtree(os.path.join(case, t))
        edit(case, rel, old, new)
        for o, n in more:
            edit(case, rel, o, n)
        expect_failure(name, case, words)

    # 2D mesh: two cells across
    case = os.path.join(testlib.SCRATCH, "badInput", "mesh2D")
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(base, case)
    for t in os.listdir(case):
        if re.match(r"^[0-9.]+$", t):
            shutil.rmtree(os.path.join(case, t))
    edit(case, "system/blockMeshDict", "(1 $nCells 1)", "(2 $nCells 1)")
    testlib.run(case, "blockMesh")
    expect_failure("mesh2D", case, ["polyMesh", "1D column"])

    # Truncated restart file: the latest time's parcel velocities lose
    # entries; the run must stop and leave every time directory intact
    case = os.path.join(testlib.SCRATCH, "badInput", "truncatedRestart")
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(base, case)
    testlib.set_entry(os.path.join(case, "system/controlDict"), "endTime", 0.2)
    u = os.path.join(case, "0.1", "lagrangian", "particles", "U")
    with open(u) as f:
        text = f.read()
    with open(u, "w") as f:
        f.write(text[: len(text)//2])
    expect_failure("truncatedRestart", case, ["0.1", "U"], digest(case))

    # Restart file with a different parcel count
    case = os.path.join(testlib.SCRATCH, "badInput", "inconsistentRestart")
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(base, case)
    testlib.set_entry(os.path.join(case, "system/controlDict"), "endTime", 0.2)
    d = os.path.join(case, "0.1", "lagrangian", "particles", "d")
    with open(d) as f:
        text = f.read()
    # drop the last parcel: a well-formed list of 199 beside lists of 200
    head, body = text.split("\n200\n(\n", 1)
    entries, tail = body.split("\n)", 1)
    entries = entries.split("\n")[:-1]
    with open(d, "w") as f:
        f.write(head + "\n199\n(\n" + "\n".join(entries) + "\n)" + tail)
    expect_failure("inconsistentRestart", case, ["0.1", "d", "199"], digest(case))

    testlib.finish()


if __name__ == "__main__":
    main()
