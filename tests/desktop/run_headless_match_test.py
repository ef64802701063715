#!/usr/bin/env python3
"""qgis_process runs Match trip to route on the sample trip and writes the positions
`ommgps match` writes on the same files: installs the plugin into a temporary prefix,
simulates a trip on data/sample-route.geojson with `ommgps simulate`, matches it with
`ommgps match` and with `qgis_process.bin run ommgps:matchtrip`, and compares the two
positions tables feature by feature (time, source, x, y to 1e-6 m).

usage: run_headless_match_test.py <cmake> <build dir> <ommgps executable> <work dir>
Exit 0: pass, 1: fail, 77: skipped (no qgis_process.bin), as ctest's SKIP_RETURN_CODE.
"""
import json
import os
import shutil
import sqlite3
import subprocess
import sys

from qgis_environment import install_for_qgis_process, qgis_process, report

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
ROUTE = os.path.join(SOURCE, "data", "sample-route.geojson")
DTM = os.path.join(SOURCE, "data", "sample-dtm.tif")


def positions(gpkg, table):
    """(time, source, x, y) of the positioned epochs, in epoch order."""
    with sqlite3.connect(gpkg) as db:
        return db.execute("SELECT time, source, x, y FROM \"%s\" WHERE x IS NOT NULL "
                          "ORDER BY fid" % table).fetchall()


def same(a, b):
    return (len(a) == len(b) and len(a) > 0 and
            all(p[:2] == q[:2] and abs(p[2] - q[2]) < 1e-6 and abs(p[3] - q[3]) < 1e-6
                for p, q in zip(a, b)))


def main():
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    cmake, build, ommgps, work = sys.argv[1:]
    if not shutil.which("qgis_process.bin"):
        print("SKIP: qgis_process.bin is not installed")
        return 77
    shutil.rmtree(work, ignore_errors=True)
    env = install_for_qgis_process(cmake, build, work)
    trip = os.path.join(work, "trip")
    subprocess.run([ommgps, "simulate", "--route", ROUTE, "--dtm", DTM, "--out", trip,
                    "--preset", "london-canyon", "--seed", "5"], check=True, capture_output=True)
    files = {name: os.path.join(trip, name) for name in
             ("route.gpkg", "dtm.tif", "observations.rnx", "navigation.rnx", "odometer.csv",
              "beacons.csv")}
    cli_out = os.path.join(work, "cli.gpkg")
    subprocess.run([ommgps, "match", "--route", files["route.gpkg"], "--dtm", files["dtm.tif"],
                    "--obs", files["observations.rnx"], "--nav", files["navigation.rnx"],
                    "--odometer", files["odometer.csv"], "--pulses-per-metre", "4",
                    "--beacons", files["beacons.csv"], "--out", cli_out, "--quiet"], check=True)

    checks = {}
    checks["the shim is found and enabled"] = (
        qgis_process(env, "plugins", "enable", "ommgps").returncode == 0)
    plugin_out = os.path.join(work, "positions.gpkg")
    run = qgis_process(env, "--json", "run", "ommgps:matchtrip", "--",
                       "INPUT=" + files["route.gpkg"], "DTM=" + files["dtm.tif"],
                       "OBSERVATIONS=" + files["observations.rnx"],
                       "NAVIGATION=" + files["navigation.rnx"],
                       "ODOMETER=" + files["odometer.csv"], "PULSES_PER_METRE=4",
                       "BEACONS=" + files["beacons.csv"], "OUTPUT=" + plugin_out,
                       "RAW_FIXES=" + os.path.join(work, "raw.gpkg"))
    print(run.stdout[-1500:], run.stderr[-1500:])
    results = json.loads(run.stdout).get("results", {}) if run.returncode == 0 else {}
    cli = positions(cli_out, "positions")
    plugin = positions(plugin_out, "positions") if os.path.exists(plugin_out) else []
    print("positions: ommgps match %d, qgis_process %d; epochs %s" %
          (len(cli), len(plugin), results.get("TOTAL_EPOCHS")))
    checks["qgis_process run succeeds"] = run.returncode == 0
    checks["the same positions as ommgps match, feature by feature"] = same(cli, plugin)
    with sqlite3.connect(cli_out) as db:
        gps = db.execute("SELECT count(*) FROM positions WHERE source = 'gps'").fetchone()[0]
    checks["GPS_EPOCHS is the number of gps positions"] = results.get("GPS_EPOCHS") == gps
    checks["MEAN_ERROR is reported"] = isinstance(results.get("MEAN_ERROR"), float)
    return report(checks)


if __name__ == "__main__":
    sys.exit(main())
