"""The Python API over libommgps (see the package docstring). Everything here translates
Python arguments for ommgps._native and its results into pandas objects; the method itself
runs in libommgps, the same code as the `ommgps` command line."""
import json
import math
import os

from . import _native

InputError = _native.InputError
InputError.__doc__ = (
    "Bad input: a file, line, feature or parameter that cannot be used. The message is the "
    "one `ommgps match` prints after 'ommgps match: '.")

_ROUTE_DOC = """
    route: the route centre-line, any line layer OGR reads (GeoPackage, GeoJSON, Shapefile
        ...) or a GTFS feed (folder or zip; shape_id picks its line), in a projected CRS (or
        give crs).
    dtm: terrain raster, any format and CRS GDAL reads, orthometric heights; optional.
    nav: RINEX navigation file or list of files (with obs).
    params: {name: value} of run parameters (see ommgps.params()), as --param name=value.
    estimator: shortcut for params["estimator"].
    config: a JSON file of parameter: value pairs, applied before params (as --config).
    layer: layer of the route file where it holds several (--layer).
    shape_id: GTFS shape_id (--shape-id), needed where the feed has more than one; a GTFS
        route is projected to its UTM zone unless crs is given.
    reverse: travel against the digitised direction of the route (--reverse).
    crs: projected CRS for the route ("EPSG:27700", WKT, "utm" for the UTM zone) (--crs).
    geoid: "auto", "none", a constant N in m or a grid (--geoid).
    proj_paths: extra folders where PROJ looks for geoid and datum grids (--proj-path)."""


def _path(p):
    return "" if p is None else os.fspath(p)


def _paths(p):
    if p is None:
        return []
    if isinstance(p, (str, bytes, os.PathLike)):
        return [os.fspath(p)]
    return [os.fspath(x) for x in p]


def _text(value):
    """A parameter value as --param would take it."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value) if math.isfinite(value) else ("inf" if value > 0 else "-inf")
    return str(value)


def _assignments(params, estimator):
    values = dict(params or {})
    if estimator is not None:
        values["estimator"] = estimator
    return ["%s=%s" % (name, _text(value)) for name, value in values.items()]


def _route_request(route, dtm=None, nav=None, layer=None, shape_id=None, reverse=False,
                   crs=None, geoid=None, proj_paths=()):
    r = _native.RouteRequest()
    r.route = _path(route)
    r.dtm = _path(dtm)
    r.navigation = _paths(nav)
    r.layer = layer or ""
    r.shape_id = shape_id or ""
    r.reverse = bool(reverse)
    r.crs = crs or ""
    r.geoid = "" if geoid is None else str(geoid)
    r.proj_paths = _paths(proj_paths)
    return r


def _geopandas(geo):
    """GeoPandas where wanted (geo True) or, with geo None, where it imports."""
    if geo is False:
        return None
    try:
        import geopandas
    except ImportError:
        if geo:
            raise
        return None
    return geopandas


def _column(kind, values, nulls):
    """A column without a copy of its values: reals with NaN for NULL, integers as pandas'
    nullable Int64 over the values and the NULL mask, texts (and ISO times, GPS time scale)
    as objects with None."""
    if kind == "integer":
        import pandas

        return pandas.arrays.IntegerArray(values, nulls)
    if kind in ("string", "time"):
        import numpy

        return numpy.array(values, dtype=object)
    return values


def _frame(table, crs, geopandas):
    import pandas

    data = {name: _column(kind, values, nulls) for name, kind, values, nulls in table["columns"]}
    frame = pandas.DataFrame(data, copy=False)
    if geopandas is None or table["geometry"] is None:  # no GeoPandas, or a table without geometry
        return frame
    x, y, z = table["geometry"]
    points = geopandas.points_from_xy(x, y, z if table["dimensions"] == 3 else None)
    import numpy

    points[numpy.isnan(x)] = None  # an epoch without a position has no geometry
    return geopandas.GeoDataFrame(frame, geometry=points, crs=crs)


class MatchResult:
    """The outputs of ommgps.match, one attribute per table of `ommgps match --out X.gpkg`:
    positions (one row per epoch), raw_fixes (one per Raw), postprocessed (the
    forward-backward track), beacons (the accuracy at each beacon), and any table libommgps
    adds (e.g. satellites): GeoDataFrames in the route's CRS where GeoPandas is installed,
    else DataFrames. The columns are those of the files (README, Outputs).

    report: the dictionary `ommgps match --report REPORT.json` writes.
    crs: the route's CRS (WKT). tables: {name: frame} of every table."""

    def __init__(self, tables, report, crs):
        self.tables = tables
        self.report = report
        self.crs = crs

    def __getattr__(self, name):
        tables = self.__dict__.get("tables", {})
        if name in tables:
            return tables[name]
        raise AttributeError("no table %r (tables: %s)" % (name, ", ".join(tables)))

    def __dir__(self):
        return sorted(set(super().__dir__()) | set(self.tables))

    def __repr__(self):
        sizes = ", ".join("%s: %d rows" % (n, len(t)) for n, t in self.tables.items())
        return "<ommgps.MatchResult %s>" % sizes


def match(route, dtm=None, obs=None, nav=None, fixes=None, odometer=None, beacons=None,
          truth=None, params=None, estimator=None, *, fix_time_field="time",
          pulses_per_metre=None, config=None, postprocess=True, layer=None, shape_id=None,
          reverse=False, crs=None, geoid=None, proj_paths=(), geo=None):
    """One trip matched to its route by OMMGPS, as `ommgps match` does it, in memory.

    Give either obs with nav (RINEX) or fixes (GPS-derived positions), and the odometer:
    the paper's loop needs it, the tight estimator runs without one.
{route}
    obs: RINEX observation file (2.x/3.x, gzip, Hatanaka).
    fixes: GPS-derived fixes instead of RINEX: NMEA, CSV time,lat,lon[,h,nsat,pdop,hdop] in
        degrees, or any point layer OGR reads with a time field (a date-time, ISO 8601 text,
        or POSIX seconds in UTC as a number).
    fix_time_field: the time field of a fixes point layer.
    odometer: odometer CSV, time plus distance_m (cumulative metres) or count (pulses).
    pulses_per_metre: pulses per metre of a count odometer.
    beacons: beacons CSV id,time,x,y in the route's CRS: accuracy at the beacons.
    truth: truth CSV time,x,y[,z] in the route's CRS: per-epoch errors in the report.
    postprocess: also run the forward-backward post-processing (postprocessed table).
    geo: True for GeoDataFrames, False for DataFrames, None (default) for GeoDataFrames
        where GeoPandas imports.

    Returns a MatchResult: positions, raw_fixes, postprocessed, beacons (and any other table
    of the output) and report. Raises InputError, with the message `ommgps match` prints,
    for an unreadable or unusable input or parameter; ValueError for arguments that do not
    go together. Ctrl-C stops the run (KeyboardInterrupt).
    """
    if (obs is None) == (fixes is None):
        raise ValueError("give either obs with nav, or fixes")
    if obs is not None and not _paths(nav):
        raise ValueError("obs needs at least one nav file")
    request = _route_request(route, dtm, nav, layer, shape_id, reverse, crs, geoid, proj_paths)
    tables, report, route_crs = _native.match(
        request, _path(obs), _path(fixes), fix_time_field, _path(odometer),
        float(pulses_per_metre or 0.0), _path(beacons), _path(truth),
        _assignments(params, estimator), _path(config), bool(postprocess))
    gpd = _geopandas(geo)
    frames = {name: _frame(t, route_crs, gpd) for name, t in tables.items()}
    return MatchResult(frames, json.loads(report), route_crs)


match.__doc__ = match.__doc__.format(route=_ROUTE_DOC.strip("\n"))


class Engine:
    """The OMMGPS engine fed one epoch at a time, for live feeds and notebooks: the same
    loop as match, without the files. Set up once with the route (and navigation data for
    RINEX observations), then push() each epoch in increasing time.
{route}
    smooth: also run the smoother, whose epochs (rows of match().postprocessed) come some
        seconds after their time (smoother_lag_s for tight): take them with smoothed() as
        they come, and the last with finish() when the trip is over. The raw fixes (rows of
        match().raw_fixes, from raw_fixes()) then wait for the smoothed position at their
        time, which gives their estimated_error_m. Both are kept until taken.
    """

    def __init__(self, route, dtm=None, nav=None, params=None, estimator=None, *, config=None,
                 layer=None, shape_id=None, reverse=False, crs=None, geoid=None, proj_paths=(),
                 smooth=False):
        request = _route_request(route, dtm, nav, layer, shape_id, reverse, crs, geoid,
                                 proj_paths)
        self._engine = _native.Engine(request, _assignments(params, estimator), _path(config),
                                      bool(smooth))

    def push(self, time, observations=None, fix=None, odometer_m=None):
        """Solves one epoch and returns its row of the positions table (a dict of the
        columns of match().positions; None for NULL).

        time: ISO 8601 text as in the input files (with Z or an offset UTC, without one GPS
            time), or (whole seconds, fraction) since 1980-01-06 GPS time, as epochs() gives.
        observations: code observations {satellite: {RINEX 3 code: value}}, e.g.
            {"G05": {"C1C": 21345678.9, "S1C": 45.0}} (needs nav at set-up), or
        fix: a position computed elsewhere {"lat": deg, "lon": deg, "h": m ellipsoidal,
            "nsat": n, "hdop": x, "pdop": x} (lat and lon required), or neither.
        odometer_m: the cleaned cumulative odometer distance at time, m.
        Raises InputError for an epoch out of time order.
        """
        return self._engine.push(time, observations, fix, odometer_m)

    def smoothed(self):
        """The smoothed epochs the smoother has delivered since the last call, oldest first:
        a list of dicts of the columns of match().postprocessed (empty without smooth)."""
        return self._engine.smoothed()

    def raw_fixes(self):
        """The raw fixes delivered since the last call, oldest first: a list of dicts of the
        columns of match().raw_fixes. With smooth, each comes with its smoothed epoch (and
        its estimated_error_m); without, at its push (estimated_error_m None)."""
        return self._engine.raw_fixes()

    def finish(self):
        """Ends the trip: the smoother's last epochs, with any not yet taken by smoothed();
        the last raw fixes are then in raw_fixes(). push() raises ValueError after it."""
        return self._engine.finish()

    @property
    def crs(self):
        """The route's CRS (WKT): the CRS of x, y."""
        return self._engine.crs

    columns = _native.Engine.columns


Engine.__doc__ = Engine.__doc__.format(route=_ROUTE_DOC.strip("\n"))


def epochs(obs=None, fixes=None, odometer=None, params=None, *, fix_time_field="time",
           pulses_per_metre=None, config=None):
    """The epochs of a trip's files as match streams them (GNSS epochs merged with the
    cleaned odometer), each a dict of Engine.push() arguments: time, observations, fix,
    odometer_m. So `for e in ommgps.epochs(...): engine.push(**e)` replays a trip.

    obs / fixes / odometer / fix_time_field / pulses_per_metre: as in match.
    params, config: the run parameters (the odometer's cleaning and merging ones apply).
    """
    return _native.TripEpochs(_path(obs), _path(fixes), fix_time_field, _path(odometer),
                              float(pulses_per_metre or 0.0), _assignments(params, None),
                              _path(config))


def params():
    """Every run parameter, as `ommgps params` lists it: a list of dicts with name, group,
    default (text), unit and meaning."""
    return _native.parameters()


def simulate(route, out, preset="london-canyon", seed=None, start=None, dtm=None, params=None):
    """A simulated bus trip on a route, as `ommgps simulate`: writes into the folder out
    route.gpkg, dtm.tif, observations.rnx, navigation.rnx (RINEX 3.04), odometer.csv
    (time,count), beacons.csv, truth.csv and scenario.json, and returns the summary (epochs,
    route_length_m, duration_s, bus_stops, red_lights, ...).

    route: the route centre-line (a line layer OGR reads, travel order, projected CRS).
    preset: "open-sky", "suburban" or "london-canyon".
    seed: random seed, a non-negative integer (default 1); same seed, same bytes.
    start: first epoch, ISO 8601; without a zone GPS time (default 2024-03-12T09:00:00).
    dtm: a DTM to sample onto the trip's grid (default: a gentle synthetic one).
    params: {name: value} of model parameters (`ommgps simulate --help` lists them).
    """
    assignments = ["%s=%s" % (k, _text(v)) for k, v in (params or {}).items()]
    return _native.simulate(_path(route), _path(out), preset, seed, start,
                            None if dtm is None else _path(dtm), assignments)
