#!/usr/bin/env python3
"""The headless test: installs the plugin (C++ module and Python shim) into a temporary
prefix, points qgis_process at it with QGIS_PLUGINPATH, and checks `list` and `run`.

usage: run_headless_test.py <cmake> <build dir> <work dir>
Exit 0: pass, 1: fail, 77: skipped (no qgis_process.bin), as ctest's SKIP_RETURN_CODE.
Debian's /usr/bin/qgis_process wrapper passes an option 3.22 rejects; the .bin works.
"""
import json
import math
import os
import shutil
import sqlite3
import sys

from qgis_environment import install_for_qgis_process, qgis_process, report

HERE = os.path.dirname(os.path.abspath(__file__))
ROUTE = os.path.join(HERE, "data", "route_27700.geojson")
GEOGRAPHIC_ROUTE = os.path.join(HERE, "data", "route_4326.geojson")
LEGS = [(100.0, 0.0), (0.0, 100.0), (150.0, 80.0)]  # ROUTE's legs (east, north), metres


def expected_offset_length():
    """2D length of the 5 m left offset of ROUTE with mitred joins: each leg shortens by
    5 tan(turn/2) at an inside (left) corner and lengthens by it at an outside one, so
    95 + (95 + 3) + (170 + 3) = 366 m."""
    lengths = [math.hypot(*leg) for leg in LEGS]
    for k in range(len(LEGS) - 1):
        (ax, ay), (bx, by) = LEGS[k], LEGS[k + 1]
        turn = math.atan2(ax * by - ay * bx, ax * bx + ay * by)  # > 0: left turn
        cut = 5.0 * math.tan(abs(turn) / 2.0) * (1 if turn > 0 else -1)
        lengths[k] -= cut
        lengths[k + 1] -= cut
    return sum(lengths)


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    cmake, build, work = sys.argv[1:]
    if not shutil.which("qgis_process.bin"):
        print("SKIP: qgis_process.bin is not installed")
        return 77
    shutil.rmtree(work, ignore_errors=True)
    env = install_for_qgis_process(cmake, build, work)
    checks = {}
    enable = qgis_process(env, "plugins", "enable", "ommgps")
    checks["the shim is found and enabled"] = enable.returncode == 0
    listing = qgis_process(env, "list").stdout
    checks["list shows the provider"] = "\nOMMGPS\n" in listing
    checks["list shows Build offset route"] = "ommgps:buildoffsetroute" in listing

    output = os.path.join(work, "offset.gpkg")
    run = qgis_process(env, "--json", "run", "ommgps:buildoffsetroute", "--",
                       "INPUT=" + ROUTE, "OFFSET=5", "OUTPUT=" + output)
    results = json.loads(run.stdout).get("results", {}) if run.returncode == 0 else {}
    length = results.get("LENGTH_2D")
    print("LENGTH_2D %s, expected %.6f" % (length, expected_offset_length()))
    checks["run writes the hand-computed route length"] = (
        length is not None and abs(length - expected_offset_length()) < 1e-6)
    styles = []
    if os.path.exists(output):
        with sqlite3.connect(output) as db:
            styles = db.execute("SELECT styleName FROM layer_styles WHERE useAsDefault").fetchall()
    checks["the GeoPackage carries its default style"] = styles == [("ommgps",)]

    bad = qgis_process(env, "run", "ommgps:buildoffsetroute", "--", "INPUT=" + GEOGRAPHIC_ROUTE,
                       "OUTPUT=" + os.path.join(work, "bad.gpkg"))
    print(bad.stdout[-600:], bad.stderr[-600:])
    checks["bad input fails cleanly, naming the fix"] = (
        bad.returncode == 1 and "EPSG:32630" in bad.stdout + bad.stderr)

    return report(checks)


if __name__ == "__main__":
    sys.exit(main())
