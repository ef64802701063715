#!/usr/bin/python3
"""Turns the smartLoc "Berlin Potsdamer Platz" data set into OMMGPS trip files.

The data set (../shared/data/smartloc-berlin-potsdamer-platz/, CC BY-SA 4.0, not shipped
here) has a car's u-blox RINEX, its wheel speed and a NovAtel reference trajectory. OMMGPS
needs a route, a DTM, an odometer, beacons and a truth, which this script derives:

  route.geojson  the reference trajectory itself as the route line (EPSG:32633), no offset
  route-moved.geojson  the same line moved 2 m to the left of travel and simplified by
                 Douglas-Peucker with a 2 m tolerance: a map that is off, as real ones are
  dtm.tif        a stand-in DTM gridded from the reference's ellipsoidal heights (no real
                 DTM covers the site): use it with --geoid none and antenna_height_m=0
  odometer.csv   time,distance_m: the wheel speed integrated over time (trapezoids)
  beacons.csv    id,time,x,y: 13 reference points evenly spaced along the path
  truth.csv      time,x,y,z: the reference trajectory

Times: libRSF t = 0 is GPS week 1900, TOW 126641.7 s (the data set's README).
Usage: tools/smartloc_convert.py DATASET_DIR OUT_DIR
"""

import datetime
import json
import math
import os
import sys

import numpy as np
from osgeo import gdal, ogr, osr
from scipy.spatial import cKDTree

T0_WEEK, T0_TOW = 1900, 126641.7
CRS_EPSG = 32633  # WGS 84 / UTM zone 33N (Berlin)
BEACONS = 13
DTM_CELL_M = 2.0
DTM_MARGIN_M = 150.0
MOVED_LEFT_M = 2.0
SIMPLIFY_M = 2.0


def iso_gps(t_rel):
    """ISO 8601 without zone (GPS time) of a libRSF relative time."""
    seconds = T0_WEEK * 604800 + T0_TOW + t_rel
    whole = math.floor(seconds)
    frac = seconds - whole
    d = datetime.datetime(1980, 1, 6) + datetime.timedelta(seconds=whole)
    return d.strftime("%Y-%m-%dT%H:%M:%S") + ("%.3f" % frac)[1:]


def read_rows(path, tag):
    rows = []
    with open(path) as f:
        for line in f:
            parts = line.split()
            if parts and parts[0] == tag:
                rows.append([float(v) for v in parts[1:]])
    return np.array(rows)


def ecef_to_grid(xyz):
    wgs84 = osr.SpatialReference()
    wgs84.ImportFromEPSG(4978)
    utm = osr.SpatialReference()
    utm.ImportFromEPSG(CRS_EPSG)
    geod = osr.SpatialReference()
    geod.ImportFromEPSG(4979)
    for s in (wgs84, utm, geod):
        s.SetAxisMappingStrategy(osr.OAMS_TRADITIONAL_GIS_ORDER)
    to_geod = osr.CoordinateTransformation(wgs84, geod)
    to_utm = osr.CoordinateTransformation(geod, utm)
    out = []
    for x, y, z in xyz:
        lon, lat, h = to_geod.TransformPoint(x, y, z)
        e, n, _ = to_utm.TransformPoint(lon, lat, 0.0)
        out.append((e, n, h))
    return np.array(out)


def route_geojson(coordinates):
    return {"type": "FeatureCollection",
            "crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::%d" % CRS_EPSG}},
            "features": [{"type": "Feature", "properties": {"name": "smartLoc Berlin"},
                          "geometry": {"type": "LineString",
                                       "coordinates": [[round(x, 3), round(y, 3)]
                                                       for x, y in coordinates]}}]}


def moved_and_simplified(xy, left_m, tolerance_m):
    """Each vertex moved left_m along the left normal of its mean direction of travel, then
    the line simplified by Douglas-Peucker (OGR's Simplify)."""
    ahead = np.gradient(xy, axis=0)
    ahead /= np.linalg.norm(ahead, axis=1)[:, None]
    moved = xy + left_m * np.column_stack([-ahead[:, 1], ahead[:, 0]])
    line = ogr.Geometry(ogr.wkbLineString)
    for x, y in moved:
        line.AddPoint_2D(float(x), float(y))
    return line.Simplify(tolerance_m).GetPoints()


def write_csv(path, header, rows):
    with open(path, "w") as f:
        f.write(header + "\n")
        for r in rows:
            f.write(",".join(r) + "\n")


def main(dataset, out):
    os.makedirs(out, exist_ok=True)
    gt = read_rows(os.path.join(dataset, "Berlin_Potsdamer_Platz_GT.txt"), "point3")
    odom = read_rows(os.path.join(dataset, "Berlin_Potsdamer_Platz_Input.txt"), "odom3")
    t, grid = gt[:, 0], ecef_to_grid(gt[:, 1:4])

    # Route: the reference path, thinned to vertices at least 2 m apart, in travel order.
    keep = [0]
    for i in range(1, len(grid)):
        if np.hypot(*(grid[i, :2] - grid[keep[-1], :2])) >= 2.0:
            keep.append(i)
    with open(os.path.join(out, "route.geojson"), "w") as f:
        json.dump(route_geojson(grid[keep, :2]), f)
    with open(os.path.join(out, "route-moved.geojson"), "w") as f:
        json.dump(route_geojson(moved_and_simplified(grid[keep, :2], MOVED_LEFT_M, SIMPLIFY_M)), f)

    # Stand-in DTM: each node takes the height of the nearest reference point.
    lo, hi = grid[:, :2].min(0) - DTM_MARGIN_M, grid[:, :2].max(0) + DTM_MARGIN_M
    cols, rows = (np.ceil((hi - lo) / DTM_CELL_M)).astype(int)
    xs = lo[0] + (np.arange(cols) + 0.5) * DTM_CELL_M
    ys = hi[1] - (np.arange(rows) + 0.5) * DTM_CELL_M
    gx, gy = np.meshgrid(xs, ys)
    _, nearest = cKDTree(grid[:, :2]).query(np.column_stack([gx.ravel(), gy.ravel()]))
    heights = grid[nearest, 2].reshape(rows, cols).astype(np.float32)
    ds = gdal.GetDriverByName("GTiff").Create(os.path.join(out, "dtm.tif"), int(cols), int(rows), 1,
                                              gdal.GDT_Float32, ["COMPRESS=DEFLATE"])
    ds.SetGeoTransform((lo[0], DTM_CELL_M, 0, hi[1], 0, -DTM_CELL_M))
    srs = osr.SpatialReference()
    srs.ImportFromEPSG(CRS_EPSG)
    ds.SetProjection(srs.ExportToWkt())
    ds.GetRasterBand(1).WriteArray(heights)
    ds = None

    # Odometer: wheel speed vx integrated with trapezoids.
    dist = np.concatenate([[0.0], np.cumsum(np.diff(odom[:, 0]) * 0.5 * (odom[1:, 1] + odom[:-1, 1]))])
    write_csv(os.path.join(out, "odometer.csv"), "time,distance_m",
              [[iso_gps(tt), "%.3f" % d] for tt, d in zip(odom[:, 0], dist)])

    write_csv(os.path.join(out, "truth.csv"), "time,x,y,z",
              [[iso_gps(tt), "%.3f" % g[0], "%.3f" % g[1], "%.3f" % g[2]] for tt, g in zip(t, grid)])

    # Beacons: 13 reference points evenly spaced by path length (ends excluded).
    path = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(grid[:, :2], axis=0).T))])
    targets = np.linspace(0, path[-1], BEACONS + 2)[1:-1]
    idx = [int(np.searchsorted(path, s)) for s in targets]
    write_csv(os.path.join(out, "beacons.csv"), "id,time,x,y",
              [["B%02d" % (k + 1), iso_gps(t[i]), "%.3f" % grid[i, 0], "%.3f" % grid[i, 1]]
               for k, i in enumerate(idx)])
    print("wrote %s: route %d vertices %.1f m, DTM %dx%d, odometer %.1f m, %d beacons"
          % (out, len(keep), path[-1], cols, rows, dist[-1], len(idx)))


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
