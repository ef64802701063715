#!/usr/bin/env python3
"""The desktop test: starts real QGIS under Xvfb with a fresh profile that enables the C++
plugin from the build tree, runs desktop_session.py inside it and checks what it found.

usage: run_desktop_test.py <plugin module dir> <work dir> <screenshot.png>
Exit 0: pass, 1: fail, 77: skipped (no xvfb-run or qgis), as ctest's SKIP_RETURN_CODE.
"""
import json
import os
import sys

from qgis_environment import qgis_environment, report
from qgis_session import prepare, run_session

PLUGIN = "libommgpsplugin"
PROFILE = "ommgps-test"
HERE = os.path.dirname(os.path.abspath(__file__))
ROUTE = os.path.join(HERE, "data", "route_27700.geojson")
SAMPLE = os.path.join(os.path.dirname(os.path.dirname(HERE)), "data")


def write_profile(profiles, plugin_dir):
    """A profile in which QGIS loads the C++ plugin found in plugin_dir, with no first-run
    dialogs (QGIS reads Plugins/<library basename> and plugins/searchPathsForPlugins)."""
    ini_dir = os.path.join(profiles, "profiles", PROFILE, "QGIS")
    os.makedirs(ini_dir)
    with open(os.path.join(ini_dir, "QGIS3.ini"), "w") as ini:
        ini.write("[Plugins]\n%s=true\n\n" % PLUGIN)
        ini.write("[plugins]\nsearchPathsForPlugins=%s\n\n" % plugin_dir)
        ini.write("[PythonPlugins]\nprocessing=true\n\n")
        ini.write("[qgis]\ncheckVersion=false\nshowTips=false\n"
                  "allowVersionInformationUpdate=false\n\n")
        ini.write("[core]\nNewsFeed\\httpsfeedqgisorg\\disabled=true\n")


def main():
    prepared = prepare(sys.argv[1:], __doc__, write_profile)
    if prepared == 77:
        return 77
    work, profiles, result, screenshot = prepared
    env = qgis_environment(work, OMMGPS_DESKTOP_RESULT=result,
                           OMMGPS_DESKTOP_SCREENSHOT=screenshot, OMMGPS_DESKTOP_ROUTE=ROUTE,
                           OMMGPS_DESKTOP_SAMPLE_ROUTE=os.path.join(SAMPLE, "sample-route.geojson"),
                           OMMGPS_DESKTOP_SAMPLE_DTM=os.path.join(SAMPLE, "sample-dtm.tif"),
                           OMMGPS_DESKTOP_TRIP=os.path.join(work, "trip"))
    env.pop("QT_QPA_PLATFORM", None)  # the real desktop, on the Xvfb display
    found, returncode, log = run_session(profiles, PROFILE, os.path.join(HERE, "desktop_session.py"),
                                         env, result, timeout=120, screen="1600x1000x24")
    if found is None:
        return 1
    print(json.dumps(found, indent=2))
    print("QGIS exit code %d; log tail:\n%s" % (returncode, log[-1500:]))
    with open(os.path.join(work, "qgis.log"), "w") as f:
        f.write(log)
    checks = {
        "no Python errors in the session": not found["errors"],
        "provider 'ommgps' is loaded": found.get("provider") == "OMMGPS",
        "Build offset route is registered": "ommgps:buildoffsetroute" in found.get("algorithms", []),
        "the toolbox shows every algorithm": found.get("toolbox") == found.get("algorithms"),
        "the output was loaded": found.get("loaded_outputs", 0) >= 1,
        "the loaded output is styled": found.get("styled") is True,
        "Match trip's positions are loaded, one per epoch": found.get("match_loaded") is True,
        "positions categorised by source, raw fixes by accepted": found.get("match_styled") is True,
        "the screenshot was saved": found.get("screenshot") is True and os.path.getsize(screenshot) > 0,
        "QGIS closed normally": returncode == 0,
    }
    return report(checks)


if __name__ == "__main__":
    sys.exit(main())
