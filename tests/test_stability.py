"""The fast part of the stability matrix (validation/stability.py): hard
time steps, extreme coefficients, uneven parcel sampling and the tertiary
mixture, each run checked from its written files.

Per run:
- <run>.run: the outcome the run states below: it holds (runs to endTime,
  the invariants true at every written time), or it stops with FOAM FATAL
  and the message given; anything else fails (a run expected to hold that
  stops, even cleanly; a stop with another message; a crash);
- the invariants at every written time, tolerances as in stability.py:
  finite (no nan/inf: none is acceptable), inside (every parcel in [0, 1] m:
  exact, the walls reflect), bounded (0 <= theta < alphaPacked (1 + packingTolerance), or < 1
  without a stress model; -1e-15 allowed for the round-off of the hat
  weights), particles (the sorted nParticle lists identical at every time:
  exact, parcels carry fixed N_p), gasMass (relative drift < 1e-11: gas
  continuity in flux form conserves the gas mass to round-off, ~1e-16 per
  step, plus ~1e-16 of 17-digit ascii writing), gasPositive (eps rho_G > 0
  in every cell: a negative gas density is a failed step);
- the analytic answers where the problem has one; the tolerance of each is
  given beside the run below (and derived in stability.py's check).  They
  are checked for every run expected to hold, whatever its outcome (a
  time it did not reach fails as not measurable), and for a run expected
  to stop on the times before the stop where the matrix says so (D0's free
  fall).
"""
import copy
import os

import testlib
from testlib import check
import stability

ROOT = os.path.join(testlib.SCRATCH, "stability")

# Expected outcomes: the run holds, or it stops with FOAM FATAL and the
# first lines of the message contain the text given (the solver's two
# checks of every step: stability.py's docstring)
HOLDS = "holds"
NOT_PHYSICAL = ("stops", "The solution is no longer finite or physical")
OVERPACKED = ("stops", "exceeds close packing alphaPacked")
# Far past the scheme's limit (parcel Courant 4-6, acoustic 2e4-4e4) the
# failing step both over-packs a cell and leaves a negative gas density or
# only one of them, as the round-off of the step has it: either check stops
# it, at the same time
FAILED_STEP = ("stops", ("exceeds close packing alphaPacked",
                         "The solution is no longer finite or physical"))


def select():
    specs = {s["name"]: s for s in stability.matrix()}
    out = []

    def take(name, expect=HOLDS, **changes):
        s = copy.deepcopy(specs[name])
        s.update(changes)
        s["expect"] = expect
        out.append(s)

    # Sound wave at the paper's dt (mixture Courant 3.5, gas 45) and at
    # mixture Courant 50: wall pressure within 2% of the amplitude of the
    # backward-Euler standing mode (period error 1e-4 accumulated over 6
    # periods is 0.4%; parcel sampling and the nonlinear terms stay below)
    take("sound_dt0.003")
    take("sound_dt0.0423")
    # Dispersed slug at dt 2e-3 (acoustic Courant 19) and on 250 cells at
    # parcel Courant 10 and 50: slug velocity within 0.5% of 0.09966 m/s
    # (the tolerance; the paper's own error is 0.6%)
    take("slug_dt0.002")
    take("slug250_dt0.4")
    # at parcel Courant 50 the gas density goes negative in the first step
    take("slug250_dt2", expect=NOT_PHYSICAL)
    # Sedimentation at dt 0.1 (acoustic Courant 1900, parcel 1) and dt 1
    # (parcel 5), to 60 s: top edge A at 2 s and 5 s within one cell of the
    # drift flux (the shock is captured over about a cell); final bed:
    # wall-cell theta within 0.5% of the static bed sampled by the hats,
    # its theta = 0.35 level within one cell; at rest (max |v| < 1e-4 m/s);
    # no growth (the largest step speed and the kinetic energy of the last
    # 5 s at most 1.1 times those of the 5 s before)
    take("sed_dt0.1")
    # at dt 1 the bed overshoots close packing as it forms (about 13 s)
    take("sed_dt1", expect=FAILED_STEP)
    # problem 8 at dt 0.5 with the conservative coupling and the
    # interpolated void fraction: the filter response 0.9 of a bed at rest
    # (doc/scheme.md 5.2.3) holds it (with one response 0.1 it over-packed
    # the wall cell at 11.5 s); to 60 s, the bed's checks as at dt 0.1
    take("sed_dt0.5_conservative")
    # D = 1e20: no slip, the slug only sinks by the adiabatic compression of
    # the gas (4 mm), within 10%
    take("D1e20")
    # D = 0 to 2 s: free fall, mean velocity -g(1 - rho_G/rho_s)t at 0.3 s
    # within 1% (displaced-gas pressure gradient ~1e-3); the layer lands at
    # about 2.7 m/s, which the paper's linearised stress lets past close
    # packing (0.35 s) and the automatic re-linearisation at close packing
    # holds (packingIterations, doc/scheme.md 5.1): at 2 s the particles'
    # centroid is within a cell of the static bed's. Every coupling, and
    # without the re-linearisation the old stop
    take("D0", endTime=2.0, checks=[stability.free_fall, stability.landed])
    take("D0_conservative", endTime=2.0,
         checks=[stability.free_fall, stability.landed])
    s = copy.deepcopy(specs["D0"])
    s.update(name="D0_packingIterations0", endTime=1.0, expect=OVERPACKED,
             checks=[stability.free_fall])
    s["cloud"] = dict(s.get("cloud", {}), packingIterations=0)
    out.append(s)
    # Uniform theta = 0.99 alphaPacked without gravity: an equilibrium,
    # theta unchanged and parcels at rest to 1e-9 (round-off times G)
    take("pack0.7_g0", endTime=2.0)
    # A layer at theta 0.693 = 0.99 alphaPacked under gravity: static bed
    # (0.5% / one cell, as above) and at rest
    take("pack0.7_bed")
    # One parcel: terminal velocity within 0.5%, lands and rests in the
    # wall half cell
    take("oneParcel")
    # 1 parcel per cell on the cell centres, parcels on faces, on faces and
    # centres: A at 2 s and 5 s within one cell, to 10 s
    for name in ("perCell1", "onFaces", "facesCentres"):
        take(name, endTime=10.0,
             checks=stability.sediment_checks(final=False))
    # parcels exactly on the walls (x = 0 and x = 1): A within one cell
    take("onWalls", endTime=10.0,
         checks=stability.sediment_checks(final=False))
    # Empty cells between one-cell layers: static bed sampled by the hats
    # (a bed 1.5 cells thick) and at rest at 30 s
    take("emptyCells")
    # Ps 500 with stressInterpolation sparse: the static bed (wall theta
    # within 0.5%, theta 0.35 level within a cell), at rest; the paper's
    # face force rests at 0.31 on a saw-tooth stress (validation table)
    take("Ps500_sparse")
    # 1600 cells, 20 parcels per cell: the slug stays smooth (std theta
    # below the noise of randomly placed parcels) with sparse and linear
    take("fine1600_sparse")
    take("fine1600_linear")
    # Tertiary mixture (problem 10, case A) at dt 0.05: the clear/small
    # interface within 5% of the drift-flux speed (one cell of smearing
    # difference over the 0.17 m it travels in 40 s)
    take("tertiary_dt0.05")
    # Collision damping (relaxation, nonEquilibrium e 0.9; stability.py's
    # group damping). D = 0: the damping keeps each cell's particle
    # momentum, so the mean velocity of the free fall at 0.3 s stays within
    # 1% of -g(1 - rho_G/rho_s)t, as without damping, and the layer lands.
    # Whether it gets there turns on round-off (doc/scheme.md 5.1: with
    # deltaT 1e-3 (1 + k 1e-10), k = 0 to 5, two of six runs stop before
    # 2 s): a change of the last bits anywhere can flip this row
    take("D0_damped", endTime=2.0,
         checks=[stability.free_fall, stability.landed])
    # damping between species of different sizes: problem 9's large top
    # edge and clear/small interface within 5% of the drift flux; problem
    # 10's clear/small interface within 5%, and at 400 s its three species
    # separated in the order of their radii and every parcel at rest
    # (< 1e-4 m/s, none allowed to stray)
    take("binary_fronts_damped")
    take("tertiary_rest_damped")
    # Open column ends (group open ends: the bed of the fluidizationCurve
    # tutorial on its distributor). Inlet velocity 0 writes what the closed
    # column writes, bit for bit
    take("inlet0")
    # just below and above U_mf, at 2 U_mf with dt 0.5 and after a sudden
    # start at 30 s: the pressure drop across the bed is W - tau_in within
    # 0.5% (the mixture balance of a bed at rest), the surface within one
    # cell of the steady ODE bed; below U_mf the bed is at rest
    take("bed0.9Umf")
    take("bed1.1Umf")
    take("bed_dt0.5")
    take("bed_start")
    # dt 1 over-packs the bed as it expands (30 s); dt 2 fails a step too
    # (a negative gas density, or a cell over-packed, about 30 s; not
    # written)
    # (the paper's scheme; with the default coupling dt 1 holds, with
    # dp/(W - tau_in) 1.015: stability.md)
    take("bed_dt1_face", expect=OVERPACKED)
    take("bed_dt2", expect=FAILED_STEP)
    # above the terminal velocity (2 v_t): the bed packs against an outlet
    # that reflects (every parcel within its top 0.3 m, 100 s), or leaves through
    # one that does not, also switched on under a settled bed: inside + left
    # = initial at every write, and the column empty at the end
    # (bed2vt_reflect's pressure at the distributor, 51% above the steady
    # gas momentum through its own packed bed, is the face coupling's
    # segment packing, reported in stability.md, not asserted here)
    take("bed2vt_reflect", checks=[stability.packed_at_outlet])
    take("bed2vt_leave")
    # switched on under a settled bed and at 5 v_t, the paper's scheme:
    # with the default coupling 97 parcels stay below the outlet at 20 s,
    # and the 5 v_t plug stops as it leaves (a negative gas density at
    # 2.7 s; stability.md, doc/scheme.md 5.2.3)
    take("bed_start2vt_leave_face")
    # at 5 v_t the bed is lifted as a packed plug and leaves completely,
    # with the automatic re-linearisation at close packing
    # (packingIterations; without it the plug over-packs at the outlet,
    # 2.6 s) and with stressIterations 3 (stability.md: at dt 5e-5 the plug
    # stays)
    take("bed5vt_leave_it0_dt0.001_face")
    take("bed5vt_leave_it3_dt0.001_face")
    return out


def as_expected(r, expect):
    """(outcome as expected, what was expected)."""
    if expect == HOLDS:
        return r["outcome"] == "holds", "expected to hold"
    messages = expect[1] if isinstance(expect[1], tuple) else (expect[1],)
    return (r["outcome"].startswith("stops (FATAL)")
            and any(m in (r["fatal"] or "") for m in messages),
            "expected to stop with FOAM FATAL '%s'" % "' or '".join(messages))


def main():
    for spec in select():
        r = stability.run_one(spec, ROOT)
        name = r["name"]
        ok, want = as_expected(r, spec["expect"])
        check(name + ".run", ok,
              "(%s; %s; %s; Courant parcel %s, acoustic %s; %.1f s)"
              % (spec["what"], want, r["outcome"] + (": " + r["fatal"][:160]
                                                     if r["fatal"] else ""),
                 stability.fmt_co(r["CoParcel"]),
                 stability.fmt_co(r["CoAcoustic"]), r["wall"]))
        for k, v in r["invariants"].items():
            check("%s.%s" % (name, k), v["ok"], "(%s)" % v["text"])
        for a in r["analytic"]:
            check("%s.%s" % (name, a["label"]), a["ok"], "(%s)" % a["text"])


if __name__ == "__main__":
    main()
    testlib.finish()
