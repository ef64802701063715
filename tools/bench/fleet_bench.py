#!/usr/bin/python3
"""Fleet throughput: `ommgps batch` (one process) against `python3 -m ommgps.fleet` on a
LocalCluster of 1 and of 2 worker processes, on the same list of simulated 1 h trips. A
program that prints figures, not a timed test.

usage: tools/bench/fleet_bench.py [--build build] [--work /tmp/fleet-bench] [--trips 64]
                                  [--distinct 8] [--leg-m 2540] [--legs 5] [--workers 1,2]

It simulates `--distinct` trips (suburban, seeds 1..N) on one back-and-forth route of
`--legs` legs of `--leg-m` m, 150 m apart (5 x 2.54 km: about 1 h of a suburban bus), and
lists them round-robin as `--trips` trips with outputs of their own (CSV). The trips of one
simulation share its route, DTM and navigation files (the simulator's navigation data
depend on the seed): `--trips` / `--distinct` trips per setup.

Printed per run: the list's epochs, the wall and CPU time (user + system of every process
of the run: for the fleet also the client, scheduler and worker start-up), epochs per second
of wall time and of CPU time, and peak resident memory: of the batch process (rusage), and
of each Dask worker process (sampled every 50 ms with psutil).
"""
import argparse
import csv
import json
import os
import resource
import shutil
import subprocess
import sys
import time

import psutil

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def write_route(path, legs, leg_m, spacing_m=150.0):
    x0, y0 = 530000.0, 180000.0
    points = []
    for k in range(legs):
        xs = (x0, x0 + leg_m) if k % 2 == 0 else (x0 + leg_m, x0)
        points += [[xs[0], y0 + k * spacing_m], [xs[1], y0 + k * spacing_m]]
    with open(path, "w") as f:
        json.dump({"type": "FeatureCollection",
                   "crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::27700"}},
                   "features": [{"type": "Feature", "properties": {},
                                 "geometry": {"type": "LineString", "coordinates": points}}]}, f)


def simulate(cli, work, args):
    route = os.path.join(work, "route.geojson")
    write_route(route, args.legs, args.leg_m)
    folders = []
    for seed in range(1, args.distinct + 1):
        folder = os.path.join(work, "sim-%d" % seed)
        if not os.path.exists(os.path.join(folder, "scenario.json")):
            subprocess.run([cli, "simulate", "--route", route, "--out", folder, "--preset",
                            "suburban", "--seed", str(seed)], check=True, capture_output=True)
        folders.append(folder)
    return folders


def write_list(path, folders, trips):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["id", "obs", "odometer", "out", "route", "dtm", "nav", "pulses_per_metre"])
        for i in range(trips):
            sim = folders[i % len(folders)]
            w.writerow(["trip%02d" % i, os.path.join(sim, "observations.rnx"),
                        os.path.join(sim, "odometer.csv"), "out/trip%02d.csv" % i,
                        os.path.join(sim, "route.gpkg"), os.path.join(sim, "dtm.tif"),
                        os.path.join(sim, "navigation.rnx"), 4])


def epochs_of(summary):
    with open(summary) as f:
        return sum(int(r["epochs"]) for r in csv.DictReader(f) if r["status"] == "ok")


def run_batch(cli, folder, trips_csv):
    start = time.perf_counter()
    child = subprocess.Popen([cli, "batch", "--quiet", "--trips", trips_csv, "--summary",
                              os.path.join(folder, "summary.csv")])
    _, status, usage = os.wait4(child.pid, 0)
    wall = time.perf_counter() - start
    assert status == 0, "ommgps batch failed"
    return wall, usage.ru_utime + usage.ru_stime, {"batch": usage.ru_maxrss / 1024.0}


def worker_processes(root):
    """The Dask worker processes of the fleet: its children that multiprocessing spawned
    (LocalCluster's nannies run inside the fleet process), not its resource tracker."""
    out = []
    for p in root.children(recursive=True):
        try:
            if "spawn_main" in " ".join(p.cmdline()):
                out.append(p)
        except psutil.Error:
            pass
    return out


def run_fleet(build, folder, trips_csv, workers):
    env = dict(os.environ, PYTHONPATH=os.path.join(build, "python"))
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    child = subprocess.Popen(["/usr/bin/python3", "-m", "ommgps.fleet", "--quiet", "--local",
                              str(workers), "--trips", trips_csv, "--summary",
                              os.path.join(folder, "summary.csv")], env=env)
    root = psutil.Process(child.pid)
    peaks = {}
    while child.poll() is None:
        for p in worker_processes(root):
            try:
                peaks[p.pid] = max(peaks.get(p.pid, 0.0), p.memory_info().rss / 2**20)
            except psutil.Error:
                pass
        time.sleep(0.05)
    wall = time.perf_counter() - start
    assert child.returncode == 0, "the fleet failed"
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime + after.ru_stime) - (before.ru_utime + before.ru_stime)
    return wall, cpu, {"worker %d" % i: mb for i, mb in enumerate(sorted(peaks.values()))}


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--build", default=os.path.join(ROOT, "build"))
    p.add_argument("--work", default="/tmp/fleet-bench")
    p.add_argument("--trips", type=int, default=64)
    p.add_argument("--distinct", type=int, default=8)
    p.add_argument("--legs", type=int, default=5)
    p.add_argument("--leg-m", type=float, default=2540.0)
    p.add_argument("--workers", default="1,2")
    args = p.parse_args()
    build = os.path.abspath(args.build)
    cli = os.path.join(build, "tools", "ommgps", "ommgps")
    os.makedirs(args.work, exist_ok=True)
    folders = simulate(cli, args.work, args)
    with open(os.path.join(folders[0], "scenario.json")) as f:
        duration = json.load(f).get("summary", {}).get("duration_s")
    trips_csv = os.path.join(args.work, "trips.csv")
    write_list(trips_csv, folders, args.trips)
    runs = [("ommgps batch", lambda d: run_batch(cli, d, trips_csv))]
    for n in (int(w) for w in args.workers.split(",")):
        runs.append(("fleet --local %d" % n, lambda d, n=n: run_fleet(build, d, trips_csv, n)))
    print("%d trips (%d distinct simulations, first %s s long), %d cores" %
          (args.trips, args.distinct, duration, os.cpu_count()))
    print("%-18s %9s %8s %8s %10s %10s  %s" % ("run", "epochs", "wall s", "cpu s", "epochs/s",
                                              "epochs/cpu", "peak MB per process"))
    for name, run in runs:
        folder = os.path.join(args.work, name.replace(" ", "_").replace("-", ""))
        shutil.rmtree(os.path.join(args.work, "out"), ignore_errors=True)
        os.makedirs(folder, exist_ok=True)
        wall, cpu, peaks = run(folder)
        epochs = epochs_of(os.path.join(folder, "summary.csv"))
        print("%-18s %9d %8.2f %8.2f %10.0f %10.0f  %s" % (
            name, epochs, wall, cpu, epochs / wall, epochs / cpu,
            ", ".join("%s %.1f" % kv for kv in sorted(peaks.items()))))
        sys.stdout.flush()


if __name__ == "__main__":
    main()
