#!/usr/bin/env python3
"""The desktop test: starts real QGIS under Xvfb with a fresh profile that enables the C++
plugin from the build tree, runs desktop_session.py inside it and checks what it found.

usage: run_desktop_test.py <plugin module dir> <work dir> <screenshot.png>
Exit 0: pass, 1: fail, 77: skipped (no xvfb-run or qgis), as ctest's SKIP_RETURN_CODE.
"""
import json
import os
import shutil
import signal
import subprocess
import sys

from qgis_environment import qgis_environment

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
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    plugin_dir, work, screenshot = sys.argv[1:]
    for tool in ("xvfb-run", "qgis"):
        if not shutil.which(tool):
            print("SKIP: %s is not installed" % tool)
            return 77
    shutil.rmtree(work, ignore_errors=True)
    profiles = os.path.join(work, "profiles")
    write_profile(profiles, plugin_dir)
    result = os.path.join(work, "result.json")
    env = qgis_environment(work, OMMGPS_DESKTOP_RESULT=result,
                           OMMGPS_DESKTOP_SCREENSHOT=screenshot, OMMGPS_DESKTOP_ROUTE=ROUTE,
                           OMMGPS_DESKTOP_SAMPLE_ROUTE=os.path.join(SAMPLE, "sample-route.geojson"),
                           OMMGPS_DESKTOP_SAMPLE_DTM=os.path.join(SAMPLE, "sample-dtm.tif"),
                           OMMGPS_DESKTOP_TRIP=os.path.join(work, "trip"))
    env.pop("QT_QPA_PLATFORM", None)  # the real desktop, on the Xvfb display
    session = os.path.join(HERE, "desktop_session.py")
    command = ["xvfb-run", "-a", "-s", "-screen 0 1600x1000x24", "qgis", "--nologo",
               "--noversioncheck", "--profiles-path", profiles, "--profile", PROFILE,
               "--code", session]
    # Its own process group, so that a hung QGIS and its Xvfb can be stopped together.
    qgis = subprocess.Popen(command, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True, start_new_session=True)
    try:
        log, _ = qgis.communicate(timeout=120)
    except subprocess.TimeoutExpired:
        os.killpg(qgis.pid, signal.SIGKILL)
        log, _ = qgis.communicate()
        print("FAIL: QGIS did not finish within 120 s\n%s" % log[-4000:])
        return 1
    if not os.path.exists(result):
        print("FAIL: QGIS wrote no result (exit %d)\n%s" % (qgis.returncode, log[-4000:]))
        return 1
    with open(result) as f:
        found = json.load(f)
    print(json.dumps(found, indent=2))
    print("QGIS exit code %d; log tail:\n%s" % (qgis.returncode, log[-1500:]))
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
        "QGIS closed normally": qgis.returncode == 0,
    }
    for name, ok in checks.items():
        print("%s: %s" % ("ok  " if ok else "FAIL", name))
    return 0 if all(checks.values()) else 1


if __name__ == "__main__":
    sys.exit(main())
