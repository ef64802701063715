"""The environment the test drivers give QGIS and qgis_process."""
import os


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
