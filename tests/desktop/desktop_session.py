"""Runs inside real QGIS (qgis --code): checks the OMMGPS plugin, provider and toolbox, runs
Build offset route, then simulates a trip on the sample route and runs Match trip to route
on it through processing, checks the loaded outputs are styled, saves a screenshot of the
matched positions, writes what it found as JSON to $OMMGPS_DESKTOP_RESULT and quits.

Inputs come from the environment (set by run_desktop_test.py): OMMGPS_DESKTOP_RESULT,
OMMGPS_DESKTOP_SCREENSHOT, OMMGPS_DESKTOP_ROUTE (a line layer), OMMGPS_DESKTOP_SAMPLE_ROUTE
and OMMGPS_DESKTOP_SAMPLE_DTM (the sample trip's route and DTM), OMMGPS_DESKTOP_TRIP (a
folder for the simulated trip). Outputs are memory layers, so their style can only come
from the plugin's layer post-processor.
"""
import json
import os
import traceback

from qgis.core import (QgsApplication, QgsCategorizedSymbolRenderer, QgsProject,
                       QgsSingleSymbolRenderer)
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
    match_trip(processing)


def categorised_by(layer, field):
    renderer = layer.renderer() if layer else None
    return isinstance(renderer, QgsCategorizedSymbolRenderer) and renderer.classAttribute() == field


def match_trip(processing):
    """Simulate trip on the sample route, then Match trip to route on its files."""
    trip = processing.run("ommgps:simulatetrip", {
        "INPUT": os.environ["OMMGPS_DESKTOP_SAMPLE_ROUTE"],
        "DTM": os.environ["OMMGPS_DESKTOP_SAMPLE_DTM"], "SEED": 1,
        "OUTPUT_FOLDER": os.environ["OMMGPS_DESKTOP_TRIP"]})
    results = processing.runAndLoadResults("ommgps:matchtrip", {
        "INPUT": trip["ROUTE"], "DTM": trip["DTM_FILE"], "OBSERVATIONS": trip["OBSERVATIONS"],
        "NAVIGATION": [trip["NAVIGATION"]], "ODOMETER": trip["ODOMETER"],
        "PULSES_PER_METRE": 4, "BEACONS": trip["BEACONS"],
        "OUTPUT": "memory:", "RAW_FIXES": "memory:"})
    found["match_epochs"] = results["TOTAL_EPOCHS"]
    found["match_gps_epochs"] = results["GPS_EPOCHS"]
    project = QgsProject.instance()
    positions = project.mapLayer(results["OUTPUT"])
    raw = project.mapLayer(results["RAW_FIXES"])
    found["match_loaded"] = positions is not None and positions.featureCount() == results[
        "TOTAL_EPOCHS"]
    found["match_styled"] = categorised_by(positions, "source") and categorised_by(raw, "accepted")
    if positions:
        iface.setActiveLayer(positions)
        found["screenshot_extent"] = positions.extent().toString()
        SHOW.append(positions.extent())


SHOW = []  # the extent the screenshot shows (set late: loading results re-zooms the canvas)


def show_positions():
    canvas = iface.mapCanvas()
    if SHOW:
        extent = SHOW[0]
        extent.scale(1.1)
        canvas.setExtent(extent)
    iface.messageBar().clearWidgets()
    canvas.refresh()
    canvas.waitWhileRendering()


def screenshot_and_quit():
    try:
        show_positions()
        found["screenshot"] = iface.mainWindow().grab().save(
            os.environ["OMMGPS_DESKTOP_SCREENSHOT"])
    except Exception:  # noqa: BLE001 (reported, never raised into QGIS)
        found["errors"].append(traceback.format_exc())
    with open(RESULT, "w") as out:
        json.dump(found, out, indent=2)
    # QGIS 3.22 crashes on exit when the layers go while its docks are half destroyed (the
    # active layer changes into the gone style dock): remove them while the window lives.
    QgsProject.instance().removeAllMapLayers()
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
