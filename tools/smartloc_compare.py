#!/usr/bin/python3
"""OMMGPS against rnx2rtkp on the smartLoc Berlin Potsdamer Platz car trip, in one run.

Converts the data set (tools/smartloc_convert.py), matches it with `ommgps match` (route =
the reference path with no offset, the stand-in DTM from the reference heights, odometer =
integrated wheel speed), solves the same RINEX with rnx2rtkp single point positioning
(mask 15, broadcast ionosphere and Saastamoinen set explicitly, GPS+GLONASS), and prints the
mean horizontal error against the NovAtel reference on the epochs rnx2rtkp solves, for the
paper mode and the post-processing mode.

Usage: tools/smartloc_compare.py OMMGPS_EXE DATASET_DIR WORK_DIR [--param NAME=VALUE...]
(the trailing options are passed on to `ommgps match`)
"""

import os
import sqlite3
import subprocess
import sys

import numpy as np
from osgeo import osr

T0 = 11 * 3600 + 10 * 60 + 41.7  # first epoch, seconds of the GPS day (libRSF t = 0)


def seconds(hms):
    h, m, s = hms.split(":")
    return int(h) * 3600 + int(m) * 60 + float(s) - T0


def ecef_to_utm33():
    """WGS 84 ECEF to UTM zone 33N (the smartLoc route's CRS), x/y in that order."""
    ecef, utm = osr.SpatialReference(), osr.SpatialReference()
    ecef.ImportFromEPSG(4978)
    utm.ImportFromEPSG(32633)
    for s in (ecef, utm):
        s.SetAxisMappingStrategy(osr.OAMS_TRADITIONAL_GIS_ORDER)
    return osr.CoordinateTransformation(ecef, utm)


def main(exe, data, work, *match_options):
    here = os.path.dirname(os.path.abspath(__file__))
    subprocess.run([sys.executable, os.path.join(here, "smartloc_convert.py"), data, work], check=True)
    obs = os.path.join(data, "Berlin_Potsdamer_Platz.obs")
    navs = [os.path.join(data, n) for n in ("brdc1580.16n", "brdc1580.16g")]
    j = lambda n: os.path.join(work, n)
    subprocess.run([exe, "match", "--route", j("route.geojson"), "--dtm", j("dtm.tif"), "--geoid", "none",
                    "--obs", obs, "--nav", navs[0], "--nav", navs[1], "--odometer", j("odometer.csv"),
                    "--beacons", j("beacons.csv"), "--truth", j("truth.csv"), "--param", "offset_m=0",
                    "--param", "antenna_height_m=0", "--param", "systems=G,R", "--out", j("match.gpkg"),
                    "--report", j("report.json"), "--quiet", *match_options], check=True)
    with open(j("spp.conf"), "w") as f:
        f.write("pos1-posmode=single\npos1-elmask=15\npos1-ionoopt=brdc\npos1-tropopt=saas\n"
                "pos1-navsys=5\nout-solformat=xyz\n")
    subprocess.run(["rnx2rtkp", "-k", j("spp.conf"), "-o", j("rnx2rtkp.pos"), obs] + navs, check=True,
                   stderr=subprocess.DEVNULL)

    gt = [l.split() for l in open(os.path.join(data, "Berlin_Potsdamer_Platz_GT.txt")) if l.startswith("point3")]
    t = np.array([float(r[1]) for r in gt])
    to_utm = ecef_to_utm33()
    grid = np.array([to_utm.TransformPoint(*[float(v) for v in r[2:5]])[:2] for r in gt])
    truth = lambda tt: np.array([np.interp(tt, t, grid[:, 0]), np.interp(tt, t, grid[:, 1])])
    err = lambda tt, xy: float(np.hypot(*(np.asarray(xy) - truth(tt))))

    rtk = {}
    for line in open(j("rnx2rtkp.pos")):
        if not line.startswith("%"):
            p = line.split()
            tt = seconds(p[1])
            rtk[round(tt, 1)] = err(tt, to_utm.TransformPoint(float(p[2]), float(p[3]), float(p[4]))[:2])
    con = sqlite3.connect(j("match.gpkg"))
    tracks = {}
    for layer in ("positions", "postprocessed"):
        tracks[layer] = {round(seconds(tm[11:]), 1): err(seconds(tm[11:]), (x, y))
                         for tm, x, y in con.execute("select time, x, y from %s" % layer)
                         if x is not None}  # an epoch without a position has NULL x, y
    common = [k for k in rtk if all(k in tr for tr in tracks.values())]
    ref = np.mean([rtk[k] for k in common])
    print("smartLoc Berlin Potsdamer Platz, %d epochs in all, %d solved by rnx2rtkp" % (len(t), len(rtk)))
    print("  on those %d epochs, mean horizontal error against the NovAtel reference:" % len(common))
    print("    rnx2rtkp single point         %6.2f m" % ref)
    for layer, name in (("positions", "OMMGPS, paper mode"), ("postprocessed", "OMMGPS, post-processing")):
        m = np.mean([tracks[layer][k] for k in common])
        print("    %-28s %6.2f m  (%.2f x rnx2rtkp)" % (name, m, m / ref))
    for layer, name in (("positions", "paper mode"), ("postprocessed", "post-processing")):
        print("  OMMGPS %s on all %d epochs: %.2f m" % (name, len(tracks[layer]), np.mean(list(tracks[layer].values()))))


if __name__ == "__main__":
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    main(*sys.argv[1:])
