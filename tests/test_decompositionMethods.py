"""Decomposition independence over decomposePar's methods: granular
sedimentation to 10 s decomposed by scotch and metis (the libraries
Allwmake builds from OpenFOAM's sources against Debian's libscotch and
libmetis; Debian's own are stubs that stop decomposePar), by hierarchical,
by scotch in three pieces, and (to 5 s) by random, whose pieces are not
contiguous: each run in parallel and reconstructed, against the serial
run, with the tolerances of tests/test_parallel.py (its compare: volume
fractions 1e-10, parcel positions 1e-8 m, parcel count and particle
numbers exact).

Every decomposition must give each processor cells (checked from
decomposePar's cell counts); its cell layout is printed as runs of one
processor's cells, bottom to top (metis puts processor 1 at the bottom,
random scatters the cells). Time 0 holds no parcels: each processor
injects the parcels of its cells.
"""
import os
import re

import testlib
from testlib import check
import test_parallel

METHODS = [
    # (name, method, pieces, coeffs, end time)
    ("scotch", "scotch", 2, "", 10),
    ("metis", "metis", 2, "", 10),
    ("hierarchical", "hierarchical", 2, "coeffs { n (1 2 1); order xyz; }",
     10),
    ("scotch3", "scotch", 3, "", 10),
    ("random", "random", 2, "", 5),
]


def decompose(case, method, pieces, coeffs):
    """decomposePar with the given method: the cells of each processor and
    the layout along the column (processor runs bottom to top), or None
    with decomposePar's error."""
    with open(os.path.join(case, "system", "decomposeParDict"), "w") as f:
        f.write(test_parallel.header("dictionary", "decomposeParDict")
                + "numberOfSubdomains %d;\nmethod %s;\n%s\n"
                % (pieces, method, coeffs))
    rc, out = testlib.run(case, "decomposePar", "-force", "-cellDist",
                          check_rc=False)
    if rc != 0:
        return None, " ".join(out[out.find("FOAM FATAL"):].split()[:40])
    cells = [int(n) for n in re.findall(r"Number of cells = (\d+)", out)]
    with open(os.path.join(case, "constant", "cellDecomposition")) as f:
        text = f.read()
    body = text[text.index("(", text.index("}")) + 1:text.rindex(")")]
    layout = []
    for proc in body.split():
        if layout and layout[-1][0] == proc:
            layout[-1][1] += 1
        else:
            layout.append([proc, 1])
    return cells, " ".join("%sx%d" % (p, n) for p, n in layout)


def main():
    serial = test_parallel.prepare("decSerial", 10)
    test_parallel.run_serial(serial)

    for name, method, pieces, coeffs, end in METHODS:
        label = "decomposition." + name
        case = test_parallel.prepare("dec_" + name, end)
        cells, layout = decompose(case, method, pieces, coeffs)
        ok = cells is not None and len(cells) == pieces \
            and min(cells) > 0 and sum(cells) == 50
        check(label + ".decomposePar", ok,
              "(%s, %d pieces: cells %s, layout bottom to top %s)"
              % (method, pieces, cells, layout) if cells is not None
              else "(%s: %s)" % (method, layout))
        if not ok:
            continue
        testlib.run(case, "mpirun", "--oversubscribe", "-np", str(pieces),
                    "mppicDenseFoam", "-parallel", log="log.parallel")
        testlib.run(case, "reconstructPar")
        test_parallel.compare(label, serial, case, list(range(5, end + 1, 5)))
    testlib.finish()


if __name__ == "__main__":
    main()
