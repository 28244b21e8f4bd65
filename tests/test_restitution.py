"""Wall restitution (restitution e in cloudProperties): parcels bouncing in a
vacuum (equationOfState none, no drag, no solids stress) against the
analytic bounces of a point particle under gravity g.

Three groups of 256 parcels, one species each (A, B, C, all of radius
1 mm, one particle a parcel): A dropped at rest from 0.8 m, B at rest from
0.45 m (they bounce on the bottom wall in different steps), and C thrown
up at 3 m/s from 0.9 m (it hits the top wall at 1 m first). A group's
parcels lie within 1.6e-8 m, so each chunk of 256 parcels lies in one
segment and the fused pass moves it in its one loop (moveInLanes, with its
own reflection; the share is checked).
Analytically, between walls a parcel's energy height h = x + v^2/(2g) is
constant; a bounce on the bottom wall makes h -> e^2 h, one on the top wall
(x = H) makes h - H -> e^2 (h - H). At each written time (every 0.05 s) at
least 0.02 s from a bounce of the group (the discrete bounces are a few dt
off), every parcel's h must equal the analytic one within the bound below.
Runs: e = 0.8 with the fused parcel pass and with two passes (which must
also agree to round-off), e = 0.5 fused.

The bound. The scheme (no drag) is v' = v - g dt, x' = x + v' dt, then at
a wall crossed (y = x + v' dt < 0) x' = -y, v' -> -e v'. Between bounces it
conserves H~ = x + v^2/(2g) - v dt/2 exactly (H~' - H~ = v' dt
+ (v'^2 - v^2)/(2g) - (v' - v) dt/2 = 0 with v' - v = -g dt). At a bounce
with speed |v'|, 0 <= -y <= |v'| dt gives H~_after - e^2 H~_before
= -y (1 + e^2) - |v'| dt e (1 + e)/2, so |error| grows by at most
(1 + e^2) |v'| dt, the earlier error shrinking by e^2 (the same at the top
wall with H~ - H). |v'| exceeds the analytic impact speed by at most
sqrt(2 g err) + 2 g dt. A measured h differs from H~ by |v| dt/2. The
bound adds the spread of a group's start heights and 1e-9 m (round-off).
With dt 1e-4 it is 0.03-3% of h (the lower the flight, the larger); a
restitution off by 0.1% fails (seen), one applied as e^2 or as 1 is off by
36% or more.
"""
import math
import os
import re

import numpy as np

import testlib
from testlib import check, set_entry
import foamio

G = 9.81            # gravity [m/s2], constant/g
TOP = 1.0           # column [0, 1] m
DT = 1e-4
WRITE = 0.05
MARGIN = 0.02       # [s] written times this close to a bounce are skipped
SPREAD = 1.6e-8     # [m] start heights within a group

# typeId: (species, start height, start velocity)
GROUPS = {0: ("A", 0.8, 0.0), 1: ("B", 0.45, 0.0), 2: ("C", 0.9, 3.0)}

HEADER = "FoamFile { version 2.0; format ascii; class %s; object %s; }\n"


def cloud_properties(e, fused):
    groups = [GROUPS[n] for n in sorted(GROUPS)]
    species = "".join("%s { radius 1e-3; } " % g[0] for g in groups)
    sets = "".join(
        "    %s { species %s; nParcels 256; start %.17g; end %.17g;"
        " nParticle 1; velocity constant %g; }\n"
        % (name, name, x0, x0 + SPREAD, v0) for name, x0, v0 in groups)
    return (HEADER % ("dictionary", "cloudProperties")
            + "cloudName particles;\nrho 1000;\nrestitution %g;\n"
              "fusedParcelPass %s;\n"
              "species { %s}\n"
              "drag { type none; }\nsolidsStress { type none; }\n"
              "injection\n{\n%s}\n"
            % (e, "true" if fused else "false", species, sets))


def prepare(name, e, fused, end):
    case = testlib.copy_case("granularSedimentation", name)
    const = os.path.join(case, "constant")
    with open(os.path.join(const, "cloudProperties"), "w") as f:
        f.write(cloud_properties(e, fused))
    with open(os.path.join(const, "gasProperties"), "w") as f:
        f.write(HEADER % ("dictionary", "gasProperties")
                + "equationOfState { type none; }\n")
    with open(os.path.join(const, "g"), "w") as f:
        f.write(HEADER % ("uniformDimensionedVectorField", "g")
                + "dimensions [0 1 -2 0 0 0 0];\nvalue (0 %r 0);\n" % -G)
    ctrl = os.path.join(case, "system", "controlDict")
    set_entry(ctrl, "deltaT", DT)
    set_entry(ctrl, "endTime", end)
    set_entry(ctrl, "writeInterval", WRITE)
    testlib.run(case, "blockMesh")
    rc, out = testlib.run(case, "mppicDenseFoam")
    name = os.path.basename(case)
    if fused:
        m = re.search(r"fused pass: ([\d.e+-]+)% of", out)
        share = float(m.group(1)) if m else 0.0
        check("restitution.%s.oneLoop" % name, share > 50,
              "(%.1f%% of chunk moves in the fused pass's one loop)" % share)
    else:
        check("restitution.%s.twoPasses" % name,
              "Parcel pass: two passes" in out, "(fusedParcelPass false)")
    return case


def flights(x, v, e, end):
    """Analytic flights of a point particle from (x, v) at t = 0 to end:
    (start, stop, h, impact speed at stop, wall at stop) per flight."""
    out, t = [], 0.0
    while t < end:
        h = x + v*v/(2*G)
        if v > 0 and h > TOP:                    # reaches the top wall
            vw = math.sqrt(v*v - 2*G*(TOP - x))
            tau = (v - vw)/G
            wall, x, v = "top", TOP, -e*vw
        else:                                    # falls to the bottom
            vw = math.sqrt(v*v + 2*G*x)
            tau = (v + vw)/G
            wall, x, v = "bottom", 0.0, e*vw
        if tau < 1e-6:                           # at rest (Zeno time)
            out.append((t, math.inf, h, 0.0, None))
            break
        out.append((t, t + tau, h, vw, wall))
        t += tau
    return out


def bounds(fl, e, v0):
    """The bound on |h measured - h analytic| in each flight."""
    err = abs(v0)*DT/2          # H~ at t = 0 is h - v0 dt/2
    out = []
    for (t0, t1, h, vw, wall) in fl:
        vmax = math.sqrt(2*G*(h + err)) + G*DT
        out.append(err + vmax*DT/2 + SPREAD + 1e-9)
        vhit = vw + math.sqrt(2*G*err) + 2*G*DT
        err = e*e*err + (1 + e*e)*vhit*DT
    return out


def measure(case, e, end):
    """Checks of one run; returns the parcels of every written time."""
    ana = {}
    for n, (name, x0, v0) in GROUPS.items():
        fl = flights(x0, v0, e, end + WRITE)
        ana[n] = (fl, bounds(fl, e, v0))
    worst = {n: 0.0 for n in GROUPS}       # max |error|/bound
    err = {n: 0.0 for n in GROUPS}         # max |error| [m]
    rel = {n: [] for n in GROUPS}          # bound/h
    points = {n: 0 for n in GROUPS}
    counts, runs = True, {}
    for td in foamio.times(case)[1:]:
        t = float(td)
        p = foamio.parcels(case, t)
        x, vy, typeId = p["axialPosition"], p["U"][:, 1], p["typeId"]
        runs[td] = p
        for n in GROUPS:
            sel = typeId == n
            counts = counts and int(sel.sum()) == 256
            fl, bd = ana[n]
            k = next(i for i, f in enumerate(fl) if f[0] <= t < f[1])
            if t - fl[k][0] < MARGIN or fl[k][1] - t < MARGIN:
                continue
            h = x[sel] + vy[sel]**2/(2*G)
            e_max = float(np.max(np.abs(h - fl[k][2])))
            worst[n] = max(worst[n], e_max/bd[k])
            err[n] = max(err[n], e_max)
            rel[n].append(bd[k]/fl[k][2])
            points[n] += 1
    check("restitution.%s.parcels" % os.path.basename(case), counts,
          "(256 parcels in each group at every written time)")
    for n, (name, x0, v0) in GROUPS.items():
        fl = ana[n][0]
        walls = [f[4] for f in fl if f[1] <= end]
        check("restitution.%s.%s" % (os.path.basename(case), name),
              points[n] >= 5 and worst[n] <= 1,
              "(e %g, from %g m at %g m/s: %d bounces (%s), h = x + v^2/2g"
              " against the analytic at %d written times: max |error|"
              " %.2e m, %.2f of the bound (%.3f-%.3f%% of h))"
              % (e, x0, v0, len(walls), ", ".join(
                  "%s %.4f m" % (w, f[2]) for w, f in zip(walls, fl[1:])),
                 points[n], err[n], worst[n], 100*min(rel[n] or [0]),
                 100*max(rel[n] or [0])))
    return runs


def main():
    fused = measure(prepare("restitution_e0.8_fused", 0.8, True, 2.0), 0.8,
                    2.0)
    two = measure(prepare("restitution_e0.8_two", 0.8, False, 2.0), 0.8, 2.0)
    measure(prepare("restitution_e0.5_fused", 0.5, True, 0.8), 0.5, 0.8)

    # The two passes move parcels by the same formulae: round-off apart
    dx = 0.0
    for td, p in fused.items():
        q = two[td]
        for n in GROUPS:
            a = np.sort(p["axialPosition"][p["typeId"] == n])
            b = np.sort(q["axialPosition"][q["typeId"] == n])
            dx = max(dx, float(np.max(np.abs(a - b))) if a.size == b.size
                     else math.inf)
    check("restitution.fusedAgainstTwoPasses", dx < 1e-9,
          "(max position difference %.2e m over %d written times)"
          % (dx, len(fused)))
    testlib.finish()


if __name__ == "__main__":
    main()
