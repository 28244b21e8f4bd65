"""Bad input: each malformed dictionary a user can plausibly write stops
mppicDenseFoam with a FOAM FATAL IO ERROR, exits non-zero and leaves the
existing time directories as they were. The error is read from its own
lines, not from anywhere in the log: its "file:" line must name the file
and the dictionary in it, its message lines the keyword, the offending
value (a token that is not a bound of the rule the message states) and,
for a misspelt keyword or an unknown name, the accepted ones.

Input that only looks unusual must still run, to the same results as the
tutorial: #include, $ expansions with #remove, #inputMode, and the forms of
a Function1 entry.
"""
import hashlib
import os
import re
import shutil

import testlib
from testlib import check

BASE = "dispersedSlug"
CP = "constant/cloudProperties"
GP = "constant/gasProperties"
NO_STRESS = "solidsStress\n{\n    type            none;\n}"
SLUG_ALPHA = "alpha       5.22e-4;"
DAMPING = "\ndamping\n{\n    type relaxation;\n    timeScale { %s }\n}"
EOS = ("equationOfState\n{\n    type        adiabaticPerfectGas;\n"
       "    pRef        1e5;\n    rhoRef      1;\n    gamma       1.4;\n}")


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


def bad(name, rel, edits, scope="", keyword=None, values=(), valid=(),
        text=(), line=None, invalid=(), errfile=None):
    """A bad-input case: edits [(old, new)] of rel, and what the error
    names: on its "file:" line errfile (default rel) and scope, the
    dictionary in it ("" the top level); keyword, on the message lines (or,
    for OpenFOAM's own token errors, as the last word of scope); values,
    each on the keyword's line; valid, names of a list the message gives
    (the accepted ones), where invalid are not; text, phrases of the
    message; line, the keyword whose line in rel the "file:" line gives."""
    return dict(name=name, rel=rel, edits=edits, scope=scope,
                keyword=keyword, values=values, valid=valid, text=text,
                line=line, invalid=invalid, errfile=errfile or rel)


def misspelt(name, rel, old, new, scope, wrong, right):
    """A keyword a dictionary does not take: the error names it and its
    line, and lists the right ones, not it, as the accepted keywords."""
    return bad(name, rel, [(old, new)], scope, wrong, valid=right,
               invalid=[wrong], text=["Unknown keyword"], line=wrong)


CASES = [
    bad("missingKeyword", CP, [("rho             1000;", "")],
        keyword="rho", text=["not found"]),
    bad("wrongType", CP, [("rho             1000;", "rho heavy;")],
        scope="rho", keyword="rho", values=["heavy"]),
    bad("negativeDensity", CP, [("rho             1000;", "rho -1000;")],
        keyword="rho", values=[-1000]),
    bad("zeroRadius", CP, [("radius 1e-3;", "radius 0;")],
        scope="species.particles", keyword="radius", values=[0]),
    bad("negativeNParticle", CP, [(SLUG_ALPHA, "nParticle -5;")],
        scope="injection.slug", keyword="nParticle", values=[-5]),
    bad("unknownDrag", CP, [("type            ORourke;",
                             "type SchillerNaumann;")],
        scope="drag", keyword="type", values=["SchillerNaumann"],
        valid=["ORourke", "Stokes", "constant", "none"]),
    bad("unknownStress", CP, [("type            none;", "type Lun;")],
        scope="solidsStress", keyword="type", values=["Lun"],
        valid=["HarrisCrighton", "none"]),
    bad("unknownDamping", CP, [(NO_STRESS, NO_STRESS
                                + "\ndamping\n{\n    type Relaxation;\n}")],
        scope="damping", keyword="type", values=["Relaxation"],
        valid=["none", "relaxation"]),
    bad("unknownTimeScale", CP, [(NO_STRESS, NO_STRESS + DAMPING
                                  % "type equilibirum;")],
        scope="damping.timeScale", keyword="type", values=["equilibirum"],
        valid=["equilibrium", "nonEquilibrium", "isotropic"]),
    bad("particleRestitutionAboveOne", CP,
        [(NO_STRESS, NO_STRESS + DAMPING % "type nonEquilibrium; e 1.5;")],
        scope="damping.timeScale", keyword="e", values=[1.5]),
    bad("negativeParticleRestitution", CP,
        [(NO_STRESS, NO_STRESS + DAMPING % "type equilibrium; e -0.2;")],
        scope="damping.timeScale", keyword="e", values=[-0.2]),
    bad("unknownEquationOfState", GP, [("type        adiabaticPerfectGas;",
                                        "type idealGas;")],
        scope="equationOfState", keyword="type", values=["idealGas"],
        valid=["adiabaticPerfectGas", "none"]),
    bad("unknownSpecies", CP, [("species     particles;", "species sand;")],
        scope="injection.slug", keyword="species", values=["sand"],
        valid=["particles"]),
    bad("speciesNotDict", CP, [("particles { radius 1e-3; }",
                                "particles 1e-3;")],
        scope="species", keyword="particles", text=["not a dictionary"]),
    # one species more than a parcel's 2-byte species index holds
    bad("tooManySpecies", CP, [("particles { radius 1e-3; }",
                                "particles { radius 1e-3; }\n" + "".join(
                                    "    s%d { radius 1e-3; }\n" % i
                                    for i in range(65536)))],
        scope="species", keyword="species", values=[65537],
        text=["at most 65536"]),
    bad("parcelsBelowDomain", CP, [("start       0.5;", "start -0.5;")],
        scope="injection.slug", keyword="start", values=[-0.5]),
    bad("parcelsAboveDomain", CP, [("end         1.0;", "end 2;")],
        scope="injection.slug", keyword="end", values=[2]),
    bad("endBelowStart", CP, [("end         1.0;", "end 0.4;")],
        scope="injection.slug", keyword="end", values=[0.4]),
    bad("zeroParcels", CP, [("nParcels    200;", "nParcels 0;")],
        scope="injection.slug", keyword="nParcels", values=[0]),
    bad("alphaAboveOne", CP, [(SLUG_ALPHA, "alpha 1.5;")],
        scope="injection.slug", keyword="alpha", values=[1.5]),
    bad("missingGasViscosity", GP, [("mu              2e-2;", "")],
        keyword="mu", text=["not found"]),
    bad("zeroGasViscosity", GP, [("mu              2e-2;", "mu 0;")],
        keyword="mu", values=[0]),
    bad("negativePRef", GP, [("pRef        1e5;", "pRef -1e5;")],
        scope="equationOfState", keyword="pRef", values=[-1e5]),
    bad("gammaBelowOne", GP, [("gamma       1.4;", "gamma 0.5;")],
        scope="equationOfState", keyword="gamma", values=[0.5]),
    bad("dragInVacuum", GP, [(EOS, "equationOfState { type none; }")],
        errfile=CP, scope="drag", keyword="equationOfState",
        values=["ORourke", "none"], text=["needs a gas"]),
    bad("negativeConstantDrag", CP, [("type            ORourke;\n"
                                      "    ReynoldsTerm    false;",
                                      "type constant; D -1;")],
        scope="drag", keyword="D", values=[-1]),
    bad("negativeEpsExponent", CP, [("ReynoldsTerm    false;",
                                     "ReynoldsTerm false; epsExponent -1;")],
        scope="drag", keyword="epsExponent", values=[-1]),
    bad("ReynoldsTermNotBool", CP, [("ReynoldsTerm    false;",
                                     "ReynoldsTerm sometimes;")],
        scope="drag.ReynoldsTerm", keyword="ReynoldsTerm",
        values=["sometimes"]),
    bad("restitutionAboveOne", CP, [("rho             1000;",
                                     "rho 1000; restitution 1.5;")],
        keyword="restitution", values=[1.5]),
    bad("negativePackingTolerance", CP, [("rho             1000;",
                                          "rho 1000; packingTolerance -0.1;")],
        keyword="packingTolerance", values=[-0.1]),
    bad("negativeSortInterval", CP, [("rho             1000;",
                                      "rho 1000; sortInterval -1;")],
        keyword="sortInterval", values=[-1], text=["integer"]),
    bad("tooManyStressIterations", CP, [("rho             1000;",
                                         "rho 1000; stressIterations 1000;")],
        keyword="stressIterations", values=[1000], text=["integer"]),
    bad("unknownStressInterpolation", CP, [("rho             1000;",
                                            "rho 1000; stressInterpolation smooth;")],
        keyword="stressInterpolation", values=["smooth"],
        valid=["face", "sparse", "linear", "filtered", "conservative"]),
    bad("filterResponseOutOfRange", CP,
        [("rho             1000;", "rho 1000; stressInterpolation filtered;"
          " filteredCoeffs { filterResponse 1.5; }")],
        scope="filteredCoeffs", keyword="filterResponse", values=[1.5]),
    bad("negativeSelfForceCap", CP,
        [("rho             1000;", "rho 1000; stressInterpolation filtered;"
          " filteredCoeffs { selfForceCap -1; }")],
        scope="filteredCoeffs", keyword="selfForceCap", values=[-1]),
    bad("narrowWeightOutOfRange", CP,
        [("rho             1000;", "rho 1000; stressInterpolation conservative;"
          " conservativeCoeffs { narrowWeight 2; }")],
        scope="conservativeCoeffs", keyword="narrowWeight", values=[2]),
    bad("denseAboveBelowDiluteBelow", CP,
        [("rho             1000;", "rho 1000; stressInterpolation conservative;"
          " conservativeCoeffs { diluteBelow 0.1; denseAbove 0.05; }")],
        scope="conservativeCoeffs", keyword="denseAbove", values=[0.05]),
    bad("unknownDragVoidFraction", CP, [("rho             1000;",
                                         "rho 1000; dragVoidFraction centred;")],
        keyword="dragVoidFraction", values=["centred"],
        valid=["upwind", "interpolated"]),
    bad("fusedParcelPassNotBool", CP, [("rho             1000;",
                                        "rho 1000; fusedParcelPass often;")],
        scope="fusedParcelPass", keyword="fusedParcelPass", values=["often"]),
    bad("packingOutOfRange", CP, [(NO_STRESS, "solidsStress { type HarrisCrighton;"
                                   " Ps 5; alphaPacked 1.2; }")],
        scope="solidsStress", keyword="alphaPacked", values=[1.2]),
    bad("zeroPs", CP, [(NO_STRESS, "solidsStress { type HarrisCrighton;"
                        " Ps 0; alphaPacked 0.7; }")],
        scope="solidsStress", keyword="Ps", values=[0]),
    bad("limitFractionOutOfRange", CP, [(NO_STRESS, "solidsStress { type"
                                         " HarrisCrighton; Ps 5; alphaPacked"
                                         " 0.7; limitFraction 0.5; }")],
        scope="solidsStress", keyword="limitFraction", values=[0.5]),
    bad("initialPackingTooHigh", CP, [(NO_STRESS, "solidsStress { type"
                                       " HarrisCrighton; Ps 5; alphaPacked"
                                       " 0.7; }"),
                                      (SLUG_ALPHA, "alpha 0.75;")],
        keyword="alphaPacked", values=[0.75, 0.7]),
    bad("radiusRangeReversed", CP, [(SLUG_ALPHA, SLUG_ALPHA + " radiusRange"
                                     " (2e-3 1e-3);")],
        scope="injection.slug", keyword="radiusRange", values=[0.002, 0.001]),
    bad("nParticleAndAlpha", CP, [(SLUG_ALPHA, SLUG_ALPHA + " nParticle 10;")],
        scope="injection.slug", keyword="nParticle", text=["both", "alpha"]),

    # Integers: a non-integer is a bad value, never truncated
    bad("sortIntervalNotInteger", CP, [("rho             1000;",
                                        "rho 1000; sortInterval 2.5;")],
        keyword="sortInterval", values=[2.5], text=["integer"]),
    bad("stressIterationsNotInteger", CP, [("rho             1000;",
                                            "rho 1000; stressIterations 1.5;")],
        keyword="stressIterations", values=[1.5], text=["integer"]),
    bad("nParcelsNotInteger", CP, [("nParcels    200;", "nParcels 10.5;")],
        scope="injection.slug", keyword="nParcels", values=[10.5],
        text=["integer"]),

    # Keywords a dictionary does not take, at each level
    misspelt("misspeltCloudKeyword", CP, "rho             1000;",
             "rho 1000;\nstressInterpolaton linear;", "",
             "stressInterpolaton", ["stressInterpolation", "sortInterval"]),
    misspelt("misspeltFilteredCoeff", CP, "rho             1000;",
             "rho 1000;\nstressInterpolation filtered;\n"
             "filteredCoeffs { filterRespons 0.2; }", "filteredCoeffs",
             "filterRespons", ["filterResponse", "selfForceCap"]),
    misspelt("misspeltConservativeCoeff", CP, "rho             1000;",
             "rho 1000;\nstressInterpolation conservative;\n"
             "conservativeCoeffs { denseAbov 0.2; }", "conservativeCoeffs",
             "denseAbov", ["denseAbove", "diluteBelow"]),
    misspelt("misspeltSortInterval", CP, "rho             1000;",
             "rho 1000;\nsortIntervall 5;", "",
             "sortIntervall", ["sortInterval"]),
    misspelt("misspeltSpeciesKeyword", CP, "particles { radius 1e-3; }",
             "particles { raduis 1e-3; }", "species.particles",
             "raduis", ["radius"]),
    misspelt("misspeltDragKeyword", CP, "ReynoldsTerm    false;",
             "ReynoldTerm false;", "drag",
             "ReynoldTerm", ["type", "ReynoldsTerm", "epsExponent"]),
    misspelt("misspeltStressKeyword", CP, NO_STRESS,
             "solidsStress\n{\n    type HarrisCrighton; Ps 5;"
             " alphaPacked 0.7;\n    limitFracton 1e-3;\n}", "solidsStress",
             "limitFracton", ["type", "Ps", "alphaPacked", "limitFraction"]),
    misspelt("coefficientOfAnotherModel", CP, NO_STRESS,
             "solidsStress\n{\n    type none;\n    Ps 5;\n}", "solidsStress",
             "Ps", ["type"]),
    misspelt("coefficientOfNoDamping", CP, NO_STRESS,
             NO_STRESS + "\ndamping\n{\n    type none;\n    alphaPacked 0.6;\n}",
             "damping", "alphaPacked", ["type"]),
    misspelt("misspeltDampingKeyword", CP, NO_STRESS,
             NO_STRESS + "\ndamping\n{\n    type relaxation;\n"
             "    timescale { type isotropic; }\n}", "damping",
             "timescale", ["type", "timeScale"]),
    misspelt("alphaPackedInTimeScale", CP, NO_STRESS,
             NO_STRESS + DAMPING % "type nonEquilibrium; alphaPacked 0.6;",
             "damping.timeScale", "alphaPacked", ["type", "e"]),
    misspelt("misspeltInjectionKeyword", CP, SLUG_ALPHA,
             SLUG_ALPHA + "\n        velocty constant -0.1;", "injection.slug",
             "velocty", ["velocity", "nParcels"]),
    misspelt("coeffsWithoutFunction1", CP, SLUG_ALPHA,
             SLUG_ALPHA + "\n        velocityCoeffs { amplitude 0.1; }",
             "injection.slug", "velocityCoeffs", ["velocity"]),
    misspelt("misspeltGasKeyword", GP, "mu              2e-2;",
             "mu 2e-2;\ninitialVelocty constant 0.1;", "",
             "initialVelocty", ["initialVelocity", "mu"]),
    misspelt("misspeltEquationOfStateKeyword", GP, "gamma       1.4;",
             "gama 1.4;", "equationOfState",
             "gama", ["type", "pRef", "rhoRef", "gamma"]),
]
# Function1 coefficients beside the injection's own keywords: not taken
# for them, the error says where they go
CASES.append(dict(misspelt(
    "function1CoeffsInline", CP, SLUG_ALPHA,
    SLUG_ALPHA + "\n        velocity sine;\n        amplitude 0.01;"
    " frequency 0.5; scale 1; level 0;", "injection.slug", "amplitude",
    ["velocity"]), text=["Unknown keyword", "velocityCoeffs"]))


# Input that must run to the tutorial's results: name, file, edits, and
# files to add (name, text)
INCLUDED_DRAG = """FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    object      dragCoeffs;
}
type            ORourke;
ReynoldsTerm    false;
"""
SINE0 = "amplitude 0; frequency 0.5; scale 1; level 0;"
ACCEPTED = [
    # the default written out: no damping
    ("dampingNone", CP, [(NO_STRESS, NO_STRESS
                          + "\ndamping\n{\n    type none;\n}")], []),
    ("includeWithHeader", CP, [("drag\n{\n    type            ORourke;\n"
                                "    ReynoldsTerm    false;\n}",
                                "drag\n{\n    #include \"dragCoeffs\"\n}")],
     [("constant/dragCoeffs", INCLUDED_DRAG)]),
    ("variableRemoved", CP, [("rho             1000;",
                              "rSlug 1e-3;\nrho             1000;"),
                             ("particles { radius 1e-3; }",
                              "particles { radius $rSlug; }"),
                             ("injection\n{", "#remove rSlug\n\ninjection\n{")],
     []),
    ("inputModeProtect", CP, [("rho             1000;",
                               "rho 1000;\n#inputMode protect\nrho 2000;\n"
                               "#inputMode merge")], []),
    ("velocityNumber", CP, [(SLUG_ALPHA, SLUG_ALPHA + " velocity 0;")], []),
    ("velocityConstant", CP, [(SLUG_ALPHA, SLUG_ALPHA +
                               " velocity constant 0;")], []),
    ("velocityCoeffs", CP, [(SLUG_ALPHA, SLUG_ALPHA + " velocity sine;"
                             " velocityCoeffs { %s }" % SINE0)], []),
    ("velocityDict", CP, [(SLUG_ALPHA, SLUG_ALPHA + " velocity { type sine; %s }"
                           % SINE0)], []),
    ("velocityTable", CP, [(SLUG_ALPHA, SLUG_ALPHA + " velocity table"
                            " ((0 0) (1 0));")], []),
    ("velocityTableDict", CP, [(SLUG_ALPHA, SLUG_ALPHA + " velocity { type"
                                " table; velocity table ((0 0) (1 0));"
                                " outOfBounds clamp; }")], []),
    ("initialVelocityConstant", GP, [("mu              2e-2;",
                                      "mu 2e-2;\ninitialVelocity constant 0;")],
     []),
]


NUMBER = re.compile(r"(?<![\w.])[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?(?![\w.])")


def fatal_error(out):
    """The FOAM FATAL (IO) ERROR of a log: whether an IO error, its message
    lines (quoted file names blanked) and its "file:" line."""
    m = re.search(r"^--> FOAM FATAL (IO )?ERROR: *\n(.*?)^FOAM (?:exiting|aborting)",
                  out, re.S | re.M)
    if not m:
        return None
    msg, where = [], None
    for line in m.group(2).splitlines():
        if line.startswith("file: "):
            where = line[len("file: "):]
        elif line.lstrip().startswith("From function"):
            break
        elif where is None:
            msg.append(re.sub(r'"[^"]*"', '""', line))
    return {"io": bool(m.group(1)), "msg": msg, "where": where}


def has_word(line, w):
    return re.search(r"(?<![\w.])%s(?![\w])" % re.escape(w), line) is not None


def has_value(line, v):
    """v is a token of line that is not the bound of a rule: not after
    <, >, =, a comma or an opening bracket (> 0, in (0, 1), in [0, 1]),
    except the bracket of an OpenFOAM list (2(0.002 0.001))."""
    if isinstance(v, str):
        starts = [m.start() for m in re.finditer(
            r"(?<![\w.])%s(?![\w])" % re.escape(v), line)]
    else:
        starts = [m.start() for m in NUMBER.finditer(line)
                  if abs(float(m.group()) - v) <= 1e-12*abs(v)]
    for s in starts:
        before = line[:s].rstrip()
        bound = before.endswith(tuple("<>=,")) or (
            before.endswith(tuple("([")) and not re.search(r"\d\($", before))
        if not bound:
            return True
    return False


def lists(lines):
    """The OpenFOAM lists, N(a b c) or N ( a b c ) over lines, of lines."""
    found = []
    for m in re.finditer(r"(\d+)\s*\(([^()]*)\)", "\n".join(lines)):
        items = m.group(2).split()
        if int(m.group(1)) == len(items):
            found.append(items)
    return found


def line_of(path, keyword):
    """The line of the entry keyword in path."""
    with open(path) as f:
        for i, text in enumerate(f, 1):
            if re.search(r"(^|[{;])\s*%s\s" % re.escape(keyword), text):
                return i
    return None


def expect_failure(name, case, c, before=None):
    rc, out = testlib.run(case, "mppicDenseFoam", log="log." + name,
                          check_rc=False)
    err = fatal_error(out)
    problems = []
    if rc == 0:
        problems.append("the run did not stop")
    if err is None or not err["io"]:
        problems.append("no FOAM FATAL IO ERROR")
        err = err or {"msg": [], "where": None}

    # file: <case>/<rel>[.<scope>] [at line n | from line n to line m].
    where = re.match(r"(\S+?)(?: at line (\d+)| from line (\d+) to line \d+)?\.?$",
                     err["where"] or "")
    path = os.path.join(case, c["errfile"]) + ("." + c["scope"] if c["scope"] else "")
    if not where or where.group(1) != path:
        problems.append("file line %r is not %s" % (err["where"], path))
    elif c["line"]:
        n = line_of(os.path.join(case, c["rel"]), c["line"])
        if where.group(2) != str(n):
            problems.append("file line does not give line %s" % n)

    lines = err["msg"]
    keyLines = lines
    if c["keyword"]:
        keyLines = [ln for ln in lines if has_word(ln, c["keyword"])]
        byScope = c["scope"].split(".")[-1] == c["keyword"]
        if not keyLines and not byScope:
            problems.append("keyword %s not named" % c["keyword"])
        keyLines = keyLines or lines
    for v in c["values"]:
        if not any(has_value(ln, v) for ln in keyLines):
            problems.append("value %s not named" % v)
    if c["valid"] and not any(set(c["valid"]) <= set(items)
                              and not set(c["invalid"]) & set(items)
                              for items in lists(lines)):
        problems.append("no list of the accepted %s without %s"
                        % (c["valid"], list(c["invalid"])))
    for t in c["text"]:
        if not any(t in ln for ln in lines):
            problems.append("no %r" % t)

    if before is not None and digest(case) != before:
        problems.append("time directories changed")
    ok = not problems
    check("badInput." + c["name"], ok,
          "(exit %d%s)" % (rc, "; " + "; ".join(problems) if problems else ""))
    if not ok:
        print(out[-1500:])


def fresh(base, name):
    """A copy of base without its time directories: the dictionaries are
    read (no restart)."""
    case = os.path.join(testlib.SCRATCH, "badInput", name)
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(base, case)
    for t in os.listdir(case):
        if re.match(r"^[0-9.]+$", t):
            shutil.rmtree(os.path.join(case, t))
    return case


def main():
    base = testlib.copy_case(BASE, "badInputBase")
    testlib.run(base, "blockMesh")
    # a written time to protect: the first 0.1 s of the slug
    testlib.set_entry(os.path.join(base, "system/controlDict"), "endTime", 0.1)
    testlib.set_entry(os.path.join(base, "system/controlDict"), "writeInterval", 0.05)
    testlib.run(base, "mppicDenseFoam")
    reference = digest(base)

    for c in CASES:
        case = fresh(base, c["name"])
        for old, new in c["edits"]:
            edit(case, c["rel"], old, new)
        expect_failure(c["name"], case, c)

    for name, rel, edits, files in ACCEPTED:
        case = fresh(base, name)
        for old, new in edits:
            edit(case, rel, old, new)
        for f, text in files:
            with open(os.path.join(case, f), "w") as fh:
                fh.write(text)
        rc, out = testlib.run(case, "mppicDenseFoam", log="log." + name,
                              check_rc=False)
        same = rc == 0 and digest(case) == reference
        check("goodInput." + name, same,
              "(exit %d, %s)" % (rc, "results as the tutorial's" if same
                                 else "results differ from the tutorial's"))
        if not same:
            print(out[-1500:])

    # 2D mesh: two cells across
    case = fresh(base, "mesh2D")
    edit(case, "system/blockMeshDict", "(1 $nCells 1)", "(2 $nCells 1)")
    testlib.run(case, "blockMesh")
    expect_failure("mesh2D", case, bad("mesh2D", "constant/polyMesh", [],
                                       text=["not a 1D column"]))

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
    expect_failure("truncatedRestart", case,
                   bad("truncatedRestart", "0.1/lagrangian/particles/U", []),
                   digest(case))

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
    expect_failure("inconsistentRestart", case,
                   bad("inconsistentRestart", "0.1/lagrangian/particles/d", [],
                       values=[199, 200], text=["axialPosition"]),
                   digest(case))

    testlib.finish()


if __name__ == "__main__":
    main()
