"""Runs inside real QGIS (qgis --code): checks the OMMGPS plugin, provider and toolbox, runs
an algorithm through processing, checks its loaded output is styled, saves a screenshot,
writes what it found as JSON to $OMMGPS_DESKTOP_RESULT and quits.

Inputs come from the environment (set by run_desktop_test.py): OMMGPS_DESKTOP_RESULT,
OMMGPS_DESKTOP_SCREENSHOT, OMMGPS_DESKTOP_ROUTE (a line layer). The output is a memory
layer, so its style can only come from the plugin's layer post-processor.
"""
import json
import os
import traceback

from qgis.core import QgsApplication, QgsProject, QgsSingleSymbolRenderer
from qgis.PyQt.QtCore import QTimer
from qgis.PyQt.QtWidgets import QDockWidget
from qgis.utils import iface

RESULT = os.environ["OMMGPS_DESKTOP_RESULT"]
found = {"errors": []}


def toolbox_algorithm_ids():
    """The algorithm ids the Processing toolbox dock shows."""
    dock = iface.mainWindow().findChild(QDockWidget, "ProcessingToolbox")
    if dock is None:
        return []
    tree = dock.algorithmTree
    model = tree.model()
    ids, pending = [], [model.index(r, 0) for r in range(model.rowCount())]
    while pending:
        index = pending.pop()
        algorithm = tree.algorithmForIndex(index)
        if algorithm is not None:
            ids.append(algorithm.id())
        pending += [model.index(r, 0, index) for r in range(model.rowCount(index))]
    return ids


def has_direction_arrows(layer):
    renderer = layer.renderer()
    if not isinstance(renderer, QgsSingleSymbolRenderer):
        return False
    symbol = renderer.symbol()
    return any(symbol.symbolLayer(i).layerType() == "MarkerLine"
               for i in range(symbol.symbolLayerCount()))


def check():
    import processing

    registry = QgsApplication.processingRegistry()
    provider = registry.providerById("ommgps")
    found["provider"] = provider.name() if provider else None
    found["algorithms"] = sorted(a.id() for a in provider.algorithms()) if provider else []
    found["toolbox"] = sorted(i for i in toolbox_algorithm_ids() if i.startswith("ommgps:"))
    results = processing.runAndLoadResults("ommgps:buildoffsetroute", {
        "INPUT": os.environ["OMMGPS_DESKTOP_ROUTE"], "OFFSET": 5.0,
        "OUTPUT": "memory:"})
    found["length_2d"] = results["LENGTH_2D"]
    loaded = [layer for layer in [QgsProject.instance().mapLayer(results["OUTPUT"])] if layer]
    found["loaded_outputs"] = len(loaded)
    found["styled"] = bool(loaded) and all(has_direction_arrows(layer) for layer in loaded)
    if loaded:
        iface.setActiveLayer(loaded[0])
        iface.zoomToActiveLayer()
        iface.mapCanvas().zoomScale(iface.mapCanvas().scale() * 1.5)


def screenshot_and_quit():
    try:
        found["screenshot"] = iface.mainWindow().grab().save(
            os.environ["OMMGPS_DESKTOP_SCREENSHOT"])
    except Exception:  # noqa: BLE001 (reported, never raised into QGIS)
        found["errors"].append(traceback.format_exc())
    with open(RESULT, "w") as out:
        json.dump(found, out, indent=2)
    QgsProject.instance().setDirty(False)  # no "save changes?" dialog on exit
    QTimer.singleShot(10000, lambda: os._exit(3))  # should QGIS not close by itself
    QgsApplication.instance().exit(0)


def start():
    try:
        check()
    except Exception:  # noqa: BLE001
        found["errors"].append(traceback.format_exc())
    QTimer.singleShot(2500, screenshot_and_quit)  # let the canvas render first


iface.mainWindow().showMaximized()
QTimer.singleShot(1000, start)
