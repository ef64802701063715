"""ommgps.match against `ommgps match` on the same files, table by table and column by
column; the GeoDataFrames' CRS and geometry; InputError against the CLI's message; the
parameter list and the simulator against the CLI's."""
import json
import math
import os
import subprocess

import numpy as np
import pandas
import pytest

import ommgps
from conftest import ROOT, SAMPLE_ROUTE, cli_match_arguments, run_cli, trip_files
from gpkg_tables import read_table, table_names

REPORT_TIMINGS = {"seconds"}  # wall time of the run: the one key two runs do not share


def values(series):
    """A column as Python values, None for NULL (NaN, pandas.NA)."""
    null = lambda v: v is None or v is pandas.NA or (isinstance(v, float) and math.isnan(v))
    return [None if null(v) else v for v in series.tolist()]


def assert_tables_equal(result, gpkg):
    """Every layer of the CLI's GeoPackage equals the result's table of that name: the
    same columns in the same order, the same values (doubles exactly), the same points."""
    assert sorted(result.tables) == table_names(gpkg)
    for name, frame in result.tables.items():
        columns, geometries = read_table(gpkg, name)
        assert [c for c in frame.columns if c != "geometry"] == list(columns), name
        for column, expected in columns.items():
            assert values(frame[column]) == expected, "%s.%s" % (name, column)
        if geometries is None:  # a table without geometry (satellites)
            assert "geometry" not in frame.columns, name
            continue
        assert len(frame) == len(geometries), name
        for got, want in zip(frame.geometry, geometries):
            if want is None:
                assert got is None, name
            else:
                assert got is not None and got.has_z == want.has_z, name
                assert got.coords[0] == want.coords[0], name


def without_timings(report):
    return {k: v for k, v in report.items() if k not in REPORT_TIMINGS}


def test_match_equals_the_cli_on_the_sample_trip(sample_trip, tmp_path):
    files = trip_files(sample_trip)
    gpkg, report = tmp_path / "cli.gpkg", tmp_path / "cli.json"
    run_cli(*cli_match_arguments(files, gpkg, report=report))
    result = ommgps.match(**files)
    assert len(result.positions) > 500 and len(result.beacons) > 0  # a real trip, not empty
    assert_tables_equal(result, gpkg)
    with open(report) as f:
        assert without_timings(result.report) == without_timings(json.load(f))


def test_geodataframes_are_in_the_route_crs_with_the_position_as_geometry(sample_trip):
    import geopandas
    import pyproj

    # GPS alone, so that the first epochs wait for the start and the NULL geometries are
    # exercised: with all three of the trip's systems tight is placed from the first epoch.
    result = ommgps.match(**trip_files(sample_trip), params={"systems": "G"})
    positions = result.positions
    assert isinstance(positions, geopandas.GeoDataFrame)
    assert positions.crs.to_epsg() == 27700  # the sample route's CRS (OSGB36 / BNG)
    assert positions.crs == pyproj.CRS.from_wkt(result.crs)
    placed = positions["x"].notna()
    assert placed.sum() > 0.9 * len(positions) and (~placed).sum() > 0  # seeded after a while
    assert positions.geometry[~placed].isna().all()
    geometry = positions.geometry[placed]
    np.testing.assert_array_equal(geometry.x, positions["x"][placed])
    np.testing.assert_array_equal(geometry.y, positions["y"][placed])
    np.testing.assert_array_equal(geometry.z, positions["z"][placed].fillna(0.0))
    assert not result.beacons.geometry.has_z.any()  # beacons are 2D points, as in the file
    frame = ommgps.match(**trip_files(sample_trip), geo=False).positions
    assert not isinstance(frame, geopandas.GeoDataFrame) and "geometry" not in frame


def test_columns_cross_without_a_copy(sample_trip):
    result = ommgps.match(**trip_files(sample_trip), geo=False)
    x = result.positions["x"].to_numpy()
    base = x
    while getattr(base, "base", None) is not None and not type(base.base).__name__ == "PyCapsule":
        base = base.base
    assert type(base.base).__name__ == "PyCapsule"  # the C++ vector's storage, owned by NumPy
    assert str(result.positions["nsat"].dtype) == "Int64"  # nullable integers, NULL as NA


def test_match_equals_the_cli_on_smartloc(shared_data, tmp_path):
    data = os.path.join(shared_data, "smartloc-berlin-potsdamer-platz")
    if not os.path.isdir(data):
        pytest.skip("smartLoc data set absent: " + data)
    subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "tools", "smartloc_convert.py"), data,
                    str(tmp_path)], check=True, capture_output=True)
    w = lambda n: str(tmp_path / n)
    files = dict(route=w("route.geojson"), dtm=w("dtm.tif"),
                 obs=os.path.join(data, "Berlin_Potsdamer_Platz.obs"),
                 nav=[os.path.join(data, n) for n in ("brdc1580.16n", "brdc1580.16g")],
                 odometer=w("odometer.csv"), beacons=w("beacons.csv"), truth=w("truth.csv"))
    params = {"offset_m": 0, "antenna_height_m": 0, "systems": "G,R"}
    gpkg, report = tmp_path / "cli.gpkg", tmp_path / "cli.json"
    extra = ["--geoid", "none"] + sum((["--param", "%s=%s" % kv] for kv in params.items()), [])
    run_cli(*cli_match_arguments(files, gpkg, report=report), *extra)
    result = ommgps.match(**files, geoid="none", params=params)
    assert len(result.positions) > 1000
    assert_tables_equal(result, gpkg)
    with open(report) as f:
        assert without_timings(result.report) == without_timings(json.load(f))


def cli_message(arguments):
    """What `ommgps match` prints for bad input, without its 'ommgps match: ' prefix."""
    run = run_cli(*arguments, check=False)
    assert run.returncode == 1, run.stderr
    prefix = "ommgps match: "
    assert run.stderr.startswith(prefix) and run.stderr.endswith("\n")
    return run.stderr[len(prefix):-1]


def bad_odometer(folder, tmp_path):
    """The trip's odometer with a count that is no number on its 5th line."""
    lines = open(folder / "odometer.csv").read().splitlines()
    fields = lines[4].split(",")
    fields[-1] = "12x"
    lines[4] = ",".join(fields)
    path = tmp_path / "bad-odometer.csv"
    path.write_text("\n".join(lines) + "\n")
    return str(path)


@pytest.mark.parametrize("case", ["missing route", "bad odometer row", "unknown parameter",
                                  "bad parameter value", "estimator", "paper without odometer"])
def test_input_error_carries_the_cli_message(case, sample_trip, tmp_path):
    files = trip_files(sample_trip)
    params = {}
    if case == "missing route":
        files["route"] = str(tmp_path / "no-such-route.gpkg")
    elif case == "bad odometer row":
        files["odometer"] = bad_odometer(sample_trip, tmp_path)
    elif case == "unknown parameter":
        params = {"no_such_parameter": 1}
    elif case == "bad parameter value":
        params = {"max_distance_error_m": "far"}
    elif case == "estimator":  # passed through the registry, known or not
        params = {"estimator": "tight"}
    elif case == "paper without odometer":  # tight runs without one, the paper's loop not
        del files["odometer"], files["pulses_per_metre"]
        params = {"estimator": "paper"}
    arguments = cli_match_arguments(files, tmp_path / "out.gpkg")
    for kv in params.items():
        arguments += ["--param", "%s=%s" % kv]
    if case == "estimator" and run_cli(*arguments, check=False).returncode == 0:
        ommgps.match(**files, estimator="tight")  # the registry knows it: both run
        return
    message = cli_message(arguments)
    with pytest.raises(ommgps.InputError) as error:
        if case == "estimator":
            ommgps.match(**files, estimator="tight")
        else:
            ommgps.match(**files, params=params)
    assert str(error.value) == message
    assert isinstance(error.value, ValueError)


def test_a_trip_without_an_epoch_is_an_error_and_writes_nothing(sample_trip, tmp_path):
    # Fixes whose every time is unreadable (or none at all) would give empty tables that pass
    # for a matched trip.
    fixes = tmp_path / "fixes.csv"
    fixes.write_text("time,lat,lon\n")
    files = trip_files(sample_trip)
    for key in ("obs", "nav", "odometer", "pulses_per_metre", "beacons", "truth"):
        del files[key]
    files["fixes"] = str(fixes)
    out = tmp_path / "out.csv"
    message = cli_message(cli_match_arguments(files, out))
    assert message == str(fixes) + ": no epoch to position: it holds none"
    assert not out.exists() and not (tmp_path / "out-raw_fixes.csv").exists()
    with pytest.raises(ommgps.InputError) as error:
        ommgps.match(**files)
    assert str(error.value) == message


def test_params_lists_what_ommgps_params_lists():
    listed = {}
    for line in run_cli("params").stdout.splitlines():
        if line.startswith("  "):
            name, default = line.split()[:2]
            listed[name] = default
    params = ommgps.params()
    assert {p["name"]: p["default"] for p in params} == listed
    assert len(listed) > 40
    assert all(set(p) == {"name", "group", "default", "unit", "meaning"} for p in params)
    assert all(p["meaning"] for p in params)


def test_simulate_writes_what_ommgps_simulate_writes(tmp_path):
    cli, api = tmp_path / "cli", tmp_path / "api"
    run_cli("simulate", "--route", SAMPLE_ROUTE, "--out", cli, "--preset", "suburban",
            "--seed", "7", "--start", "2024-05-01T10:00:00", "--param", "odometer.pulses_per_metre=5")
    summary = ommgps.simulate(SAMPLE_ROUTE, api, preset="suburban", seed=7,
                              start="2024-05-01T10:00:00",
                              params={"odometer.pulses_per_metre": 5})
    names = sorted(os.listdir(cli))
    assert names == sorted(os.listdir(api)) and "observations.rnx" in names
    for name in names:
        if name.endswith(".rnx") or name.endswith(".csv") or name == "scenario.json":
            assert (cli / name).read_bytes() == (api / name).read_bytes(), name
    scenario = json.loads((api / "scenario.json").read_text())
    assert scenario["odometer_pulses_per_metre"] == 5
    assert summary["epochs"] == len((api / "truth.csv").read_text().splitlines()) - 1


def test_help_explains_every_argument():
    import inspect

    doc = ommgps.match.__doc__
    for name in inspect.signature(ommgps.match).parameters:
        assert "\n    %s:" % name in doc, name
