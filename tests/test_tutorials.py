"""Every tutorial runs as a user runs it: tutorials/Allrun calls each case's
Allrun (blockMesh or gmsh, mppicDenseFoam, foamToVTK). Run on a scratch
copy of tutorials/; each case must finish without a FOAM FATAL and leave
its parcels in VTK/lagrangian."""
import os
import re
import shutil
import subprocess

import testlib
from testlib import check

src = os.path.join(testlib.ROOT, "tutorials")
dst = os.path.join(testlib.SCRATCH, "tutorials")
shutil.rmtree(dst, ignore_errors=True)
shutil.copytree(src, dst, ignore=shutil.ignore_patterns(
    "[0-9]*", "log.*", "postProcessing", "VTK", "polyMesh", "processor*"))
p = subprocess.run([os.path.join(dst, "Allrun")], stdout=subprocess.PIPE,
                   stderr=subprocess.STDOUT, universal_newlines=True,
                   env=dict(os.environ, PWD=dst))
lines = dict(re.findall(r"^(\w+): (.*)$", p.stdout, flags=re.M))
for case in sorted(d for d in os.listdir(src)
                   if os.path.isfile(os.path.join(src, d, "Allrun"))):
    vtk = os.path.join(dst, case, "VTK", "lagrangian", "particles")
    vtp = [f for f in (os.listdir(vtk) if os.path.isdir(vtk) else [])
           if f.endswith(".vtp")]
    ok = lines.get(case, "").startswith("ran") and bool(vtp)
    check("tutorial." + case, ok, "(%s; %d VTK parcel files)" % (
        lines.get(case, "not run"), len(vtp)))
    # the paper's linearised stress [26] holds in every tutorial: none
    # takes the automatic re-linearisation at close packing (doc/scheme.md
    # 5.1), whose count the solver's summary prints when there is one
    log = os.path.join(dst, case, "log.mppicDenseFoam")
    text = open(log).read() if os.path.isfile(log) else ""
    check("tutorial." + case + ".noPackingIterations",
          bool(text) and "re-linearised at close packing" not in text,
          "(%s)" % ("no log" if not text else
                    "%d steps" % text.count("re-linearised")))
check("tutorials.Allrun", p.returncode == 0, "(exit %d)" % p.returncode)
testlib.finish()
