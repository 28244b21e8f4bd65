"""The Python tools that read and edit a case (validation/foamio.py,
validation/caselib.py), on files OpenFOAM writes.

Reading (foamio), granular sedimentation to 0.5 s, written at 0.25 s:
- the solver run with writeFormat binary, and with ascii and
  writeCompression on (name.gz), reads the same values as the ascii run
  at 17 digits (nothing is read back during a run, so the runs are the
  same run): every field and parcel file, exactly;
- foamFormatConvert (writeFormat binary) rewrites every field and
  parcel file of the ascii run in binary, the positions file too (a
  Cloud<passiveParticle>, located afresh: positions to 1e-12 m, cells
  exactly); the same values are read; a binary file gzip-compressed
  (OpenFOAM v1912 writes binary uncompressed, but reads name.gz) too;
- the stability invariants (validation/stability.py) hold on the binary
  run; a binary field holding a nan and an ascii one holding "nan" are
  found non-finite; a binary list cut short is refused.

Editing (caselib, through foamDictionary):
- entries addressed by their path (injection/slug/nParcels) change, and
  nothing else: the expanded dictionaries (foamDictionary -expand) before
  and after differ only in the lines of the entries changed, added or
  removed; the #includeFunc line is kept;
- a case whose every dictionary foamDictionary has rewritten runs
  byte-identical to the one edited only where needed, and so does the
  tertiary case written out expanded (the one file foamDictionary v1912
  reads only expanding it);
- a key that is not there (set), one that is (add), and the tertiary
  cloudProperties without expanding are refused with an error.
"""
import difflib
import filecmp
import gzip
import os
import shutil

import numpy as np

import testlib
from testlib import check
import caselib
import foamio
import stability

FIELDS = ["alpha.particles", "alphaRho.air", "alphaRhoUf.air", "p", "U.air",
          "rho.air"]


def granular(name, control=None, edit=None):
    """The tutorial to 0.5 s, written every 0.25 s, run."""
    case = testlib.copy_case("granularSedimentation", name)
    ctrl = os.path.join(case, "system", "controlDict")
    testlib.set_entries(ctrl, dict({"endTime": 0.5, "writeInterval": 0.25},
                                   **(control or {})))
    if edit:
        edit(case)
    testlib.run(case, "blockMesh")
    testlib.run(case, "mppicDenseFoam")
    return case


def same_values(ref, case, positions_tol=0.0):
    """(all equal, files compared, first differences) of every written
    field and parcel file of ref against case."""
    n, bad = 0, []
    for t in foamio.times(ref):
        for f in FIELDS:
            a = foamio.read_field(os.path.join(ref, t, f), 50)
            b = foamio.read_field(os.path.join(case, t, f), 50)
            n += 1
            if a.shape != b.shape or not np.array_equal(a, b):
                bad.append("%s/%s" % (t, f))
        pa, pb = foamio.parcels(ref, float(t)), foamio.parcels(case, float(t))
        for k in foamio.PARCEL_FIELDS + ("positions", "cell"):
            n += 1
            if k not in pb or pa[k].shape != pb[k].shape:
                bad.append("%s/%s missing" % (t, k))
            elif k == "positions":
                if np.abs(pa[k] - pb[k]).max() > positions_tol:
                    bad.append("%s/positions by %.2e m"
                               % (t, np.abs(pa[k] - pb[k]).max()))
            elif not np.array_equal(pa[k], pb[k]):
                bad.append("%s/%s" % (t, k))
    return not bad, n, bad


def formats(case, t):
    """{file: format} of the fields and parcel files of time t."""
    out = {}
    d = os.path.join(case, t)
    for f in FIELDS + ["lagrangian/particles/" + p for p in
                       foamio.PARCEL_FIELDS + ("positions",)]:
        out[f] = foamio.header(os.path.join(d, f)).get("format")
    return out


def test_reading():
    ref = granular("caseFilesAscii")

    b = granular("caseFilesBinary", {"writeFormat": "binary"})
    fm = formats(b, "0.5")
    ok, n, bad = same_values(ref, b)
    fields_binary = all(fm[f] == "binary" for f in FIELDS)
    check("read.solverBinary", ok and fields_binary,
          "(solver run writeFormat binary: %d files read equal to the ascii"
          " run's%s; formats %s)" % (n, "" if ok else ", DIFFER: %s" % bad[:4],
                                     sorted(set(fm.values()))))

    z = granular("caseFilesGz", {"writeCompression": "on"})
    gz = [f for f in FIELDS if os.path.exists(os.path.join(z, "0.5", f + ".gz"))]
    ok, n, bad = same_values(ref, z)
    check("read.solverCompressed", ok and len(gz) == len(FIELDS),
          "(ascii, writeCompression on: %d of %d fields written .gz; %d files"
          " read equal%s)" % (len(gz), len(FIELDS), n,
                              "" if ok else ", DIFFER: %s" % bad[:4]))

    c = os.path.join(testlib.SCRATCH, "caseFilesConverted")
    shutil.rmtree(c, ignore_errors=True)
    shutil.copytree(ref, c)
    testlib.set_entries(os.path.join(c, "system", "controlDict"),
                        {"writeFormat": "binary"})
    testlib.run(c, "foamFormatConvert")
    fm = formats(c, "0.5")
    ok, n, bad = same_values(ref, c, positions_tol=1e-12)
    check("read.convertedBinary", ok and set(fm.values()) == {"binary"},
          "(foamFormatConvert to binary: formats %s; %d files read equal%s)"
          % (sorted(set(fm.values())), n,
             "" if ok else ", DIFFER: %s" % bad[:4]))

    # binary files gzip-compressed
    for rel in ("alpha.particles", "U.air", "lagrangian/particles/typeId",
                "lagrangian/particles/positions"):
        path = os.path.join(c, "0.5", rel)
        with open(path, "rb") as f, gzip.open(path + ".gz", "wb") as g:
            g.write(f.read())
        os.remove(path)
    ok, n, bad = same_values(ref, c, positions_tol=1e-12)
    check("read.binaryGz", ok, "(four binary files as .gz: %d files read"
          " equal%s)" % (n, "" if ok else ", DIFFER: %s" % bad[:4]))

    inv = stability.invariants(b, stability.base_spec(name="caseFilesBinary"))
    inv.pop("_stats")
    bad = ["%s (%s)" % (k, text) for k, (okk, text) in inv.items() if not okk]
    check("read.invariantsBinary", not bad,
          "(stability invariants on the binary run: %s)"
          % ("; ".join(bad) if bad else ", ".join(sorted(inv))))

    # a nan in a binary field, "nan" in an ascii one, a binary list cut
    # short: found
    path = os.path.join(b, "0.5", "alpha.particles")
    with open(path, "rb") as f:
        data = f.read()
    i = data.index(b"(", data.index(b"internalField"))
    nan = os.path.join(b, "nan.binary")
    with open(nan, "wb") as f:
        f.write(data[:i + 1 + 8*7] + np.array([np.nan]).tobytes()
                + data[i + 1 + 8*8:])
    short = os.path.join(b, "short.binary")
    with open(short, "wb") as f:
        f.write(data[:i + 1 + 8*20])
    with open(os.path.join(ref, "0.5", "alpha.particles")) as f:
        text = f.read()
    nan_ascii = os.path.join(ref, "nan.ascii")
    j = text.index("(", text.index("internalField")) + 1
    with open(nan_ascii, "w") as f:
        f.write(text[:j] + "\nnan" + text[text.index("\n", j + 1):])
    try:
        foamio.read_field(short)
        refused = False
    except ValueError:
        refused = True
    found = (foamio.finite(path) and not foamio.finite(nan)
             and not foamio.finite(nan_ascii)
             and not np.isfinite(foamio.read_field(nan_ascii)).all())
    check("read.nonFiniteAndTruncated", found and refused,
          "(nan found in a binary and an ascii field: %s; a binary list cut"
          " short refused: %s)" % (found, refused))


def expanded(path):
    """The dictionary as the solver reads it (foamDictionary -expand),
    without the banner, as lines."""
    out = caselib.foam_dictionary(path, "-expand", expand=True)
    return [s.rstrip() for s in out.splitlines() if s.strip()
            and not s.startswith(("/*", "|", "\\*", "//", " "*4 + "version",
                                  " "*4 + "format"))]


def changed(before, after):
    """Keys of the lines that differ (removed or added) between two
    expanded dictionaries."""
    return sorted(set(s[2:].split()[0] for s in difflib.ndiff(before, after)
                      if s[:2] in ("- ", "+ ")))


def test_editing():
    case = testlib.copy_case("granularSedimentation", "caseFilesEdit")
    cp = os.path.join(case, "constant", "cloudProperties")
    ctrl = os.path.join(case, "system", "controlDict")
    b_cp, b_ctrl = expanded(cp), expanded(ctrl)
    testlib.set_entries(cp, {"injection/slug/nParcels": 1000,
                             "solidsStress/Ps": 50})
    testlib.add_entries(cp, {"stressInterpolation": "sparse"})
    testlib.set_entries(ctrl, {"endTime": 0.5})
    with open(ctrl) as f:
        include_kept = "#includeFunc singleGraph" in f.read()
    a_cp, a_ctrl = expanded(cp), expanded(ctrl)
    want = ["Ps", "nParcels", "stressInterpolation"]
    values = (testlib.get_entry(cp, "injection/slug/nParcels") == "1000"
              and testlib.get_entry(cp, "solidsStress/Ps") == "50")
    check("edit.onlyThose", changed(b_cp, a_cp) == want and values
          and changed(b_ctrl, a_ctrl) == ["endTime"] and include_kept,
          "(changed lines: cloudProperties %s (want %s), controlDict %s;"
          " #includeFunc kept: %s)" % (changed(b_cp, a_cp), want,
                                       changed(b_ctrl, a_ctrl), include_kept))
    testlib.remove_entries(ctrl, "functions")
    gone = changed(a_ctrl, expanded(ctrl))
    check("edit.remove", "functions" in gone and "endTime" not in gone,
          "(removing functions changes the lines of %s)" % gone)

    errors = []
    for what, call in (
            ("set of a missing key", lambda: testlib.set_entries(
                cp, {"injection/slug/nParcel": 5})),
            ("add of a present key", lambda: testlib.add_entries(
                cp, {"rho": 2000})),
            ("set in a missing sub-dictionary", lambda: testlib.set_entries(
                cp, {"injection/slg/nParcels": 5}))):
        try:
            call()
            errors.append(what + ": accepted")
        except (KeyError, RuntimeError):
            pass
    t = testlib.copy_case("tertiarySettling", "caseFilesTertiaryEdit")
    try:
        testlib.set_entries(os.path.join(t, "constant", "cloudProperties"),
                            {"solidsStress/Ps": 2})
        errors.append("tertiary cloudProperties edited without expanding")
    except RuntimeError as e:
        if "cannot read" not in str(e):
            errors.append("tertiary: %s" % e)
    try:
        testlib.set_selectors(os.path.join(t, "constant", "cloudProperties"),
                              {"sizs": "distributed"})
        errors.append("a missing selector accepted")
    except KeyError:
        pass
    check("edit.refused", not errors,
          "(%s)" % ("; ".join(errors) if errors else
                    "missing key, present key, missing sub-dictionary, "
                    "tertiary without expanding, missing selector: refused"))

    # rewriting every dictionary (an entry set to its own value: the
    # file is written anew, 17 digits) leaves the run as it was
    def rewrite_all(c):
        for rel, key in (("constant/cloudProperties", "rho"),
                         ("constant/gasProperties", "mu"),
                         ("constant/g", "value"),
                         ("system/blockMeshDict", "nCells"),
                         ("system/fvSchemes", "ddtSchemes/default"),
                         ("system/fvSolution", "solvers"),
                         ("system/singleGraph", "setFormat")):
            path = os.path.join(c, rel)
            testlib.set_entries(path, {key: testlib.get_entry(path, key)
                                       or "{}"})
    plain = granular("caseFilesPlain")
    rewritten = granular("caseFilesRewritten", edit=rewrite_all)
    ok, n, diff = same_files(plain, rewritten)
    check("edit.rewrittenRunsTheSame", ok,
          "(every constant/ and system/ dictionary rewritten by "
          "foamDictionary: %d written files byte-identical%s)"
          % (n, "" if ok else ", DIFFER: %s" % diff[:4]))

    runs = {}
    for name, expand in (("caseFilesTertiary", False),
                         ("caseFilesTertiaryExpanded", True)):
        c = testlib.copy_case("tertiarySettling", name)
        cloud = os.path.join(c, "constant", "cloudProperties")
        testlib.set_selectors(cloud, {"daviesCase": "B",
                                      "sizes": "distributed"})
        if expand:
            testlib.set_entries(cloud, {"solidsStress/Ps": 5}, expand=True)
        testlib.set_entries(os.path.join(c, "system", "controlDict"),
                            {"endTime": 0.5, "writeInterval": 0.5})
        testlib.run(c, "blockMesh")
        testlib.run(c, "mppicDenseFoam")
        runs[expand] = c
    with open(os.path.join(runs[True], "constant", "cloudProperties")) as f:
        inlined = "#include" not in f.read()
    ok, n, diff = same_files(runs[False], runs[True])
    check("edit.tertiaryExpanded", ok and inlined,
          "(tertiary case B distributed, cloudProperties written out "
          "expanded (#include inlined: %s): %d written files byte-identical"
          " to the one with its selectors set%s)"
          % (inlined, n, "" if ok else ", DIFFER: %s" % diff[:4]))


def same_files(a, b):
    """(all equal, files compared, differing) of the files of every time
    directory of a against b."""
    n, diff = 0, []
    for t in foamio.times(a):
        for root, _, files in os.walk(os.path.join(a, t)):
            for f in files:
                rel = os.path.relpath(os.path.join(root, f), a)
                n += 1
                if not filecmp.cmp(os.path.join(a, rel), os.path.join(b, rel),
                                   shallow=False):
                    diff.append(rel)
    return not diff and n > 0, n, diff


if __name__ == "__main__":
    test_reading()
    test_editing()
    testlib.finish()
