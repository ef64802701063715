#!/usr/bin/env python3
"""Issue 4 report: for each simulator preset and seed, the share of epochs with >= 4
satellites above 15 deg, plain SPP horizontal error (mean, 95th percentile) of `ommgps spp`
and of RTKLIB's rnx2rtkp on the same simulated files, and the odometer scale range.

usage: tools/sim_report.py ROUTE OUTDIR [--build DIR] [--dtm FILE] [--seeds 1,2,3]
"""
import argparse
import csv
import json
import math
import subprocess
from pathlib import Path

RTKLIB_CONF = ("pos1-posmode=single\npos1-elmask=15\npos1-ionoopt=brdc\npos1-tropopt=saas\n"
               "pos1-navsys=1\nout-solformat=xyz\n")


def enu_rotation(x, y, z):
    lon = math.atan2(y, x)
    lat = math.atan2(z, math.hypot(x, y) * (1 - 0.00669438))
    return lat, lon


def horizontal_error(sol, truth):
    lat, lon = enu_rotation(*truth)
    d = [s - t for s, t in zip(sol, truth)]
    east = -math.sin(lon) * d[0] + math.cos(lon) * d[1]
    north = (-math.sin(lat) * math.cos(lon) * d[0] - math.sin(lat) * math.sin(lon) * d[1] +
             math.cos(lat) * d[2])
    return math.hypot(east, north)


def stats(errors, epochs):
    if not errors:
        return "   n/a    n/a    0 %"
    e = sorted(errors)
    p95 = e[min(len(e) - 1, int(math.ceil(0.95 * len(e))) - 1)]
    return f"{sum(e) / len(e):6.1f} {p95:6.1f} {100 * len(e) / epochs:4.0f} %"


def truth_ecef(trip):
    with open(trip / "truth.csv") as f:
        return {r["time"][:19]: tuple(float(r[f"antenna_ecef_{c}"]) for c in "xyz")
                for r in csv.DictReader(f)}


def rtklib_errors(trip, truth):
    (trip / "rtklib.conf").write_text(RTKLIB_CONF)
    subprocess.run(["rnx2rtkp", "-k", str(trip / "rtklib.conf"), "-o", str(trip / "rtklib.pos"),
                    str(trip / "observations.rnx"), str(trip / "navigation.rnx")],
                   check=True, capture_output=True)
    errors = []
    for line in (trip / "rtklib.pos").read_text().splitlines():
        if not line or line.startswith("%"):
            continue
        f = line.split()
        key = f[0].replace("/", "-") + "T" + f[1][:8]
        if key in truth:
            errors.append(horizontal_error(tuple(map(float, f[2:5])), truth[key]))
    return errors


def ommgps_errors(exe, trip, truth):
    subprocess.run([exe, "spp", "--obs", str(trip / "observations.rnx"), "--nav",
                    str(trip / "navigation.rnx"), "--out", str(trip / "spp.csv")],
                   check=True, capture_output=True)
    errors = []
    with open(trip / "spp.csv") as f:
        for r in csv.DictReader(f):
            if r["x"] and r["time"][:19] in truth:
                sol = (float(r["x"]), float(r["y"]), float(r["z"]))
                errors.append(horizontal_error(sol, truth[r["time"][:19]]))
    return errors


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("route")
    ap.add_argument("outdir")
    ap.add_argument("--build", default="build")
    ap.add_argument("--dtm")
    ap.add_argument("--seeds", default="1,2,3")
    a = ap.parse_args()
    exe = str(Path(a.build) / "tools/ommgps/ommgps")
    print("preset         seed  >=4@15  | ommgps spp: mean  p95 solved | rnx2rtkp: mean  p95 "
          "solved | odometer C")
    for preset in ("open-sky", "suburban", "london-canyon"):
        for seed in a.seeds.split(","):
            trip = Path(a.outdir) / f"{preset}-{seed}"
            cmd = [exe, "simulate", "--route", a.route, "--out", str(trip), "--preset", preset,
                   "--seed", seed] + (["--dtm", a.dtm] if a.dtm else [])
            subprocess.run(cmd, check=True, capture_output=True)
            s = json.loads((trip / "scenario.json").read_text())["summary"]
            truth = truth_ecef(trip)
            n = s["epochs"]
            print(f"{preset:14s} {seed:>4s} {100 * s['share_epochs_4_sats_above_15deg']:6.1f} % | "
                  f"{stats(ommgps_errors(exe, trip, truth), n)} | "
                  f"{stats(rtklib_errors(trip, truth), n)} | "
                  f"{s['odometer_scale_min']:.4f}..{s['odometer_scale_max']:.4f}")


if __name__ == "__main__":
    main()
