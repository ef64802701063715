"""OMMGPS shim: puts the native OMMGPS Processing provider into qgis_process and QGIS.

qgis_process (QGIS 3.22) loads only Python plugins that declare hasProcessingProvider=yes,
so this package is how headless runs reach the provider of the C++ plugin libommgpsplugin.so.
"""


def classFactory(iface):  # noqa: N802 (QGIS's name)
    from .ommgps_processing import OmmgpsShim

    return OmmgpsShim(iface)
