"""python3 -m ommgps.fleet on a LocalCluster of 2 worker processes against `ommgps batch` on
the same 16 simulated trips (4 routes x 2 seeds, each listed twice; 2-5 min each): the same output files byte
for byte and one summary row per trip; a worker killed mid-trip; a broken trip."""
import csv
import json
import os
import signal
import subprocess
import time

import psutil
import pytest

from conftest import package_environment, run_cli

ROUTE_LEGS_M = [400, 550, 700, 850]  # the routes' first legs; each turns left for 300 m
SEEDS = [1, 2]


def write_route(path, leg_m):
    """A route in EPSG:27700: east for leg_m, then north for 300 m."""
    x0, y0 = 530000.0, 180000.0
    coordinates = [[x0, y0], [x0 + leg_m, y0], [x0 + leg_m, y0 + 300.0]]
    path.write_text(json.dumps({
        "type": "FeatureCollection",
        "crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::27700"}},
        "features": [{"type": "Feature", "properties": {},
                      "geometry": {"type": "LineString", "coordinates": coordinates}}]}))


@pytest.fixture(scope="module")
def trips(tmp_path_factory):
    """16 trips: 8 simulations (4 routes x 2 seeds), each listed twice with outputs of its
    own, so that pairs of trips share a route, DTM and navigation files (a setup)."""
    root = tmp_path_factory.mktemp("fleet")
    rows = []
    for r, leg in enumerate(ROUTE_LEGS_M):
        route = root / ("route%d.geojson" % r)
        write_route(route, leg)
        for seed in SEEDS:
            folder = root / ("r%d-s%d" % (r, seed))
            run_cli("simulate", "--route", route, "--out", folder, "--preset", "suburban",
                    "--seed", seed)
            for copy in ("a", "b"):
                name = "r%d-s%d%s" % (r, seed, copy)
                rows.append({"id": name, "obs": folder / "observations.rnx",
                             "odometer": folder / "odometer.csv", "out": "out/%s.csv" % name,
                             "route": folder / "route.gpkg", "dtm": folder / "dtm.tif",
                             "nav": folder / "navigation.rnx", "pulses_per_metre": 4,
                             "beacons": folder / "beacons.csv", "truth": folder / "truth.csv"})
    return root, rows


def write_list(folder, rows):
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / "trips.csv"
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    return path


def batch(folder, rows):
    """`ommgps batch` on the list: (exit status, stderr, summary rows)."""
    trips = write_list(folder, rows)
    run = run_cli("batch", "--quiet", "--trips", trips, "--summary", folder / "summary.csv",
                  check=False)
    return run.returncode, run.stderr, summary(folder)


def fleet_command(folder, rows):
    trips = write_list(folder, rows)
    return ["/usr/bin/python3", "-m", "ommgps.fleet", "--local", "2", "--quiet", "--trips",
            str(trips), "--summary", str(folder / "summary.csv")]


def fleet(folder, rows):
    run = subprocess.run(fleet_command(folder, rows), env=package_environment(),
                         capture_output=True, text=True, timeout=600)
    return run.returncode, run.stderr, summary(folder)


def summary(folder):
    """The summary's rows, cpu_s left out (the one column two runs do not share)."""
    with open(folder / "summary.csv") as f:
        lines = list(csv.reader(f))
    cpu = lines[0].index("cpu_s")
    return [row[:cpu] + row[cpu + 1:] for row in lines]


def outputs(folder):
    """{file name: bytes} of everything in the output folder (temporaries included)."""
    out = folder / "out"
    return {name: (out / name).read_bytes() for name in sorted(os.listdir(out))}


@pytest.fixture(scope="module")
def reference(trips, tmp_path_factory):
    root, rows = trips
    folder = tmp_path_factory.mktemp("batch")
    status, stderr, rows_out = batch(folder, rows)
    assert status == 0, stderr
    return outputs(folder), rows_out


def test_fleet_writes_what_batch_writes(trips, reference, tmp_path):
    _, rows = trips
    status, stderr, summary_rows = fleet(tmp_path, rows)
    assert status == 0, stderr
    expected_outputs, expected_summary = reference
    assert len(expected_outputs) == 16 * 5  # positions and four tables beside them
    assert outputs(tmp_path) == expected_outputs
    assert len(summary_rows) == 1 + 16 and summary_rows == expected_summary
    assert all(row[1] == "ok" for row in summary_rows[1:])


def temporary_holder(processes, out):
    """A process of the fleet holding a temporary output of a trip open: mid-trip."""
    for p in processes:
        try:
            if any(os.path.dirname(f.path) == out and ".tmp" in f.path for f in p.open_files()):
                return p
        except psutil.Error:
            continue
    return None


def test_a_worker_killed_mid_trip_changes_nothing(trips, reference, tmp_path):
    _, rows = trips
    run = subprocess.Popen(fleet_command(tmp_path, rows), env=package_environment(),
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    out = str(tmp_path / "out")
    killed = None
    while run.poll() is None and killed is None:
        holder = temporary_holder(psutil.Process(run.pid).children(recursive=True), out)
        if holder is not None:
            os.kill(holder.pid, signal.SIGKILL)
            killed = holder.pid
        time.sleep(0.002)
    stdout, stderr = run.communicate(timeout=600)
    assert killed is not None, "every trip ended before a worker could be killed"
    assert run.returncode == 0, stderr
    assert "temporary file(s) left by lost workers" in stderr  # the killed run's, removed
    expected_outputs, expected_summary = reference
    assert outputs(tmp_path) == expected_outputs  # no temporary left, no file partial
    assert summary(tmp_path) == expected_summary  # 16 rows, one per trip


def test_a_broken_trip_is_reported_and_the_others_complete(trips, reference, tmp_path):
    _, rows = trips
    broken = [dict(r) for r in rows]
    broken[5]["id"] = "broken"
    broken[5]["odometer"] = tmp_path / "no-such-odometer.csv"
    status, stderr, summary_rows = fleet(tmp_path / "fleet", broken)
    batch_status, batch_stderr, batch_rows = batch(tmp_path / "batch", broken)
    assert status == 1 and batch_status == 1
    message = batch_stderr.strip().split("ommgps batch: ", 1)[1]
    assert message.startswith("trip 'broken' (line 7 of the list): ")
    assert "ommgps.fleet: " + message in stderr.splitlines()
    assert summary_rows == batch_rows and len(summary_rows) == 17
    assert [r[0] for r in summary_rows[1:] if r[1] != "ok"] == ["broken"]
    expected_outputs, _ = reference
    got = outputs(tmp_path / "fleet")
    assert len(got) == 15 * 5
    assert all(expected_outputs[name] == data for name, data in got.items())


def test_trips_of_a_setup_go_to_one_worker():
    from ommgps.fleet import assign_workers

    keys = ["a"] * 5 + ["b"] * 3 + ["c"] * 3 + ["d"]
    placed = assign_workers(keys, ["w1", "w2"])
    assert placed == {"a": "w1", "b": "w2", "c": "w2", "d": "w1"}  # 6 trips each


def test_a_bad_trip_list_fails_as_batch_does_before_any_cluster_starts(tmp_path):
    trips = tmp_path / "trips.csv"
    trips.write_text("id,obs,odometer\nt1,a.rnx,o.csv\n")  # no out column
    batch_run = run_cli("batch", "--trips", trips, check=False)
    run = subprocess.run(["/usr/bin/python3", "-m", "ommgps.fleet", "--trips", str(trips)],
                         env=package_environment(), capture_output=True, text=True, timeout=120)
    assert batch_run.returncode == run.returncode == 1
    message = batch_run.stderr.split("ommgps batch: ", 1)[1]
    assert "expected the columns" in message and run.stderr == "ommgps.fleet: " + message
