"""Read what a mppicDenseFoam case holds, with numpy alone, and measure it.

The one reader and the one front finder of validation/ and tests/:

- fields and parcel files in OpenFOAM's ascii or binary format
  (writeFormat), plain or gzip-compressed (writeCompression on: name.gz):
  read_field, header, parcels, positions; time directories (times,
  time_dir), cell centres and volumes (from OpenFOAM's writeCellCentres and
  writeCellVolumes), profiles, probes (postProcessing/probes);
- the measures of a profile: level_from_top, level_from_bottom, bed_top
  (where a volume fraction crosses a level, linear between cell centres)
  and centroid.

Independent of the solver: it parses the written files as a user would, so
tests and validation scripts measure what the case directory holds.

OpenFOAM's binary List layout (UList::writeList): the size N, a newline,
then '(' , the N elements as raw bytes in the arch of the header (e.g.
"LSB;label=32;scalar=64": little-endian, 4-byte labels, 8-byte scalars; a
vector is 3 scalars), and ')'; an empty list is the size alone.  A cloud's
positions file (Cloud<passiveParticle>, geometry positions) holds one
record per parcel, '(' position (3 scalars) and cell (label) ')' in binary
(particle::writePosition), "(x y z) cell" in ascii.
"""
import gzip
import os
import re
import subprocess

import numpy as np

_NUM = r"[-+]?(?:nan|inf(?:inity)?|(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)"
_NUM_RE = re.compile(_NUM, re.I)
_SKIP = re.compile(r"(?:\s+|//[^\n]*|/\*.*?\*/)*", re.S)

# components of the element types of fields
_COMPONENTS = {"scalar": 1, "vector": 3, "sphericalTensor": 1,
               "symmTensor": 6, "tensor": 9, "label": 1}


def _resolve(path):
    """path, or path.gz when only the compressed file is there."""
    if not os.path.exists(path) and os.path.exists(path + ".gz"):
        return path + ".gz"
    return path


def exists(path):
    """True when the file is there, plain or compressed (path.gz)."""
    return os.path.exists(_resolve(path))


def _load(path):
    """(bytes, text) of a file, decompressed; text is the latin-1 view of
    the bytes (one character a byte: offsets in both agree)."""
    with open(_resolve(path), "rb") as f:
        data = f.read()
    if data[:2] == b"\x1f\x8b":
        data = gzip.decompress(data)
    return data, data.decode("latin-1")


def _header(text, path):
    """(entries of the FoamFile header, offset after it)."""
    m = re.compile(r"FoamFile\s*\{(.*?)\}", re.S).search(text)
    if not m:
        raise ValueError("%s: no FoamFile header" % path)
    entries = dict((k, v.strip('"'))
                   for k, v in re.findall(r'(\w+)\s+("[^"]*"|[^;]*);',
                                          m.group(1)))
    return entries, m.end()


def header(path):
    """The FoamFile header entries of a file (format, class, arch, ...)."""
    return _header(_load(path)[1], path)[0]


def _dtypes(head):
    """numpy dtypes (scalar, label) of a binary file's arch."""
    arch = head.get("arch", "LSB;label=32;scalar=64")
    end = ">" if "MSB" in arch else "<"
    lab = re.search(r"label=(\d+)", arch)
    sca = re.search(r"scalar=(\d+)", arch)
    lab = int(lab.group(1)) if lab else 32
    sca = int(sca.group(1)) if sca else 64
    return (np.dtype("%sf%d" % (end, sca//8)),
            np.dtype("%si%d" % (end, lab//8)))


def _skip(text, pos):
    return _SKIP.match(text, pos).end()


def _numbers(s):
    return np.array([float(v) for v in _NUM_RE.findall(s)])


def _shape(vals, n, ncomp, kind, path):
    if ncomp > 1:
        vals = vals.reshape(n, ncomp) if vals.size == n*ncomp else vals
    if vals.shape[0] != n or (ncomp > 1 and vals.ndim != 2):
        raise ValueError("%s: list of %d %s holds %d values"
                         % (path, n, kind, vals.size))
    return vals.astype(np.int64) if kind == "label" else vals


def _list(data, text, pos, kind, head, path):
    """The list 'N (...)' or 'N{value}' (ascii) or 'N (raw bytes)' (binary)
    of elements of kind starting at pos; (array, offset after it)."""
    ncomp = _COMPONENTS[kind]
    pos = _skip(text, pos)
    m = re.compile(r"\d+").match(text, pos)
    if not m:
        raise ValueError("%s: no list size at byte %d" % (path, pos))
    n = int(m.group())
    pos = m.end()
    binary = head.get("format", "ascii") == "binary"
    while pos < len(text) and text[pos] in " \t\r\n":
        pos += 1
    c = text[pos] if pos < len(text) else ""
    if c == "{":
        # ascii uniform list: N{value}
        j = text.index("}", pos)
        v = _numbers(text[pos + 1:j])
        vals = np.tile(v, (n, 1)) if v.size > 1 else np.full(n, v[0])
        return _shape(vals.ravel() if ncomp == 1 else vals, n, ncomp, kind,
                      path), j + 1
    if c != "(":
        if binary and n == 0:
            return _shape(np.zeros(0), 0, ncomp, kind, path), pos
        raise ValueError("%s: no '(' after the list size %d" % (path, n))
    if binary:
        sdt, ldt = _dtypes(head)
        dt = ldt if kind == "label" else sdt
        size = n*ncomp*dt.itemsize
        end = pos + 1 + size
        if end >= len(data) or data[end:end + 1] != b")":
            raise ValueError("%s: binary list of %d %s does not end with ')'"
                             " after %d bytes" % (path, n, kind, size))
        vals = np.frombuffer(data, dt, n*ncomp, pos + 1).astype(
            np.int64 if kind == "label" else np.float64)
        if ncomp > 1:
            vals = vals.reshape(n, ncomp)
        return vals, end + 1
    inner, j = _ascii_block(text, pos)
    return _shape(_numbers(inner), n, ncomp, kind, path), j


def _ascii_block(text, pos):
    """(text inside the parentheses opening at pos, offset after them)."""
    depth, j = 1, pos + 1
    while depth:
        c = text[j]
        if c == "(":
            depth += 1
        elif c == ")":
            depth -= 1
        j += 1
    return text[pos + 1:j - 1], j


def _kind(cls):
    """Element kind of an IOField class (scalarField, labelField, ...)."""
    for k in _COMPONENTS:
        if cls == k + "Field":
            return k
    raise ValueError("not a field class: %s" % cls)


def read_field(path, ncells=None):
    """The values of a field file as a numpy array: the internalField of a
    vol or surface field (a uniform one repeated ncells times), or the list
    of an IOField (lagrangian scalarField, vectorField, labelField); labels
    as integers, vectors as rows.  Ascii or binary, plain or .gz."""
    data, text = _load(path)
    head, pos = _header(text, path)
    cls = head.get("class", "")
    if cls.startswith("Cloud<"):
        return positions(path)[0]
    if cls.endswith("Field") and not cls.startswith(("vol", "surface",
                                                     "point")):
        return _list(data, text, pos, _kind(cls), head, path)[0]
    # the first internalField entry after the header (comments skipped;
    # nothing binary comes before it)
    for m in re.compile(r"//[^\n]*|/\*.*?\*/|\binternalField\b",
                        re.S).finditer(text, pos):
        if m.group() == "internalField":
            break
    else:
        raise ValueError("%s: no internalField" % path)
    p = _skip(text, m.end())
    u = re.compile(r"(nonuniform|uniform)\s+").match(text, p)
    if not u:
        raise ValueError("%s: internalField neither uniform nor nonuniform"
                         % path)
    p = u.end()
    if u.group(1) == "uniform":
        v = re.compile(r"\([^)]*\)|" + _NUM, re.I).match(text, p)
        v = _numbers(v.group())
        n = ncells if ncells is not None else 1
        return (np.tile(v, (n, 1)).squeeze() if v.size > 1
                else np.full(n, v[0]))
    t = re.compile(r"List<(\w+)>").match(text, p)
    if not t:
        raise ValueError("%s: nonuniform internalField without List<type>"
                         % path)
    return _list(data, text, t.end(), t.group(1), head, path)[0]


def positions(path):
    """(positions (N, 3), cells (N,)) of a cloud's positions file
    (Cloud<passiveParticle>, geometry positions), ascii or binary."""
    data, text = _load(path)
    head, pos = _header(text, path)
    pos = _skip(text, pos)
    m = re.compile(r"(\d+)\s*\(").match(text, pos)
    if not m:
        raise ValueError("%s: no list of parcels" % path)
    n = int(m.group(1))
    pos = m.end()
    if head.get("format", "ascii") != "binary":
        vals = _numbers(_ascii_block(text, pos - 1)[0])
        if vals.size != 4*n:
            raise ValueError("%s: %d parcels hold %d values"
                             % (path, n, vals.size))
        vals = vals.reshape(n, 4)
        return vals[:, :3], vals[:, 3].astype(np.int64)
    sdt, ldt = _dtypes(head)
    rec = np.dtype([("x", sdt, 3), ("cell", ldt)])
    xyz = np.empty((n, 3))
    cell = np.empty(n, np.int64)
    for i in range(n):
        while text[pos] in " \t\r\n":
            pos += 1
        if text[pos] != "(" or text[pos + 1 + rec.itemsize] != ")":
            raise ValueError("%s: parcel record %d is not '(' %d bytes ')'"
                             % (path, i, rec.itemsize))
        r = np.frombuffer(data, rec, 1, pos + 1)[0]
        xyz[i], cell[i] = r["x"], r["cell"]
        pos += 2 + rec.itemsize
    return xyz, cell


_NONFINITE = re.compile(r"(?i)(?<![a-z])[-+]?(nan|inf|infinity)(?![a-z])")


def finite(path):
    """False when a written file holds nan or inf: the values of a binary
    field or parcel list, the text after the header of anything else."""
    data, text = _load(path)
    try:
        head, pos = _header(text, path)
    except ValueError:
        head, pos = {}, 0
    cls = head.get("class", "")
    if head.get("format") == "binary" and (
            cls.startswith(("vol", "surface", "point", "Cloud<"))
            or cls in [k + "Field" for k in _COMPONENTS]):
        return bool(np.isfinite(read_field(path)).all())
    return not _NONFINITE.search(text, pos)


def times(case):
    """Written time directories, numerically sorted (as strings)."""
    out = []
    for d in os.listdir(case):
        try:
            float(d)
        except ValueError:
            continue
        if os.path.isdir(os.path.join(case, d)):
            out.append(d)
    return sorted(out, key=float)


def time_dir(case, t):
    """The written time directory closest to t."""
    ts = times(case)
    return min(ts, key=lambda s: abs(float(s) - t))


def _post(case, func, name):
    """Field name of the first time, written by postProcess -func func
    when it is not there yet."""
    t0 = times(case)[0]
    path = os.path.join(case, t0, name)
    if not exists(path):
        subprocess.run(["postProcess", "-func", func, "-time", t0,
                        "-case", case],
                       stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT,
                       check=True)
    return read_field(path)


def cell_centres(case, axis=1):
    """Axial cell centres in cell order (writeCellCentres, run once)."""
    return _post(case, "writeCellCentres", "C" + "xyz"[axis])


def cell_volumes(case):
    """Cell volumes in cell order (writeCellVolumes, run once)."""
    return _post(case, "writeCellVolumes", "V")


def profile(case, t, field="alpha.particles", axis=1):
    """(x sorted, values) of a cell field at the written time nearest t."""
    x = cell_centres(case, axis)
    v = read_field(os.path.join(case, time_dir(case, t), field), x.size)
    order = np.argsort(x)
    return x[order], v[order]


def uniform_entries(case, t, name):
    """Scalar entries (keyword value;) of the dictionary <time>/uniform/<name>
    at the written time nearest t, e.g. gasMassBalance and particlesLeft of
    open column ends; None where the run wrote no such file."""
    path = os.path.join(case, time_dir(case, t), "uniform", name)
    if not os.path.exists(path):
        return None
    out = {}
    with open(path) as f:
        for line in f:
            parts = line.strip().rstrip(";").split()
            if len(parts) == 2:
                try:
                    out[parts[0]] = float(parts[1])
                except ValueError:
                    pass
    return out


PARCEL_FIELDS = ("axialPosition", "d", "nParticle", "typeId", "U")


def parcels(case, t, cloud="particles"):
    """Parcel arrays of the written time nearest t: dict of numpy arrays
    (axialPosition, d, nParticle, typeId, U; positions and cell from the
    positions file), of the files that are there."""
    d = os.path.join(case, time_dir(case, t), "lagrangian", cloud)
    out = {}
    for name in PARCEL_FIELDS:
        p = os.path.join(d, name)
        if exists(p):
            out[name] = read_field(p)
    p = os.path.join(d, "positions")
    if exists(p):
        out["positions"], out["cell"] = positions(p)
    return out


def probes(case, field="p", name="probes", start="0"):
    """(t, values[nt, nprobes], probe locations[nprobes, 3]) of the probes
    function object's postProcessing/<name>/<start>/<field>."""
    path = os.path.join(case, "postProcessing", name, start, field)
    locs = []
    with open(path) as f:
        for line in f:
            m = re.match(r"#\s*Probe\s+\d+\s*\(([^)]*)\)", line)
            if m:
                locs.append([float(v) for v in m.group(1).split()])
    data = np.loadtxt(path, comments="#", ndmin=2)
    return data[:, 0], data[:, 1:], np.array(locs)


# --------------------------------------------------------------------------
# Measures of a profile (x ascending, v the values at x)
# --------------------------------------------------------------------------
def _between(x, v, lo, level):
    """Where v = level between x[lo] and x[lo + 1], linear."""
    return float(x[lo] + (x[lo + 1] - x[lo])*(level - v[lo])
                 /(v[lo + 1] - v[lo]))


def level_from_top(x, v, level):
    """Top edge of the highest part of the profile at or above level:
    scanning down from the top, where v first reaches level (linear
    between cell centres); x[-1] when the top cell is at or above it,
    None when v < level everywhere."""
    idx = np.nonzero(v >= level)[0]
    if idx.size == 0:
        return None
    i = idx[-1]
    if i == v.size - 1:
        return float(x[-1])
    return _between(x, v, i, level)


def level_from_bottom(x, v, level):
    """Bottom edge of the lowest part of the profile at or above level:
    scanning up from the bottom, where v first reaches level; x[0] when
    the bottom cell is at or above it, None when v < level everywhere."""
    idx = np.nonzero(v >= level)[0]
    if idx.size == 0:
        return None
    i = idx[0]
    if i == 0:
        return float(x[0])
    return _between(x, v, i - 1, level)


def bed_top(x, v, level):
    """Top edge of the part of the profile at or above level that rests on
    the bottom: scanning up from the bottom cell (which must be at or above
    level), where v first falls below level; None when the bottom cell is
    below level or v never falls below it."""
    if v[0] < level:
        return None
    idx = np.nonzero(v < level)[0]
    if idx.size == 0:
        return None
    return _between(x, v, idx[0] - 1, level)


def centroid(x, v):
    """The v-weighted mean position sum(v x)/sum(v) (for a volume fraction
    on cells of equal width: the particles' centroid)."""
    return float((v*x).sum()/v.sum())


def parcel_centroid(p, select=None):
    """The particle-weighted mean position of parcels (nParticle weights),
    of those selected by the boolean array select when given."""
    x, n = p["axialPosition"], p["nParticle"]
    if select is not None:
        x, n = x[select], n[select]
    return float(np.average(x, weights=n))
