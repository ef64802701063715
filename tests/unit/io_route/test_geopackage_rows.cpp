// GeoPackage rows written straight through SQLite (VectorWriter's GPKG path) against the same
// rows written through OGR's CreateFeature on layers created the same way: every column of
// every row (the geometry blobs in hex), gpkg_contents, gpkg_ogr_contents, sqlite_sequence,
// the schema's tables, triggers and indexes, the R-trees' entries, and GDAL reading both back.
#include <gtest/gtest.h>

#include <gdal_priv.h>
#include <ogrsf_frmts.h>
#include <sqlite3.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

#include "ommgps/io/geopackage_rtree.hpp"
#include "ommgps/io/vector_writer.hpp"
#include "test_support.hpp"

using namespace ommgps;
using namespace ommgps::io;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// One call of a writer: a layer, or a row of one.
struct Step {
  enum Kind { kLayer, kPoint, kRecord, kLine } kind;
  int layer = 0;  // the layer's index for a row
  std::string name;
  GeometryType geometry = GeometryType::kPoint;
  std::vector<FieldDef> fields;
  std::vector<Vec3> xyz;  // one for a point
  std::vector<FieldValue> values;
};

Step layer(const std::string& name, GeometryType g, std::vector<FieldDef> fields) {
  return {Step::kLayer, 0, name, g, std::move(fields), {}, {}};
}
Step point(int l, Vec3 p, std::vector<FieldValue> v) {
  return {Step::kPoint, l, "", {}, {}, {p}, std::move(v)};
}
Step record(int l, std::vector<FieldValue> v) {
  return {Step::kRecord, l, "", {}, {}, {}, std::move(v)};
}
Step line(int l, std::vector<Vec3> xyz, std::vector<FieldValue> v) {
  return {Step::kLine, l, "", {}, {}, std::move(xyz), std::move(v)};
}

void throughVectorWriter(const std::filesystem::path& path, const std::vector<Step>& steps) {
  VectorWriter w(path.string(), "EPSG:27700");
  for (const Step& s : steps) {
    switch (s.kind) {
      case Step::kLayer:
        w.addLayer(s.name, s.geometry, s.fields);
        break;
      case Step::kPoint:
        w.addPoint(s.layer, s.xyz.front(), s.values);
        break;
      case Step::kRecord:
        w.addRecord(s.layer, s.values);
        break;
      case Step::kLine:
        w.addLine(s.layer, s.xyz, s.values);
        break;
    }
  }
  w.commit();
}

// The reference: OGR's own row path, on layers created as VectorWriter creates them (point
// layers without GDAL's R-tree, packed once the file is closed).
void throughOgr(const std::filesystem::path& path, const std::vector<Step>& steps) {
  GDALAllRegister();
  GDALDriver* drv = GetGDALDriverManager()->GetDriverByName("GPKG");
  GDALDataset* ds = drv->Create(path.c_str(), 0, 0, 0, GDT_Unknown, nullptr);
  ASSERT_NE(ds, nullptr);
  OGRSpatialReference srs;
  srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  srs.SetFromUserInput("EPSG:27700");
  std::vector<OGRLayer*> layers;
  std::vector<bool> z;
  std::vector<RtreeTable> packed;
  bool in_transaction = false;
  for (const Step& s : steps) {
    if (s.kind == Step::kLayer) {
      if (in_transaction) ds->CommitTransaction();
      in_transaction = false;
      const bool point =
          s.geometry == GeometryType::kPoint || s.geometry == GeometryType::kPoint25D;
      const OGRwkbGeometryType types[] = {wkbPoint, wkbLineString, wkbPoint25D, wkbLineString25D};
      const char* no_index[] = {"SPATIAL_INDEX=NO", nullptr};
      OGRLayer* l = ds->CreateLayer(s.name.c_str(), &srs, types[static_cast<int>(s.geometry)],
                                    const_cast<char**>(point ? no_index : nullptr));
      ASSERT_NE(l, nullptr);
      if (point) packed.push_back({l->GetName(), l->GetFIDColumn(), l->GetGeometryColumn()});
      for (const auto& f : s.fields) {
        const OGRFieldType t = f.type == FieldType::kReal      ? OFTReal
                               : f.type == FieldType::kInteger ? OFTInteger
                                                               : OFTString;
        OGRFieldDefn defn(f.name.c_str(), t);
        ASSERT_EQ(l->CreateField(&defn), OGRERR_NONE);
      }
      layers.push_back(l);
      z.push_back(s.geometry == GeometryType::kPoint25D ||
                  s.geometry == GeometryType::kLineString25D);
      continue;
    }
    if (!in_transaction) in_transaction = ds->StartTransaction() == OGRERR_NONE;
    OGRLayer* l = layers[s.layer];
    OGRFeature f(l->GetLayerDefn());
    for (std::size_t i = 0; i < s.values.size(); ++i) {
      const auto& v = s.values[i];
      const int k = static_cast<int>(i);
      if (const auto* d = std::get_if<double>(&v)) {
        f.SetField(k, *d);
      } else if (const auto* n = std::get_if<std::int64_t>(&v)) {
        f.SetField(k, static_cast<int>(*n));
      } else if (const auto* t = std::get_if<std::string>(&v)) {
        f.SetField(k, t->c_str());
      } else {
        f.SetFieldNull(k);
      }
    }
    if (s.kind == Step::kPoint) {
      const Vec3& p = s.xyz.front();
      auto* g = new OGRPoint(p.x(), p.y());
      if (z[s.layer]) g->setZ(p.z());
      f.SetGeometryDirectly(g);
    } else if (s.kind == Step::kLine) {
      auto* g = new OGRLineString;
      for (const auto& p : s.xyz) {
        if (z[s.layer]) {
          g->addPoint(p.x(), p.y(), p.z());
        } else {
          g->addPoint(p.x(), p.y());
        }
      }
      f.SetGeometryDirectly(g);
    }
    ASSERT_EQ(l->CreateFeature(&f), OGRERR_NONE);
  }
  if (in_transaction) ds->CommitTransaction();
  GDALClose(ds);
  buildPackedRtrees(path.string(), packed);
}

// Every row of a query, each value tagged with its storage class; reals to 17 digits.
std::vector<std::string> rows(sqlite3* db, const std::string& sql) {
  sqlite3_stmt* s = nullptr;
  EXPECT_EQ(sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr), SQLITE_OK)
      << sql << ": " << sqlite3_errmsg(db);
  std::vector<std::string> out;
  while (s && sqlite3_step(s) == SQLITE_ROW) {
    std::string row;
    for (int c = 0; c < sqlite3_column_count(s); ++c) {
      row += c ? " | " : "";
      switch (sqlite3_column_type(s, c)) {
        case SQLITE_NULL:
          row += "NULL";
          break;
        case SQLITE_INTEGER:
          row += "i:" + std::to_string(sqlite3_column_int64(s, c));
          break;
        case SQLITE_FLOAT: {
          char b[40];
          std::snprintf(b, sizeof b, "r:%.17g", sqlite3_column_double(s, c));
          row += b;
          break;
        }
        case SQLITE_TEXT:
          row += "t:" + std::string(reinterpret_cast<const char*>(sqlite3_column_text(s, c)));
          break;
        default: {
          const auto* p = static_cast<const unsigned char*>(sqlite3_column_blob(s, c));
          row += "x:";
          for (int i = 0; i < sqlite3_column_bytes(s, c); ++i) {
            char b[3];
            std::snprintf(b, sizeof b, "%02X", p[i]);
            row += b;
          }
        }
      }
    }
    out.push_back(row);
  }
  sqlite3_finalize(s);
  return out;
}

std::string quoted(const std::string& identifier) {
  std::string q = "\"";
  for (char c : identifier) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// What the two files must share, section by section.
std::vector<std::string> dumpSqlite(const std::filesystem::path& path) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  std::vector<std::string> out;
  const auto section = [&](const std::string& title, const std::string& sql) {
    out.push_back("== " + title);
    for (auto& r : rows(db, sql)) out.push_back(std::move(r));
  };
  section("gpkg_contents (no last_change)",
          "SELECT table_name, data_type, identifier, description, min_x, min_y, max_x, max_y, "
          "srs_id FROM gpkg_contents ORDER BY table_name");
  section("gpkg_ogr_contents", "SELECT * FROM gpkg_ogr_contents ORDER BY table_name");
  section("gpkg_geometry_columns", "SELECT * FROM gpkg_geometry_columns ORDER BY table_name");
  section("gpkg_extensions", "SELECT * FROM gpkg_extensions ORDER BY table_name, extension_name");
  section("gpkg_spatial_ref_sys", "SELECT * FROM gpkg_spatial_ref_sys ORDER BY srs_id");
  section("sqlite_sequence", "SELECT * FROM sqlite_sequence ORDER BY name");
  section("schema", "SELECT type, name, tbl_name, sql FROM sqlite_master ORDER BY type, name");
  section("application_id", "PRAGMA application_id");
  section("user_version", "PRAGMA user_version");
  for (const auto& t : rows(db, "SELECT table_name FROM gpkg_contents ORDER BY table_name")) {
    const std::string name = t.substr(2);
    section("table " + name, "SELECT * FROM " + quoted(name) + " ORDER BY 1");
  }
  for (const auto& t : rows(db,
                            "SELECT name FROM sqlite_master WHERE type = 'table' AND "
                            "sql LIKE 'CREATE VIRTUAL TABLE%rtree%' ORDER BY name")) {
    const std::string name = t.substr(2);
    section("rtree " + name, "SELECT * FROM " + quoted(name) + " ORDER BY id");
    std::string literal;
    for (char c : name) literal += c == '\'' ? std::string("''") : std::string(1, c);
    section("rtreecheck " + name, "SELECT rtreecheck('" + literal + "')");
  }
  sqlite3_close(db);
  return out;
}

struct Window {
  double x0, y0, x1, y1;
};

// GDAL reading the file: per layer its count, extent, a spatial filter's fids, and every
// feature's fid, fields and geometry.
std::vector<std::string> dumpGdal(const std::filesystem::path& path, const Window& window) {
  GDALAllRegister();
  GDALDataset* ds =
      GDALDataset::FromHandle(GDALOpenEx(path.c_str(), GDAL_OF_VECTOR, nullptr, nullptr, nullptr));
  EXPECT_NE(ds, nullptr) << path;
  std::vector<std::string> out;
  if (!ds) return out;
  for (int i = 0; i < ds->GetLayerCount(); ++i) {
    OGRLayer* l = ds->GetLayer(i);
    std::ostringstream s;
    s.precision(17);
    s << "layer " << l->GetName() << " count " << l->GetFeatureCount(false) << " "
      << l->GetFeatureCount(true) << " geometry " << OGRGeometryTypeToName(l->GetGeomType());
    OGREnvelope e;
    if (l->GetExtent(&e, false) == OGRERR_NONE) {
      s << " extent " << e.MinX << " " << e.MinY << " " << e.MaxX << " " << e.MaxY;
    } else {
      s << " no extent";
    }
    s << " index " << l->TestCapability(OLCFastSpatialFilter);
    out.push_back(s.str());
    l->SetSpatialFilterRect(window.x0, window.y0, window.x1, window.y1);
    std::string inside = "filter:";
    for (auto& f : *l) inside += " " + std::to_string(f->GetFID());
    out.push_back(inside);
    l->SetSpatialFilter(nullptr);
    for (auto& f : *l) {
      std::ostringstream r;
      r << "fid " << f->GetFID();
      for (int k = 0; k < f->GetFieldCount(); ++k) {
        r << " | " << f->GetFieldDefnRef(k)->GetNameRef() << "=";
        if (f->IsFieldNull(k)) {
          r << "NULL";
        } else {
          r << f->GetFieldAsString(k);
        }
      }
      if (const OGRGeometry* g = f->GetGeometryRef()) {
        char* wkt = nullptr;
        g->exportToWkt(&wkt, wkbVariantIso);
        r << " | " << wkt;
        CPLFree(wkt);
      } else {
        r << " | no geometry";
      }
      out.push_back(r.str());
    }
  }
  GDALClose(ds);
  return out;
}

// Both writers, then the same file section by section, line by line.
void expectSameFiles(const std::string& name, const std::vector<Step>& steps,
                     const Window& window) {
  const auto dir = test::scratchDir(name);
  const auto ours = dir / "vector_writer.gpkg", theirs = dir / "ogr.gpkg";
  throughVectorWriter(ours, steps);
  throughOgr(theirs, steps);
  const auto a = dumpSqlite(ours), b = dumpSqlite(theirs);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << "line " << i;
  const auto ga = dumpGdal(ours, window), gb = dumpGdal(theirs, window);
  ASSERT_EQ(ga.size(), gb.size());
  for (std::size_t i = 0; i < ga.size(); ++i) EXPECT_EQ(ga[i], gb[i]) << "line " << i;
}

const std::vector<FieldDef> kFields = {{"chainage", FieldType::kReal},
                                       {"count", FieldType::kInteger},
                                       {"label", FieldType::kString},
                                       {"time", FieldType::kTime}};

}  // namespace

TEST(GeoPackageRows, PointsOf2DAnd3DLayersWithAwkwardValuesAreOgrsOwn) {
  const std::string quotes = "it's \"quoted\"; -- 'x'", non_ascii = "Zürich – 東京 ✓";
  expectSameFiles(
      "gpkg-rows-points",
      {layer("positions", GeometryType::kPoint25D, kFields),
       layer("beacons", GeometryType::kPoint, kFields),
       point(0, {530000.5, 180000.25, 21.5}, {1.25, std::int64_t{7}, quotes, std::string("t")}),
       record(0, {2.5, std::int64_t{8}, non_ascii, std::monostate{}}),
       point(0, {530010.0, 180001.0, -3.0},
             {std::monostate{}, std::monostate{}, std::monostate{}, std::monostate{}}),
       point(0, {-1e7, 1e7, 0.0}, {kNaN, std::int64_t{2147483647}, std::string(""), quotes}),
       point(0, {530020.0, 179990.0, kNaN}, {kInf, std::int64_t{-2147483647 - 1}, non_ascii, ""}),
       point(0, {530030.0, 180002.0, 1e300}, {-kInf, std::int64_t{0}, std::string("a"), "b"}),
       point(0, {530040.0, 180003.0, 0.0}, {1e308, std::int64_t{-1}, "x", "y"}),
       point(0, {530050.0, 180004.0, 0.0}, {-1e308, std::int64_t{1}, "x", "y"}),
       point(0, {530060.0, 180005.0, 0.0}, {-0.0, std::int64_t{1}, "x", "y"}),
       point(0, {530070.0, 180006.0, 0.0}, {4.9e-324, std::int64_t{1}, "x", "y"}),
       point(0, {530080.0, 180007.0, 0.0}, {0.1 + 0.2, std::int64_t{1}, "x", "y"}),
       point(1, {530001.0, 180001.0, 99.0}, {1.0, std::int64_t{1}, "b1", "t1"}),
       record(1, {2.0, std::int64_t{2}, "b2", "t2"}),
       point(1, {529999.0, 180011.0, 0.0}, {3.0, std::int64_t{3}, "b3", "t3"})},
      Window{530005, 179995, 530045, 180003.5});
}

TEST(GeoPackageRows, EmptyPointsAndValuesOfAnotherTypeThanTheirFieldAreConvertedAsOgrDoes) {
  expectSameFiles("gpkg-rows-convert",
                  {layer("p", GeometryType::kPoint25D, kFields),
                   point(0, {kNaN, 1.0, 2.0}, {std::int64_t{7}, 2.75, 0.1, std::int64_t{-5}}),
                   point(0, {1.0, kNaN, 2.0}, {std::string("3.5"), std::string("12"), 1e20, 2.5}),
                   point(0, {5.0, 6.0, 7.0}, {std::int64_t{-3}, -2.5, std::int64_t{42}, 1.0 / 3}),
                   point(0, {8.0, 9.0, 10.0}, {std::string("x"), 3e9, kNaN, kInf})},
                  Window{0, 0, 100, 100});
}

TEST(GeoPackageRows, LinesOf2DAnd3DLayersKeepGdalsRtreeAndExtent) {
  expectSameFiles("gpkg-rows-lines",
                  {layer("route", GeometryType::kLineString, {{"length", FieldType::kReal}}),
                   layer("route z", GeometryType::kLineString25D, {{"length", FieldType::kReal}}),
                   line(0, {{0, 0, 0}, {3, 4, 0}}, {5.0}),
                   line(0, {{10, -5, 0}, {12, 7, 0}, {-2, 3, 0}}, {kNaN}),
                   line(0, {{100, 100, 0}}, {0.0}), line(0, {}, {std::monostate{}}),
                   record(0, {1.0}), line(1, {{1, 2, 7}, {3, 5, 9}, {4, 1, -2}}, {1.5}),
                   line(1, {}, {2.5}), line(1, {{-1e6, 5e6, 1}, {2e6, -3e6, 2}}, {3.5})},
                  Window{-1, -1, 4, 4.5});
}

TEST(GeoPackageRows, NamesThatNeedQuotingEmptyLayersAndLayersAddedAfterRows) {
  const std::vector<FieldDef> odd = {{"a \"b\"", FieldType::kReal},
                                     {"c'd", FieldType::kInteger},
                                     {"select", FieldType::kString},
                                     {"Ünï", FieldType::kTime}};
  expectSameFiles("gpkg-rows-later",
                  {layer("points \"of\" 'it'", GeometryType::kPoint25D, odd),
                   layer("empty", GeometryType::kPoint, {{"x", FieldType::kReal}}),
                   layer("no fields", GeometryType::kPoint, {}),
                   point(0, {1, 2, 3}, {1.0, std::int64_t{1}, "a", "b"}), point(2, {4, 5, 6}, {}),
                   layer("line", GeometryType::kLineString, {{"length", FieldType::kReal}}),
                   line(3, {{0, 0, 0}, {3, 4, 0}}, {5.0}),
                   point(0, {7, 8, 9}, {2.0, std::int64_t{2}, "c", "d"}),
                   layer("later points", GeometryType::kPoint, {{"n", FieldType::kInteger}}),
                   layer("later empty", GeometryType::kLineString25D, {}),
                   point(4, {10, 11, 0}, {std::int64_t{3}}), record(4, {std::int64_t{4}}),
                   line(3, {{1, 1, 0}, {2, 2, 0}}, {1.4}),
                   record(0, {3.0, std::int64_t{3}, std::monostate{}, std::monostate{}})},
                  Window{0, 0, 5, 5});
}

TEST(GeoPackageRows, LayersAreListedInTheOrderOgrCreatesTheirTables) {
  // OGR creates a table at its first row, the others when the rows are committed.
  expectSameFiles("gpkg-rows-order",
                  {layer("a", GeometryType::kPoint, {}), layer("b", GeometryType::kPoint, {}),
                   layer("c", GeometryType::kPoint, {}), layer("d", GeometryType::kPoint, {}),
                   point(2, {1, 1, 0}, {}), point(0, {2, 2, 0}, {}), point(2, {3, 3, 0}, {}),
                   layer("e", GeometryType::kPoint, {}), layer("f", GeometryType::kPoint, {}),
                   point(5, {4, 4, 0}, {}), layer("g", GeometryType::kPoint, {})},
                  Window{0, 0, 5, 5});
}

TEST(GeoPackageRows, AThousandsOfEpochsTrackGivesTheSameFileAndIndex) {
  std::mt19937 rng(11);
  std::normal_distribution<double> step(0.0, 6.0);
  std::vector<Step> steps = {layer("positions", GeometryType::kPoint25D, kFields),
                             layer("raw_fixes", GeometryType::kPoint25D, kFields)};
  Vec3 p(530000.0, 180000.0, 20.0);
  for (int i = 0; i < 3000; ++i) {
    p += Vec3(step(rng), step(rng), 0.1 * step(rng));
    const std::vector<FieldValue> v = {p.x() - 530000.0, std::int64_t{i},
                                       i % 3 ? FieldValue(std::string("fix")) : FieldValue(),
                                       std::string("2026-01-01T00:00:") + std::to_string(i % 60)};
    steps.push_back(i % 7 == 3 ? record(0, v) : point(0, p, v));
    steps.push_back(point(1, p + Vec3(1.5, -2.5, 0.0), v));
  }
  expectSameFiles("gpkg-rows-track", steps, Window{529950, 179950, 530050, 180050});
}

TEST(GeoPackageRows, LastChangeIsOgrCurrentDateWhenSetAsGdalWritesIt) {
  const auto dir = test::scratchDir("gpkg-rows-date");
  const std::vector<Step> steps = {layer("p", GeometryType::kPoint, {{"x", FieldType::kReal}}),
                                   layer("q", GeometryType::kLineString, {}),
                                   point(0, {1, 2, 0}, {1.0}), line(1, {{0, 0, 0}, {1, 1, 0}}, {}),
                                   layer("r", GeometryType::kPoint, {})};
  CPLSetConfigOption("OGR_CURRENT_DATE", "2006-01-02T03:04:05.678Z");
  throughVectorWriter(dir / "ours.gpkg", steps);
  throughOgr(dir / "ogr.gpkg", steps);
  CPLSetConfigOption("OGR_CURRENT_DATE", nullptr);
  const auto dates = [](const std::filesystem::path& p) {
    sqlite3* db = nullptr;
    sqlite3_open_v2(p.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
    const auto r = rows(db, "SELECT table_name, last_change FROM gpkg_contents ORDER BY 1");
    sqlite3_close(db);
    return r;
  };
  EXPECT_EQ(dates(dir / "ours.gpkg"), dates(dir / "ogr.gpkg"));
  EXPECT_EQ(dates(dir / "ours.gpkg").front(), "t:p | t:2006-01-02T03:04:05.678Z");
}

TEST(GeoPackageRows, AnIntegerBeyond32BitsIsRefusedNamingFileTableAndField) {
  const auto path = test::scratchDir("gpkg-rows-int") / "out.gpkg";
  VectorWriter w(path.string(), "EPSG:27700");
  const int l = w.addLayer("counts", GeometryType::kPoint, kFields);
  w.addPoint(l, {1, 2, 0}, {1.0, std::int64_t{1}, "a", "b"});
  try {
    w.addPoint(l, {1, 2, 0}, {1.0, std::int64_t{1} << 32, "a", "b"});
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("field 'count': 4294967296 does not fit 32 bits"), std::string::npos)
        << what;
    EXPECT_NE(what.find("table 'counts'"), std::string::npos) << what;
    EXPECT_NE(what.find(".gpkg"), std::string::npos) << what;
  }
  try {  // another type than the field's: converted by OGR, refused the same way
    w.addPoint(l, {1, 2, 0}, {std::int64_t{-5000000000}, std::int64_t{1}, "a", "b"});
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("field 'chainage': -5000000000 does not fit 32 bits"),
              std::string::npos)
        << e.what();
  }
  w.addPoint(l, {3, 4, 0}, {2.0, std::int64_t{2}, "c", "d"});  // the writer goes on
  w.commit();
  GDALAllRegister();
  GDALDataset* ds =
      GDALDataset::FromHandle(GDALOpenEx(path.c_str(), GDAL_OF_VECTOR, nullptr, nullptr, nullptr));
  ASSERT_NE(ds, nullptr);
  EXPECT_EQ(ds->GetLayerByName("counts")->GetFeatureCount(), 2);
  GDALClose(ds);
}

TEST(GeoPackageRows, AnUncommittedWriterLeavesThePreviousFileAndNoTemporary) {
  const auto dir = test::scratchDir("gpkg-rows-abort");
  const auto path = dir / "out.gpkg";
  throughVectorWriter(path, {layer("kept", GeometryType::kPoint, {{"x", FieldType::kReal}}),
                             point(0, {1, 2, 0}, {1.0})});
  const auto before = dumpSqlite(path);
  {
    VectorWriter w(path.string(), "EPSG:27700");
    const int l = w.addLayer("kept", GeometryType::kPoint, {{"x", FieldType::kReal}});
    for (int i = 0; i < 100; ++i) w.addPoint(l, {double(i), 0, 0}, {double(i)});
    w.addLayer("more", GeometryType::kLineString, {});  // the rows committed to the temporary
    w.addLine(1, {{0, 0, 0}, {1, 1, 0}}, {});
    // Interrupted here: no commit.
  }
  EXPECT_EQ(dumpSqlite(path), before);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1);
}

TEST(GeoPackageRows, GdalOptionsOfTheThreadAreAsTheyWereAfterwards) {
  // VectorWriter opens GDAL's connections unsynced and without SpatiaLite, and only those.
  CPLSetThreadLocalConfigOption("SPATIALITE_LOAD", "YES");
  throughVectorWriter(test::scratchDir("gpkg-rows-options") / "out.gpkg",
                      {layer("a", GeometryType::kPoint, {}), point(0, {1, 1, 0}, {}),
                       layer("b", GeometryType::kPoint, {}), point(1, {2, 2, 0}, {})});
  EXPECT_STREQ(CPLGetThreadLocalConfigOption("SPATIALITE_LOAD", nullptr), "YES");
  EXPECT_EQ(CPLGetThreadLocalConfigOption("OGR_SQLITE_SYNCHRONOUS", nullptr), nullptr);
  CPLSetThreadLocalConfigOption("SPATIALITE_LOAD", nullptr);
}
