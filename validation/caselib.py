"""Shared helpers of the validation scripts (and of tests/testlib.py):
scratch copies of tutorials, running OpenFOAM applications, dictionary
edits through OpenFOAM's foamDictionary, timing, results rows and the
markdown table.

Results of each problem go to validation/results/<problem>.json as a list
of rows {"problem", "quantity", "case", "analytic", "paper", "ours",
"error", "wallTime"}; validation/Allrun gathers them into table.md.
"""
import json
import os
import re
import shutil
import subprocess
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCRATCH = os.path.join(ROOT, "build", "validation")
RESULTS = os.path.join(ROOT, "validation", "results")


def copy_case(tutorial, name):
    dst = os.path.join(SCRATCH, name)
    shutil.rmtree(dst, ignore_errors=True)
    shutil.copytree(os.path.join(ROOT, "tutorials", tutorial), dst,
                    ignore=shutil.ignore_patterns("[0-9]*", "log.*",
                                                  "postProcessing", "VTK",
                                                  "polyMesh", "processor*"))
    return dst


def run(case, *cmd, log=None):
    """Run an application in case; return its wall time [s]."""
    env = dict(os.environ, PWD=os.path.abspath(case))
    t0 = time.time()
    p = subprocess.run(list(cmd), cwd=case, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, universal_newlines=True,
                       env=env)
    dt = time.time() - t0
    with open(os.path.join(case, log or "log." + cmd[0]), "w") as f:
        f.write(p.stdout)
    if p.returncode:
        raise RuntimeError("%s failed in %s:\n%s"
                           % (cmd[0], case, p.stdout[-3000:]))
    return dt


# --------------------------------------------------------------------------
# Dictionary edits, through OpenFOAM's foamDictionary
# --------------------------------------------------------------------------
# An entry is named by its path from the top of the file, sub-dictionaries
# separated by '/': "endTime", "injection/slug/nParcels".  foamDictionary
# rewrites the whole file: comments go, #include and #includeFunc lines and
# $variables stay (-disableFunctionEntries), and every number is written
# with 17 digits (-precision 17), which read back to the same doubles, so
# an edited case runs as the original except for the entries changed.  One
# process per entry changed and one per sub-dictionary whose keywords are
# checked (about 0.05 s of CPU each).


def foam_value(v):
    """A Python value as dictionary text: true/false, floats as the
    shortest text that reads back to the same double, lists and tuples as
    (a b c), dicts as { key value; ... }, anything else by str()."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(v)
    if isinstance(v, (list, tuple)):
        return "(" + " ".join(foam_value(x) for x in v) + ")"
    if isinstance(v, dict):
        return "{ " + " ".join(
            ("%s %s" if isinstance(x, dict) else "%s %s;") % (k, foam_value(x))
            for k, x in v.items()) + " }"
    return str(v)


# what foamDictionary -disableFunctionEntries says on a keyword-less
# $variable entry
_EXPANSION_ONLY = "Failed to compile regular expression '$"


def foam_dictionary(path, *args, expand=False):
    """Run foamDictionary on path; its standard output.  Without expand,
    directives and $variables are kept as they are (-disableFunctionEntries);
    with it they are expanded (how the solver reads the file)."""
    cmd = ["foamDictionary"] + ([] if expand else ["-disableFunctionEntries"])
    cmd += ["-precision", "17"] + list(args) + [path]
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True)
    if p.returncode:
        msg = (p.stdout + p.stderr).strip()
        if not expand and _EXPANSION_ONLY in msg:
            raise RuntimeError(
                "foamDictionary (v1912) cannot read %s without expanding it"
                " (a keyword-less $variable entry is read as a regular"
                " expression keyword); edit its top-level selector words"
                " with set_selectors, and its other entries with expand=True"
                " (which writes the file expanded)" % path)
        raise RuntimeError("%s failed:\n%s" % (" ".join(cmd), msg[-2000:]))
    return p.stdout


def _scope(key):
    return key.rsplit("/", 1)[0] if "/" in key else ""


def keywords(path, scope="", expand=False):
    """Keywords of the dictionary scope ("" the top level) in path."""
    args = (["-entry", scope] if scope else []) + ["-keywords"]
    return foam_dictionary(path, *args, expand=expand).split()


def get_entry(path, key):
    """The value of an entry as the solver reads it (expanded), as text."""
    return foam_dictionary(path, "-entry", key, "-value", expand=True).strip()


def _edit(path, entries, present, option, expand):
    """Each entry of entries (a dict key path -> value) must be present
    (or absent); then foamDictionary -entry key option [value] (no value
    when it is None)."""
    for scope in sorted(set(_scope(k) for k in entries)):
        known = keywords(path, scope, expand)
        for k in entries:
            if _scope(k) == scope and (k.rsplit("/", 1)[-1] in known) \
                    != present:
                raise KeyError("%s %s in %s (keywords there: %s)"
                               % (k, "not" if present else "already", path,
                                  " ".join(known)))
    for k, v in entries.items():
        value = [] if v is None else [foam_value(v)]
        foam_dictionary(path, "-entry", k, option, *value, expand=expand)


def set_entries(path, entries, expand=False):
    """Change existing entries: entries maps key paths to new values.  A
    key that is not in the file is an error (a misspelt one would
    otherwise be added).  expand=True writes the file expanded (for the
    files foamDictionary cannot read otherwise, see set_selectors)."""
    _edit(path, entries, True, "-set", expand)


def set_entry(path, key, value):
    """Change one existing entry (set_entries with one entry)."""
    set_entries(path, {key: value})


def add_entries(path, entries):
    """Add entries that are not in the file yet (an entry that is there
    is an error: foamDictionary -add would keep the old value)."""
    _edit(path, entries, False, "-add", False)


def remove_entries(path, *keys):
    """Remove entries, each of which must be in the file."""
    _edit(path, dict.fromkeys(keys), True, "-remove", False)


def set_selectors(path, entries):
    """Set top-level one-word entries of a dictionary that foamDictionary
    v1912 cannot rewrite as it stands: tutorials/tertiarySettling's
    cloudProperties picks its injection entries by keyword-less expansions
    (${:grades.${:sizes}.small}) of its selectors daviesCase and sizes,
    which -disableFunctionEntries reads as a regular-expression keyword and
    stops on, while an expanding foamDictionary would write the injection
    entries of the current selection into the file, so that a later change
    of a selector would be lost.  Each selector is set as the tutorial's
    Allrun sets it: its unindented line 'key word;' (the top level), which
    must be there exactly once.  The selectors are #remove'd once used, so
    the check is that the file then expands (foamDictionary -expand fails
    on a selection that names no entry) with the line set once."""
    with open(path) as f:
        text = f.read()
    for k, v in entries.items():
        pat = r"(?m)^%s(\s+)\w+;" % re.escape(k)
        found = re.findall(pat, text)
        if len(found) != 1:
            raise KeyError("%s: %d top-level lines '%s <word>;' (one needed)"
                           % (path, len(found), k))
        text = re.sub(pat, lambda m: k + m.group(1) + str(v) + ";", text)
    with open(path, "w") as f:
        f.write(text)
    for k, v in entries.items():
        if len(re.findall(r"(?m)^%s\s+%s;" % (re.escape(k), re.escape(str(v))),
                          text)) != 1:
            raise RuntimeError("%s: %s not set to %r" % (path, k, v))
    keywords(path, expand=True)


def row(problem, quantity, case, analytic, paper, ours, wall=None):
    err = None
    if analytic not in (None, 0) and ours is not None:
        err = ours/analytic - 1
    return {"problem": problem, "quantity": quantity, "case": case,
            "analytic": analytic, "paper": paper, "ours": ours,
            "error": err, "wallTime": wall}


def fmt(v, digits=4):
    if v is None:
        return "-"
    if isinstance(v, str):
        return v
    return "%.*g" % (digits, v)


def load_rows(path):
    """Rows of a results file: a list of rows, or a dict holding "rows";
    the wall time may be named wallTime, wall_time or wall."""
    import json
    with open(path) as f:
        d = json.load(f)
    rows = d["rows"] if isinstance(d, dict) else d
    out = []
    for r in rows:
        r = dict(r)
        for k in ("wall_time", "wall"):
            if "wallTime" not in r and k in r:
                r["wallTime"] = r[k]
        r.setdefault("wallTime", None)
        r.setdefault("paper", None)
        r.setdefault("error", None)
        r.setdefault("case", "")
        out.append(r)
    return out


def table(rows):
    lines = ["| problem | quantity | case | analytic | paper | ours | error"
             " | wall time [s] |",
             "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        e = "-" if r["error"] is None else "%+.2f%%" % (100*r["error"])
        lines.append("| %s | %s | %s | %s | %s | %s | %s | %s |" % (
            r["problem"], r["quantity"], r["case"], fmt(r["analytic"]),
            fmt(r["paper"]), fmt(r["ours"], 5), e,
            fmt(r["wallTime"], 3)))
    return "\n".join(lines)


def save(problem, rows):
    os.makedirs(RESULTS, exist_ok=True)
    with open(os.path.join(RESULTS, problem + ".json"), "w") as f:
        json.dump(rows, f, indent=1)
    print(table(rows))


def solver_time(case):
    """ExecutionTime of the last step in the solver log [s] (CPU)."""
    t = None
    with open(os.path.join(case, "log.mppicDenseFoam")) as f:
        for line in f:
            if line.startswith("ExecutionTime"):
                t = float(line.split()[2])
    return t


def timed(case, *cmd):
    """Run cmd in case, log to log.<app>; return (wall, cpu) [s], the
    CPU time from the children's rusage."""
    import resource
    import subprocess
    import time
    env = dict(os.environ, PWD=os.path.abspath(case))
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    with open(os.path.join(case, "log." + cmd[0]), "w") as log:
        p = subprocess.run(list(cmd), cwd=case, stdout=log,
                           stderr=subprocess.STDOUT, env=env)
    wall = time.perf_counter() - t0
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    if p.returncode:
        with open(os.path.join(case, "log." + cmd[0])) as f:
            lines = f.read().strip().splitlines()
        msg = [ln for ln in lines if "FATAL" in ln or "rror" in ln]
        raise RuntimeError("%s failed (%d): %s" % (
            cmd[0], p.returncode, (msg or lines or ["?"])[-1].strip()))
    return wall, (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
