"""OMMGPS in Python: map-matched GPS and odometer positioning of a vehicle on a known route
(Taylor et al. 2006), over libommgps.

    import ommgps
    result = ommgps.match(route="route.gpkg", dtm="dtm.tif", obs="trip.rnx", nav=["trip.nav"],
                          odometer="odometer.csv")
    result.positions      # a GeoDataFrame (a DataFrame without GeoPandas), one row per epoch
    result.report         # the dictionary `ommgps match --report` writes

match, Engine, epochs, params, simulate and InputError are documented on each (help()). The
fleet runner on Dask is `python3 -m ommgps.fleet --help`.

The same package is the QGIS plugin folder of OMMGPS: QGIS calls classFactory. The API (and
with it the compiled extension, NumPy and pandas) is imported only when first used, so QGIS
loading the plugin loads none of them.
"""

_API = ("match", "MatchResult", "Engine", "epochs", "params", "simulate", "InputError")

__all__ = list(_API)


def classFactory(iface):  # noqa: N802 (QGIS's name)
    """The QGIS plugin: registers the native OMMGPS Processing provider (qgis_shim.py)."""
    from .qgis_shim import OmmgpsShim

    return OmmgpsShim(iface)


def __getattr__(name):
    if name in _API:
        from . import _api

        return getattr(_api, name)
    raise AttributeError("module 'ommgps' has no attribute %r" % name)


def __dir__():
    return sorted(set(globals()) | set(_API))
