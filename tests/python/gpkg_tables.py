"""A GeoPackage table read with sqlite3 and Shapely's WKB reader, independently of the
package under test: its attribute columns (in order, NULL as None) and its point geometries."""
import sqlite3

from shapely import wkb

_ENVELOPE_BYTES = {0: 0, 1: 32, 2: 48, 3: 48, 4: 64}


def geometry(blob):
    """A GeoPackage geometry blob (GPKG spec 2.1.3): 'GP', version, flags, srs id, envelope,
    then WKB; None for a NULL or empty geometry."""
    if blob is None:
        return None
    assert blob[:2] == b"GP"
    flags = blob[3]
    if flags & 0x10:  # the empty-geometry flag
        return None
    header = 8 + _ENVELOPE_BYTES[(flags >> 1) & 0x7]
    return wkb.loads(bytes(blob[header:]))


def read_table(path, table):
    """(columns {name: [values]}, geometries [shapely or None]) in fid order; an attributes
    table (no geometry column) has geometries None."""
    with sqlite3.connect(path) as db:
        found = db.execute(
            "SELECT column_name FROM gpkg_geometry_columns WHERE table_name = ?",
            (table,)).fetchone()
        geometry_column = found[0] if found else None
        cursor = db.execute('SELECT * FROM "%s" ORDER BY fid' % table)
        names = [d[0] for d in cursor.description]
        rows = cursor.fetchall()
    columns = {n: [r[i] for r in rows] for i, n in enumerate(names)
               if n not in ("fid", geometry_column)}
    if geometry_column is None:
        return columns, None
    geometries = [geometry(r[names.index(geometry_column)]) for r in rows]
    return columns, geometries


def table_names(path):
    with sqlite3.connect(path) as db:
        return [r[0] for r in db.execute("SELECT table_name FROM gpkg_contents ORDER BY table_name")]
