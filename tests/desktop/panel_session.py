"""Runs inside real QGIS (qgis --code): drives the OMMGPS panel as a user would. Finds the
toolbar action and the dock, simulates a trip on the sample route (ommgps:simulatetrip),
picks its files in the dock, presses Run (the trip runs in the task manager), waits, checks
what the dock shows, saves a screenshot, writes what it found as JSON and quits.

Environment (set by run_panel_test.py): OMMGPS_PANEL_RESULT, OMMGPS_PANEL_SCREENSHOT,
OMMGPS_PANEL_ROUTE (the sample route), OMMGPS_PANEL_TRIP (a folder for the trip files).
"""
import json
import os
import traceback

from qgis.core import QgsProject, QgsRasterLayer, QgsVectorLayer
from qgis.PyQt.QtCore import QTimer
from qgis.PyQt.QtWidgets import (QAction, QDockWidget, QLabel, QPushButton, QTableWidget,
                                 QTabWidget, QToolBar, QWidget)
from qgis.utils import iface

found = {"errors": []}
polls = {"left": 240}  # half seconds to wait for the run


def dock():
    return iface.mainWindow().findChild(QDockWidget, "OmmgpsDock")


def record_failure():
    found["errors"].append(traceback.format_exc())


def start():
    try:
        window = iface.mainWindow()
        action = window.findChild(QAction, "OmmgpsPanelAction")
        found["action_in_toolbar"] = action is not None and any(
            action in bar.actions() for bar in window.findChildren(QToolBar))
        found["dock_hidden_at_start"] = dock() is not None and not dock().isVisible()
        action.trigger()
        found["dock_shown_by_action"] = dock().isVisible()
        import processing
        trip = processing.run("ommgps:simulatetrip", {
            "INPUT": os.environ["OMMGPS_PANEL_ROUTE"], "PRESET": 0, "SEED": 1,
            "OUTPUT_FOLDER": os.environ["OMMGPS_PANEL_TRIP"]})
        route = QgsVectorLayer(os.environ["OMMGPS_PANEL_ROUTE"], "route", "ogr")
        dtm = QgsRasterLayer(trip["DTM_FILE"], "dtm", "gdal")
        QgsProject.instance().addMapLayers([dtm, route])
        widget = lambda name: dock().findChild(QWidget, name)
        widget("route").setLayer(route)
        widget("dtm").setLayer(dtm)
        for name in ("OBSERVATIONS", "NAVIGATION", "ODOMETER", "BEACONS"):
            widget(name.lower()).setFilePath(trip[name])
        widget("pulses_per_metre").setValue(4.0)  # the simulator's odometer constant
        widget("output").setFilePath(os.path.join(os.environ["OMMGPS_PANEL_TRIP"], "out.gpkg"))
        widget("run").click()
        found["gui_free_while_running"] = not widget("run").isEnabled()
        QTimer.singleShot(500, wait)
    except Exception:
        record_failure()
        finish()


def wait():
    polls["left"] -= 1
    if dock().findChild(QPushButton, "run").isEnabled() or polls["left"] <= 0:
        inspect()
    else:
        QTimer.singleShot(500, wait)


def inspect():
    try:
        found["status"] = dock().findChild(QLabel, "status").text()
        found["layers"] = sorted(l.name() for l in QgsProject.instance().mapLayers().values())
        tables = dock().findChildren(QTableWidget)
        found["table_cells"] = [[t.item(r, c).text() for r in range(t.rowCount())
                                 for c in range(t.columnCount())] for t in tables]
        dock().findChild(QTabWidget).setCurrentIndex(1)
        positions = QgsProject.instance().mapLayersByName("positions")
        if positions:
            iface.mapCanvas().setExtent(positions[0].extent())
            iface.mapCanvas().refresh()
        iface.messageBar().clearWidgets()
    except Exception:
        record_failure()
    QTimer.singleShot(2500, finish)  # let the canvas render


def finish():
    try:
        path = os.environ["OMMGPS_PANEL_SCREENSHOT"]
        found["screenshot"] = iface.mainWindow().grab().save(path)
    except Exception:
        record_failure()
    with open(os.environ["OMMGPS_PANEL_RESULT"], "w") as f:
        json.dump(found, f)
    QgsProject.instance().clear()  # no "save the project?" question on exit
    iface.actionExit().trigger()


QTimer.singleShot(3000, start)  # once QGIS has loaded the plugins
