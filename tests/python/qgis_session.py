"""Run by test_qgis.py with QGIS's own Python: a headless QGIS (prefix /usr, the profile in
a temporary HOME) loads the plugin `ommgps` from QGIS_PLUGINPATH through qgis.utils, as QGIS
does at start, then the console's `import ommgps; ommgps.match` runs a trip.

usage: qgis_session.py ROUTE DTM OBS NAV ODOMETER PULSES_PER_METRE
Prints one JSON line: loaded, provider (registered), plugin_class (its module), file (of
the package imported), positions, gps (rows whose source is gps).
"""
import json
import os
import sys

from qgis.core import QgsApplication


def main(route, dtm, obs, nav, odometer, pulses):
    app = QgsApplication([], False)
    app.setPrefixPath("/usr", True)
    app.initQgis()
    import qgis.utils

    # What QGIS's Python start-up does with QGIS_PLUGINPATH (QgsPythonUtilsImpl).
    paths = [p for p in os.environ.get("QGIS_PLUGINPATH", "").split(os.pathsep) if p]
    for p in reversed(paths):
        sys.path.insert(0, p)
    qgis.utils.plugin_paths = paths
    qgis.utils.updateAvailablePlugins()
    loaded = qgis.utils.loadPlugin("ommgps") and qgis.utils.startPlugin("ommgps")
    provider = QgsApplication.processingRegistry().providerById("ommgps") is not None

    import ommgps  # the console's import: the plugin's package

    result = ommgps.match(route=route, dtm=dtm, obs=obs, nav=[nav], odometer=odometer,
                          pulses_per_metre=float(pulses), geo=False)
    print(json.dumps({
        "loaded": bool(loaded), "provider": provider,
        "plugin_class": type(qgis.utils.plugins["ommgps"]).__module__,
        "file": ommgps.__file__,
        "positions": len(result.positions),
        "gps": int((result.positions["source"] == "gps").sum())}))
    qgis.utils.unloadPlugin("ommgps")
    app.exitQgis()


if __name__ == "__main__":
    main(*sys.argv[1:])
