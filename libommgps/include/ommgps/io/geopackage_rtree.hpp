#pragma once
// The GeoPackage R-tree spatial index (extension gpkg_rtree_index) of a point table, built
// in one pass. SQLite's R*-tree costs about 10 us per inserted row, which was most of the
// time of a match written as GeoPackage. Here the tree is packed (Sort-Tile-Recursive) and
// written straight into SQLite's shadow tables, then the extension's triggers and its row in
// gpkg_extensions are added: the file reads and edits as if GDAL had built the index.

#include <string>
#include <vector>

namespace ommgps::io {

struct RtreeTable {
  std::string table;            // the feature table
  std::string fid_column;       // its integer primary key, the R-tree's id
  std::string geometry_column;  // GeoPackage geometry blobs: points, or with an envelope
};

// Indexes the tables in the GeoPackage at `path`, in one transaction. The file must be closed
// by every other writer and the tables must not have this index yet. NULL and empty
// geometries are not indexed, as the extension says. Throws std::runtime_error naming the
// file and table if SQLite fails or a geometry is neither a point nor carries an envelope in
// its header; the file is then as it was.
void buildPackedRtrees(const std::string& path, const std::vector<RtreeTable>& tables);

}  // namespace ommgps::io
