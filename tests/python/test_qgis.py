"""`import ommgps; ommgps.match` in QGIS's own Python, with the plugin loaded from
QGIS_PLUGINPATH=${build}/python by qgis.utils: one package serves both roles."""
import glob
import json
import os
import subprocess

import pytest

import ommgps
from conftest import BUILD, PACKAGE_PATH, trip_files

HERE = os.path.dirname(os.path.abspath(__file__))


def test_the_plugin_package_is_the_api_inside_qgis(sample_trip, tmp_path):
    pytest.importorskip("qgis.core", reason="python3-qgis is not installed")
    native = glob.glob(os.path.join(BUILD, "plugin", "**", "libommgpsplugin.so"), recursive=True)
    if not native or not os.path.exists(os.path.join(PACKAGE_PATH, "ommgps", "metadata.txt")):
        pytest.skip("the QGIS plugin is not built (-DOMMGPS_BUILD_PLUGIN=ON)")
    files = trip_files(sample_trip)
    home = tmp_path / "home"
    (home / "runtime").mkdir(parents=True)
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONHOME", "PYTHONPATH")}
    env.update(HOME=str(home), XDG_RUNTIME_DIR=str(home / "runtime"), QT_QPA_PLATFORM="offscreen",
               QGIS_PLUGINPATH=PACKAGE_PATH, OMMGPS_NATIVE_LIBRARY=native[0])
    run = subprocess.run(["/usr/bin/python3", os.path.join(HERE, "qgis_session.py"),
                          files["route"], files["dtm"], files["obs"], files["nav"][0],
                          files["odometer"], str(files["pulses_per_metre"])],
                         env=env, capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr
    seen = json.loads(run.stdout.strip().splitlines()[-1])
    expected = ommgps.match(**trip_files(sample_trip), geo=False).positions
    assert seen["loaded"] and seen["provider"]
    assert seen["plugin_class"] == "ommgps.qgis_shim"  # the plugin is this package
    assert seen["file"] == os.path.join(PACKAGE_PATH, "ommgps", "__init__.py")
    assert seen["positions"] == len(expected)
    assert seen["gps"] == int((expected["source"] == "gps").sum())
