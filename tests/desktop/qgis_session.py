"""Starting real QGIS under Xvfb on a session script (qgis --code) and reading what the
session found, for the desktop test drivers."""
import json
import os
import shutil
import signal
import subprocess
import sys


def run_session(profiles, profile, session, env, result, timeout, screen="1500x950x24"):
    """Runs QGIS with the profile on the session and returns (found, returncode, log); found
    is the session's JSON result, or None (and the reason printed) if there is none."""
    command = ["xvfb-run", "-a", "-s", "-screen 0 %s" % screen, "qgis", "--nologo",
               "--noversioncheck", "--profiles-path", profiles, "--profile", profile,
               "--code", session]
    # Its own process group, so that a hung QGIS and its Xvfb can be stopped together.
    qgis = subprocess.Popen(command, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True, start_new_session=True)
    try:
        log, _ = qgis.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(qgis.pid, signal.SIGKILL)
        log, _ = qgis.communicate()
        print("FAIL: QGIS did not finish within %d s\n%s" % (timeout, log[-4000:]))
        return None, qgis.returncode, log
    if not os.path.exists(result):
        print("FAIL: QGIS wrote no result (exit %d)\n%s" % (qgis.returncode, log[-4000:]))
        return None, qgis.returncode, log
    with open(result) as f:
        return json.load(f), qgis.returncode, log


def prepare(argv, usage, write_profile):
    """The drivers' common start: argv is <plugin module dir> <work dir> <screenshot.png>.
    Returns (work, profiles, result, screenshot) with a fresh work folder and profile, or the
    exit code: 77 (skip) if xvfb-run or qgis is missing."""
    if len(argv) != 3:
        sys.exit(usage)
    plugin_dir, work, screenshot = argv
    for tool in ("xvfb-run", "qgis"):
        if not shutil.which(tool):
            print("SKIP: %s is not installed" % tool)
            return 77
    shutil.rmtree(work, ignore_errors=True)
    profiles = os.path.join(work, "profiles")
    write_profile(profiles, plugin_dir)
    return work, profiles, os.path.join(work, "result.json"), screenshot
