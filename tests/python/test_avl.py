"""The tight estimator on a transit agency's AVL pings (../shared/data/wmata-bus-avl-gtfs):
one WMATA bus trip's GTFS-realtime vehicle positions, about every 30 s, without an odometer,
on its GTFS shape. The operator snapped most pings onto the shape, so there is no truth;
the pings within 1 m of it stand in, their chainage found here, independently, on the shape
projected by GDAL's OSR."""
import datetime
import os
import subprocess

import numpy as np
import pytest

import ommgps
from conftest import package_environment, run_cli

TRIP = 11407100  # the feed's longest trip: 263 pings on shape C53:51, 15.9 km


def utm18(lon, lat):
    from osgeo import osr
    wgs84, utm = osr.SpatialReference(), osr.SpatialReference()
    wgs84.ImportFromEPSG(4326)
    utm.ImportFromEPSG(32618)
    for srs in (wgs84, utm):
        srs.SetAxisMappingStrategy(osr.OAMS_TRADITIONAL_GIS_ORDER)
    to_utm = osr.CoordinateTransformation(wgs84, utm)
    return np.array([to_utm.TransformPoint(a, b)[:2] for a, b in zip(lon, lat)])


def foot_chainage(line, point, near_s, window_m=200.0):
    """The chainage and distance of point's foot on the polyline within window_m of near_s."""
    seg = np.diff(line, axis=0)
    length = np.linalg.norm(seg, axis=1)
    start = np.concatenate([[0.0], np.cumsum(length)])
    near = np.flatnonzero((start[1:] >= near_s - window_m) & (start[:-1] <= near_s + window_m)
                          & (length > 0))
    u = np.clip(np.einsum("ij,ij->i", point - line[near], seg[near]) / length[near] ** 2, 0, 1)
    d = np.linalg.norm(line[near] + u[:, None] * seg[near] - point, axis=1)
    k = np.argmin(d)
    return start[near[k]] + u[k] * length[near[k]], d[k]


def write_fixes(pd, feed, trip_id, path):
    """The trip's pings as a fixes CSV (time in UTC, lat, lon); returns them and its shape."""
    pings = pd.read_csv(os.path.join(feed, "wmata_gtfsrt_021626.csv"))
    pings = pings[pings["vehicle.trip.trip_id"] == trip_id].sort_values("vehicle.timestamp")
    pings = pings.drop_duplicates("vehicle.timestamp")
    utc = lambda s: datetime.datetime.fromtimestamp(int(s), datetime.timezone.utc)
    fixes = pd.DataFrame({
        "time": [utc(s).strftime("%Y-%m-%dT%H:%M:%SZ") for s in pings["vehicle.timestamp"]],
        "lat": pings["vehicle.position.latitude"], "lon": pings["vehicle.position.longitude"]})
    fixes.to_csv(path, index=False)
    trips = pd.read_csv(os.path.join(feed, "gtfs", "trips.txt"))
    return fixes, trips.loc[trips.trip_id == trip_id, "shape_id"].item()


@pytest.fixture(scope="module")
def feed(shared_data):
    pytest.importorskip("pandas")
    path = os.path.join(shared_data, "wmata-bus-avl-gtfs")
    if not os.path.isdir(path):
        pytest.skip("WMATA AVL feed absent: " + path)
    return path


@pytest.fixture(scope="module")
def trip(feed, tmp_path_factory):
    import pandas as pd
    path = tmp_path_factory.mktemp("avl") / "fixes.csv"
    fixes, shape_id = write_fixes(pd, feed, TRIP, path)
    shapes = pd.read_csv(os.path.join(feed, "gtfs", "shapes.txt"))
    shape = shapes[shapes.shape_id == shape_id].sort_values("shape_pt_sequence")
    result = ommgps.match(route=os.path.join(feed, "gtfs"), shape_id=shape_id, crs="utm",
                          fixes=str(path), params={"estimator": "tight", "offset_m": 0}, geo=False)
    return dict(result=result, line=utm18(shape.shape_pt_lon, shape.shape_pt_lat),
                pings=utm18(fixes.lon, fixes.lat))


def test_every_ping_is_positioned_on_the_route(trip):
    positions = trip["result"].positions
    assert len(positions) == len(trip["pings"]) == 263
    assert (positions["source"] == "gps").all()


def test_the_estimate_follows_the_snapped_pings_along_the_shape(trip):
    r = trip["result"]
    for table, median_m, p90_m in ((r.positions, 0.5, 3.0), (r.postprocessed, 1.5, 6.0)):
        s = table["chainage"].to_numpy()
        feet = np.array([foot_chainage(trip["line"], q, near) for q, near in zip(trip["pings"], s)])
        snapped = feet[:, 1] < 1.0
        assert snapped.sum() > 200  # of 263: the operator's snapping
        gap = np.abs(s[snapped] - feet[snapped, 0])
        assert np.median(gap) < median_m  # measured 0.13 m causal, 0.55 m smoothed
        assert np.percentile(gap, 90) < p90_m  # 1.65 m, 3.65 m


def test_the_estimate_follows_the_bus_back_to_the_terminal_before_its_trip(trip):
    # The pings run 624 m along the route, wait off it for 18 minutes, then return to its
    # start: on a route the return is a chainage falling back, which the estimate follows.
    s = trip["result"].postprocessed["chainage"].to_numpy()
    assert s[:10].max() > 590.0
    assert s[45:50].min() < 5.0


def test_a_days_trips_on_their_own_shapes_in_one_batch_and_on_dask(feed, tmp_path):
    # One GTFS feed for the fleet, each trip on its shape (the list's shape_id column), no
    # odometer: each trip's positions are those ommgps match gives it alone, from ommgps
    # batch and from the Dask fleet alike.
    import pandas as pd
    trips = {TRIP: None, 36561100: None}  # C53:51, and a D40 trip (D40:52)
    for trip_id in trips:
        trips[trip_id] = write_fixes(pd, feed, trip_id, tmp_path / ("%d.csv" % trip_id))[1]
    assert len(set(trips.values())) == 2
    for runner in ("batch", "fleet"):
        with open(tmp_path / ("%s.csv" % runner), "w") as f:
            f.write("id,fixes,shape_id,out\n")
            for trip_id, shape_id in trips.items():
                f.write("%d,%d.csv,%s,%s/%d.csv\n" % (trip_id, trip_id, shape_id, runner, trip_id))
    gtfs = os.path.join(feed, "gtfs")
    params = ["--param", "estimator=tight", "--param", "offset_m=0", "--quiet"]
    run_cli("batch", "--trips", tmp_path / "batch.csv", "--route", gtfs, *params)
    subprocess.run(["/usr/bin/python3", "-m", "ommgps.fleet", "--local", "1", "--trips",
                    str(tmp_path / "fleet.csv"), "--route", gtfs, *params],
                   env=package_environment(), check=True, capture_output=True, timeout=300)
    for trip_id, shape_id in trips.items():
        single = tmp_path / ("single-%d.csv" % trip_id)
        run_cli("match", "--route", gtfs, "--shape-id", shape_id, "--fixes",
                tmp_path / ("%d.csv" % trip_id), "--out", single, *params)
        for runner in ("batch", "fleet"):
            got = (tmp_path / runner / ("%d.csv" % trip_id)).read_text()
            assert got.count("\n") > 100
            assert got == single.read_text(), runner
