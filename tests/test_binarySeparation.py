"""Whole-solver checks of mppicDenseFoam on problem 9, the separation of a
binary mixture (tutorials/binarySeparation, as shipped: 50 cells, 2 x 250
parcels, dt 5e-4 s).

Two runs of the tutorial, which differ only in their write times:
- 0-4 s written every 0.05 s: the front speeds against the multi-species
  drift flux of validation/driftflux.py (large foot 0.3996 m/s, large top
  edge 0.1549, clear/small interface 0.0524, small-only zone theta 0.1296),
  measured from the written alpha.small / alpha.large exactly as
  validation/binarySeparation.py does (same functions);
- 0-30 s written every 5 s: the separated, resting bed at 30 s.
Both: real particles conserved exactly per species, gas mass to 1e-12,
every parcel inside the column at every written time.

About 15 s.
"""
import os


import testlib
from testlib import check
import binarySeparation as bs
import driftflux


def conservation(case, name):
    testlib.check_conservation(case, name, nSpecies=2)


def test_fronts():
    case = testlib.copy_case("binarySeparation", "binarySeparationFronts")
    testlib.set_entries(os.path.join(case, "system", "controlDict"),
                        {"endTime": 4, "writeInterval": 0.05})
    testlib.run(case, "blockMesh")
    testlib.run(case, "mppicDenseFoam")
    ref = driftflux.binary_separation_reference()
    m = bs.measure_fronts(case, ref)
    # 5% (the brief's tolerance) on each front.  Measured on this setup:
    # foot +2.4% (extrapolated from theta levels 0.015-0.03 in the fan,
    # each within 2% of lambda(theta); the foot is resolved by few parcels),
    # large top edge -0.0%, clear/small -0.3% (fit over 1-4 s),
    # zone theta -0.1%.  Dropping the eps^-2.65 voidage factor or the
    # rho_G/rho_s buoyancy would move the top interfaces by far more.
    for key, name in (("large_foot_speed", "largeFoot"),
                      ("large_top_edge_speed", "largeTopEdge"),
                      ("clear_small_speed", "clearSmall"),
                      ("small_zone_theta", "smallZoneTheta")):
        err = m[key]/ref[key] - 1
        check("binary." + name, abs(err) < 0.05,
              "(%.5f vs drift flux %.5f, error %+.2f%%)" % (m[key], ref[key], 100*err))
    conservation(case, "binaryFronts")


def test_separated():
    case = testlib.copy_case("binarySeparation", "binarySeparation30s")
    testlib.set_entries(os.path.join(case, "system", "controlDict"),
                        {"writeInterval": 5})
    testlib.run(case, "blockMesh")
    testlib.run(case, "mppicDenseFoam")
    f = bs.measure_final(case, 30)
    bed = bs.static_bed_references(50)
    # Large below small: the centroids are a layer thickness (0.07 m) apart
    check("binary.largeBelowSmall30s",
          f["small_centroid"] - f["large_centroid"] > 0.05,
          "(centroids: large %.4f m, small %.4f m)"
          % (f["large_centroid"], f["small_centroid"]))
    # Separated layers share only the interface cell: the overlap of a
    # perfectly separated static bed sampled by the hat weights on this grid
    # is 0.113; a mixed bed would give up to 1
    check("binary.separated30s", f["overlap"] < 1.2*bed["overlap_grid"],
          "(overlap %.4f, sharp separated bed on the grid %.4f)"
          % (f["overlap"], bed["overlap_grid"]))
    # Interface height: the large volume 0.05 m3/m2 below it in the static
    # bed; one tenth of a cell (2 mm) on the grid-averaged reference
    err = abs(f["large_top_level"] - bed["large_top_level_grid"])
    check("binary.interfaceHeight30s", err < 2e-3,
          "(alpha.large 0.35 level %.4f m vs static bed %.4f m)"
          % (f["large_top_level"], bed["large_top_level_grid"]))
    # Near packing and at rest (lone parcels may hover above the bed top
    # with P_s > 0, doc/scheme.md 7.2; the bed itself is judged, as
    # problem 8's)
    check("binary.belowPacking30s", f["max_theta"] < 0.7,
          "(max theta %.4f < alphaPacked 0.7; wall cell %.4f, static bed %.4f)"
          % (f["max_theta"], f["wall_theta"], bed["wall_theta_grid"]))
    check("binary.bedAtRest30s", f["max_bed_parcel_speed"] < 1e-4,
          "(max speed of the parcels in the bed %.2e m/s; any parcel %.2e m/s)"
          % (f["max_bed_parcel_speed"], f["max_parcel_speed"]))
    conservation(case, "binary30s")


if __name__ == "__main__":
    test_fronts()
    test_separated()
    testlib.finish()
