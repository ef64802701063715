#pragma once
// Rows of GeoPackage feature tables written straight through SQLite: what GDAL's
// CreateFeature would store, without its per-feature work (an OGRFeature per row, its field
// loops, defaults). GDAL creates the file, the tables and their columns first and closes it;
// this then fills the tables in one transaction with one prepared INSERT per table, encodes
// the geometry blobs as GDAL 3.6 does (geopackage_blob.hpp) and at finish() brings
// gpkg_contents (extent, last_change) and gpkg_ogr_contents (feature count) up to date, as
// GDAL does when it closes the file.
//
// Memory does not grow with the rows: each is bound and stepped as it comes. GDAL's
// feature-count insert trigger of a table is dropped while rows go in (one UPDATE of
// gpkg_ogr_contents a row otherwise) and recreated from its own SQL at finish(). The
// tables' other triggers stay; those of a GDAL R-tree (line layers) call ST_MinX etc.,
// which this connection defines from the blobs' envelopes as GDAL does.

#include <memory>
#include <string>
#include <vector>

#include "ommgps/io/vector_writer.hpp"
#include "sqlite_database.hpp"

namespace ommgps::io {

class GeoPackageRows {
 public:
  struct Table {
    std::string name;              // a feature table GDAL created
    std::vector<FieldDef> fields;  // its columns after the fid and the geometry, in order
  };

  // Opens the GeoPackage at `path`, which no one else has open, and begins the transaction.
  // The add* calls name a table by its index in `tables`; a table's INSERT is prepared at its
  // first row, which throws std::runtime_error naming the file and the table if the table is
  // not there or its columns are not `fields`.
  GeoPackageRows(const std::string& path, const std::vector<Table>& tables);
  ~GeoPackageRows();  // without finish(), every row of this session is rolled back
  GeoPackageRows(const GeoPackageRows&) = delete;
  GeoPackageRows& operator=(const GeoPackageRows&) = delete;

  // values: one per field, each NULL or of its field's type (double for kReal, int64 for
  // kInteger, text for kString and kTime). An int64 beyond 32 bits is refused
  // (std::invalid_argument naming the file, table and field); a double NaN is stored NULL,
  // as GDAL stores it.
  void addPoint(int table, const Vec3& xyz, const std::vector<FieldValue>& values);
  void addRecord(int table, const std::vector<FieldValue>& values);  // NULL geometry
  void addLine(int table, const std::vector<Vec3>& xyz, const std::vector<FieldValue>& values);

  // Extents, last_change and feature counts of the tables written to, their triggers back,
  // and COMMIT. Throws std::runtime_error naming the file and table on failure.
  void finish();

 private:
  struct TableRows;
  TableRows& table(int index, std::size_t values);
  void prepare(TableRows& t);
  void insert(TableRows& t, const std::vector<FieldValue>& values, bool geometry);

  Database db_;
  std::vector<std::unique_ptr<TableRows>> tables_;
  std::vector<unsigned char> blob_;  // the current row's geometry, its storage reused
  bool finished_ = false;
};

}  // namespace ommgps::io
