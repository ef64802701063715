#include "geopackage_rows.hpp"

#include <strings.h>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>

#include <cpl_conv.h>

#include "geopackage_blob.hpp"

namespace ommgps::io {
namespace {

// The ST_ functions of GDAL's R-tree triggers (ST_MinX, ..., ST_IsEmpty), from the blob's
// header envelope or a point's coordinates as GDAL's own take them.
template <int Coordinate>
void envelopeFunction(sqlite3_context* context, int, sqlite3_value** argv) {
  if (sqlite3_value_type(argv[0]) != SQLITE_BLOB) return sqlite3_result_null(context);
  try {
    const auto e = blobEnvelope(static_cast<const unsigned char*>(sqlite3_value_blob(argv[0])),
                                sqlite3_value_bytes(argv[0]));
    if (Coordinate < 0) return sqlite3_result_int(context, e ? 0 : 1);  // ST_IsEmpty
    if (!e) return sqlite3_result_null(context);
    const double v[4] = {e->minx, e->maxx, e->miny, e->maxy};
    sqlite3_result_double(context, v[Coordinate]);
  } catch (const std::invalid_argument& error) {
    sqlite3_result_error(context, error.what(), -1);
  }
}

void defineEnvelopeFunctions(Database& db) {
  struct Function {
    const char* name;
    void (*call)(sqlite3_context*, int, sqlite3_value**);
  };
  const Function functions[] = {{"ST_MinX", envelopeFunction<0>},
                                {"ST_MaxX", envelopeFunction<1>},
                                {"ST_MinY", envelopeFunction<2>},
                                {"ST_MaxY", envelopeFunction<3>},
                                {"ST_IsEmpty", envelopeFunction<-1>}};
  for (const auto& f : functions) {
    if (sqlite3_create_function(db.handle(), f.name, 1, SQLITE_UTF8 | SQLITE_DETERMINISTIC, nullptr,
                                f.call, nullptr, nullptr) != SQLITE_OK) {
      db.fail(std::string("defining ") + f.name);
    }
  }
}

}  // namespace

struct GeoPackageRows::TableRows {
  std::string name;
  std::vector<FieldDef> fields;
  std::int32_t srs_id = 0;
  bool z = false;
  bool has_geometry = true;  // false: an attributes table (no gpkg_geometry_columns row)
  std::unique_ptr<Statement> insert;
  std::optional<std::string> count_trigger;  // GDAL's insert trigger, dropped meanwhile
  std::optional<Envelope> extent;            // of this session's geometries

  [[noreturn]] void fail(const Database& db, const std::string& what) const {
    throw std::runtime_error(db.path() + ": table '" + name + "': " + what + ": " +
                             sqlite3_errmsg(db.handle()));
  }
  void grow(const Envelope& e) {
    if (!extent) {
      extent = e;
      return;
    }
    extent = Envelope{std::min(extent->minx, e.minx), std::max(extent->maxx, e.maxx),
                      std::min(extent->miny, e.miny), std::max(extent->maxy, e.maxy)};
  }
};

GeoPackageRows::GeoPackageRows(const std::string& path, const std::vector<Table>& tables)
    : db_(path, "feature rows") {
  defineEnvelopeFunctions(db_);
  db_.exec("BEGIN");
  for (const Table& t : tables) {
    tables_.push_back(std::make_unique<TableRows>());
    tables_.back()->name = t.name;
    tables_.back()->fields = t.fields;
  }
}

// Its geometry column (none for an attributes table), srs_id and Z flag, its attribute
// columns as the table has them (after the fid and the geometry) and its INSERT. GDAL's
// per-row count trigger out of the way.
void GeoPackageRows::prepare(TableRows& t) {
  Statement geometry(db_,
                     "SELECT column_name, srs_id, z FROM gpkg_geometry_columns "
                     "WHERE lower(table_name) = lower(?)");
  geometry.bind(1, t.name);
  std::string geometry_column;
  t.has_geometry = geometry.step();
  if (t.has_geometry) {
    geometry_column = reinterpret_cast<const char*>(sqlite3_column_text(geometry.handle(), 0));
    t.srs_id = static_cast<std::int32_t>(sqlite3_column_int64(geometry.handle(), 1));
    t.z = sqlite3_column_int(geometry.handle(), 2) != 0;
  }

  Statement info(db_, "PRAGMA table_info(" + quotedIdentifier(t.name) + ")");
  std::vector<std::string> columns;
  while (info.step()) {
    const std::string column = reinterpret_cast<const char*>(sqlite3_column_text(info.handle(), 1));
    const bool primary_key = sqlite3_column_int(info.handle(), 5) != 0;
    if (!primary_key && column != geometry_column) columns.push_back(column);
  }
  bool same = columns.size() == t.fields.size();
  for (std::size_t i = 0; same && i < columns.size(); ++i) {
    same = strcasecmp(columns[i].c_str(), t.fields[i].name.c_str()) == 0;
  }
  if (!same) {
    throw std::runtime_error(db_.path() + ": table '" + t.name + "': its columns are not the " +
                             std::to_string(t.fields.size()) + " fields of the layer");
  }
  std::vector<std::string> inserted;
  if (t.has_geometry) inserted.push_back(geometry_column);
  inserted.insert(inserted.end(), columns.begin(), columns.end());
  std::string sql = "INSERT INTO " + quotedIdentifier(t.name) + " (", values = ") VALUES (";
  for (std::size_t i = 0; i < inserted.size(); ++i) {
    sql += (i ? ", " : "") + quotedIdentifier(inserted[i]);
    values += i ? ", ?" : "?";
  }
  t.insert = std::make_unique<Statement>(db_, sql + values + ")");

  const std::string trigger_name = "trigger_insert_feature_count_" + t.name;
  Statement trigger(db_, "SELECT sql FROM sqlite_master WHERE type = 'trigger' AND name = ?");
  trigger.bind(1, trigger_name);
  if (trigger.step()) {
    t.count_trigger = reinterpret_cast<const char*>(sqlite3_column_text(trigger.handle(), 0));
    db_.exec("DROP TRIGGER " + quotedIdentifier(trigger_name));
  }
}

GeoPackageRows::~GeoPackageRows() {
  tables_.clear();  // statements first: closing the connection then rolls back
}

GeoPackageRows::TableRows& GeoPackageRows::table(int index, std::size_t values) {
  if (finished_) throw std::logic_error(db_.path() + ": rows added after finish()");
  if (index < 0 || index >= static_cast<int>(tables_.size())) {
    throw std::invalid_argument("no layer " + std::to_string(index) + " in " + db_.path());
  }
  TableRows& t = *tables_[index];
  if (values != t.fields.size()) {
    throw std::invalid_argument("layer '" + t.name + "' of " + db_.path() + " needs " +
                                std::to_string(t.fields.size()) + " values, got " +
                                std::to_string(values));
  }
  if (!t.insert) prepare(t);
  return t;
}

void GeoPackageRows::insert(TableRows& t, const std::vector<FieldValue>& values, bool geometry) {
  sqlite3_stmt* s = t.insert->handle();
  if (geometry) {
    sqlite3_bind_blob(s, 1, blob_.data(), static_cast<int>(blob_.size()), SQLITE_STATIC);
  } else if (t.has_geometry) {
    sqlite3_bind_null(s, 1);
  }
  const int first = t.has_geometry ? 2 : 1;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const int at = static_cast<int>(i) + first;
    const FieldValue& v = values[i];
    if (const auto* d = std::get_if<double>(&v)) {
      sqlite3_bind_double(s, at, *d);  // NaN: SQLite stores NULL
    } else if (const auto* n = std::get_if<std::int64_t>(&v)) {
      if (*n < std::numeric_limits<int>::min() || *n > std::numeric_limits<int>::max()) {
        sqlite3_reset(s);
        throw std::invalid_argument(db_.path() + ": table '" + t.name + "', field '" +
                                    t.fields[i].name + "': " + std::to_string(*n) +
                                    " does not fit 32 bits");
      }
      sqlite3_bind_int64(s, at, *n);
    } else if (const auto* text = std::get_if<std::string>(&v)) {
      sqlite3_bind_text(s, at, text->c_str(), -1, SQLITE_STATIC);  // to a NUL, as OGR's c_str()
    } else {
      sqlite3_bind_null(s, at);
    }
  }
  if (sqlite3_step(s) != SQLITE_DONE) {
    const std::string why = sqlite3_errmsg(db_.handle());
    sqlite3_reset(s);
    throw std::runtime_error(db_.path() + ": table '" + t.name + "': cannot insert a row: " + why);
  }
  sqlite3_reset(s);
}

void GeoPackageRows::addPoint(int index, const Vec3& xyz, const std::vector<FieldValue>& values) {
  TableRows& t = table(index, values.size());
  encodePoint(blob_, t.srs_id, xyz, t.z);
  if (!std::isnan(xyz.x()) && !std::isnan(xyz.y())) {
    t.grow({xyz.x(), xyz.x(), xyz.y(), xyz.y()});
  }
  insert(t, values, true);
}

void GeoPackageRows::addRecord(int index, const std::vector<FieldValue>& values) {
  insert(table(index, values.size()), values, false);
}

void GeoPackageRows::addLine(int index, const std::vector<Vec3>& xyz,
                             const std::vector<FieldValue>& values) {
  TableRows& t = table(index, values.size());
  encodeLineString(blob_, t.srs_id, xyz, t.z);
  if (const auto e = blobEnvelope(blob_.data(), static_cast<int>(blob_.size()))) t.grow(*e);
  insert(t, values, true);
}

void GeoPackageRows::finish() {
  if (finished_) return;
  Statement old_extent(db_,
                       "SELECT min_x, min_y, max_x, max_y FROM gpkg_contents "
                       "WHERE lower(table_name) = lower(?) AND min_x IS NOT NULL AND "
                       "min_y IS NOT NULL AND max_x IS NOT NULL AND max_y IS NOT NULL");
  for (auto& owned : tables_) {
    TableRows& t = *owned;
    if (!t.insert) continue;  // no row this session
    old_extent.bind(1, t.name);
    if (old_extent.step()) {
      sqlite3_stmt* s = old_extent.handle();
      t.grow({sqlite3_column_double(s, 0), sqlite3_column_double(s, 2), sqlite3_column_double(s, 1),
              sqlite3_column_double(s, 3)});
    }
    sqlite3_reset(old_extent.handle());
    // As GDAL writes them: SQL text of SQLite's own %.18g, which is not quite the double; the
    // date is OGR_CURRENT_DATE when set (reproducible files), else now.
    const char* date = CPLGetConfigOption("OGR_CURRENT_DATE", nullptr);
    char* last_change = date ? sqlite3_mprintf("'%q'", date)
                             : sqlite3_mprintf("strftime('%%Y-%%m-%%dT%%H:%%M:%%fZ', 'now')");
    char* sql = t.extent ? sqlite3_mprintf(
                               "UPDATE gpkg_contents SET min_x = %.18g, min_y = %.18g, "
                               "max_x = %.18g, max_y = %.18g, last_change = %s "
                               "WHERE lower(table_name) = lower('%q') AND "
                               "lower(data_type) = 'features'",
                               t.extent->minx, t.extent->miny, t.extent->maxx, t.extent->maxy,
                               last_change, t.name.c_str())
                         : sqlite3_mprintf(
                               "UPDATE gpkg_contents SET last_change = %s "
                               "WHERE lower(table_name) = lower('%q')",
                               last_change, t.name.c_str());
    sqlite3_free(last_change);
    const int rc = sqlite3_exec(db_.handle(), sql, nullptr, nullptr, nullptr);
    sqlite3_free(sql);
    if (rc != SQLITE_OK) t.fail(db_, "cannot update gpkg_contents");
    Statement count(db_, "UPDATE gpkg_ogr_contents SET feature_count = (SELECT count(*) FROM " +
                             quotedIdentifier(t.name) + ") WHERE lower(table_name) = lower(?)");
    count.bind(1, t.name);
    if (sqlite3_step(count.handle()) != SQLITE_DONE) {
      t.fail(db_, "cannot update its feature count");
    }
    if (t.count_trigger && sqlite3_exec(db_.handle(), t.count_trigger->c_str(), nullptr, nullptr,
                                        nullptr) != SQLITE_OK) {
      t.fail(db_, "cannot recreate its feature count trigger");
    }
  }
  db_.exec("COMMIT");
  finished_ = true;
}

}  // namespace ommgps::io
