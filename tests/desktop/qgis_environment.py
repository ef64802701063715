"""The environment the test drivers give QGIS and qgis_process."""
import os
import subprocess


def qgis_environment(home, **settings):
    """This process's environment plus settings, with a fresh HOME (and a private runtime
    folder in it) so that no user setting leaks in, and without another Python's: QGIS's
    embedded Python would follow PYTHONHOME, PYTHONPATH or a pyenv PATH entry to the wrong
    modules."""
    runtime = os.path.join(home, "runtime")
    os.makedirs(runtime, mode=0o700, exist_ok=True)
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONHOME", "PYTHONPATH")}
    env.update(HOME=home, XDG_RUNTIME_DIR=runtime)
    env["PATH"] = os.pathsep.join(p for p in env.get("PATH", "").split(os.pathsep)
                                  if ".pyenv" not in p)
    env.update(settings)
    return env


def install_for_qgis_process(cmake, build, work):
    """Installs the plugin (C++ module and Python shim) into <work>/prefix and returns the
    environment in which qgis_process.bin finds the shim (QGIS_PLUGINPATH), headless."""
    prefix = os.path.join(work, "prefix")
    subprocess.run([cmake, "--install", build, "--component", "qgis_plugin", "--prefix", prefix],
                   check=True, capture_output=True)
    return qgis_environment(os.path.join(work, "home"), QT_QPA_PLATFORM="offscreen",
                            QGIS_PLUGINPATH=os.path.join(prefix, "share", "qgis", "python",
                                                         "plugins"))


def qgis_process(env, *arguments):
    return subprocess.run(["qgis_process.bin", *arguments], env=env, capture_output=True,
                          text=True, timeout=300)


def report(checks):
    """Prints each named check as ok or FAIL; the driver's exit code: 0 if all passed, else 1."""
    for name, ok in checks.items():
        print("%s: %s" % ("ok  " if ok else "FAIL", name))
    return 0 if all(checks.values()) else 1
