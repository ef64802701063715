"""Fixtures of the Python suite: the build to test (OMMGPS_BUILD_DIR, default build/), its
`ommgps` package and CLI, the real data of ../shared/data (OMMGPS_SHARED_DATA), and the
simulated sample trip, made once by the CLI."""
import json
import os
import subprocess
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BUILD = os.path.abspath(os.environ.get("OMMGPS_BUILD_DIR", os.path.join(ROOT, "build")))
PACKAGE_PATH = os.path.join(BUILD, "python")
CLI = os.path.join(BUILD, "tools", "ommgps", "ommgps")
SHARED_DATA = os.environ.get("OMMGPS_SHARED_DATA", os.path.join(ROOT, "..", "shared", "data"))
SAMPLE_ROUTE = os.path.join(ROOT, "data", "sample-route.geojson")
SAMPLE_DTM = os.path.join(ROOT, "data", "sample-dtm.tif")

sys.path.insert(0, PACKAGE_PATH)


def run_cli(*arguments, check=True):
    """The CLI with its arguments; the completed process (text output)."""
    result = subprocess.run([CLI, *map(str, arguments)], capture_output=True, text=True)
    if check and result.returncode != 0:
        raise AssertionError("ommgps %s failed: %s" % (" ".join(map(str, arguments)), result.stderr))
    return result


def package_environment():
    """The environment in which a child python3 imports the package under test."""
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(p for p in (PACKAGE_PATH, env.get("PYTHONPATH")) if p)
    return env


@pytest.fixture(scope="session")
def sample_trip(tmp_path_factory):
    """The london-canyon sample trip of `ommgps demo`, simulated by `ommgps simulate`."""
    folder = tmp_path_factory.mktemp("sample") / "trip"
    run_cli("simulate", "--route", SAMPLE_ROUTE, "--dtm", SAMPLE_DTM, "--out", folder,
            "--preset", "london-canyon", "--seed", "1")
    return folder


def trip_files(folder):
    """The simulated trip's files (and its odometer's pulse rate) as ommgps.match keywords."""
    f = lambda name: str(folder / name)
    with open(f("scenario.json")) as scenario:
        pulses = json.load(scenario)["odometer_pulses_per_metre"]
    return dict(route=f("route.gpkg"), dtm=f("dtm.tif"), obs=f("observations.rnx"),
                nav=[f("navigation.rnx")], odometer=f("odometer.csv"),
                beacons=f("beacons.csv"), truth=f("truth.csv"), pulses_per_metre=pulses)


def cli_match_arguments(files, out, **extra):
    """`ommgps match` arguments for the keywords of ommgps.match (files) and an output."""
    args = ["match", "--quiet", "--out", out]
    for key, value in files.items():
        for v in value if isinstance(value, list) else [value]:
            args += ["--" + key.replace("_", "-"), v]
    for key, value in extra.items():
        args += ["--" + key.replace("_", "-"), value]
    return args


@pytest.fixture(scope="session")
def shared_data():
    if not os.path.isdir(SHARED_DATA):
        pytest.skip("the real data sets are absent (%s; set OMMGPS_SHARED_DATA)" % SHARED_DATA)
    return SHARED_DATA
