#!/usr/bin/env python3
"""The panel's desktop test: real QGIS under Xvfb, with the C++ plugin from the build tree,
runs panel_session.py (the OMMGPS dock driven as a user would) and checks what it found.

usage: run_panel_test.py <plugin module dir> <work dir> <screenshot.png>
Exit 0: pass, 1: fail, 77: skipped (no xvfb-run or qgis), as ctest's SKIP_RETURN_CODE.
"""
import json
import os
import sys

from qgis_environment import qgis_environment, report
from qgis_session import prepare, run_session
from run_desktop_test import PROFILE, write_profile

HERE = os.path.dirname(os.path.abspath(__file__))
ROUTE = os.path.join(HERE, "..", "..", "data", "sample-route.geojson")


def main():
    prepared = prepare(sys.argv[1:], __doc__, write_profile)
    if prepared == 77:
        return 77
    work, profiles, result, screenshot = prepared
    env = qgis_environment(work, OMMGPS_PANEL_RESULT=result, OMMGPS_PANEL_SCREENSHOT=screenshot,
                           OMMGPS_PANEL_ROUTE=os.path.abspath(ROUTE),
                           OMMGPS_PANEL_TRIP=os.path.join(work, "trip"))
    env.pop("QT_QPA_PLATFORM", None)  # the real desktop, on the Xvfb display
    found, returncode, _ = run_session(profiles, PROFILE, os.path.join(HERE, "panel_session.py"),
                                       env, result, timeout=200)
    if found is None:
        return 1
    print(json.dumps(found, indent=2))
    cells = found.get("table_cells", [[], []])
    checks = {
        "no Python errors in the session": not found["errors"],
        "the OMMGPS button is in a toolbar": found.get("action_in_toolbar") is True,
        "the dock starts hidden and the button shows it":
            found.get("dock_hidden_at_start") is True and found.get("dock_shown_by_action") is True,
        "Run returns at once (the trip runs as a task)": found.get("gui_free_while_running"),
        "the run finished": found.get("status", "").startswith("Done"),
        "the outputs are in the project": {"positions", "raw_fixes", "beacon_accuracy",
                                           "statistics"} <= set(found.get("layers", [])),
        "the accuracy table is filled": len(cells) == 2 and "–" not in cells[0][:3],
        "the screenshot was saved": found.get("screenshot") is True and os.path.getsize(screenshot) > 0,
        "QGIS closed normally": returncode == 0,
    }
    return report(checks)


if __name__ == "__main__":
    sys.exit(main())
