// The packed GeoPackage R-tree against independent truth: SQLite's own rtreecheck(), a
// brute-force search of the points, GDAL's spatial filter, GDAL's own index (its triggers and
// extension row) and edits made through GDAL afterwards.
#include <gtest/gtest.h>

#include <gdal_priv.h>
#include <ogrsf_frmts.h>
#include <sqlite3.h>

#include <random>
#include <set>

#include "ommgps/io/geopackage_rtree.hpp"
#include "ommgps/io/vector_writer.hpp"
#include "test_support.hpp"

using namespace ommgps;
using namespace ommgps::io;

namespace {

class Sqlite {
 public:
  explicit Sqlite(const std::filesystem::path& p) { sqlite3_open(p.string().c_str(), &db_); }
  ~Sqlite() { sqlite3_close(db_); }
  // Every row of a query, its columns as text joined by '|'.
  std::vector<std::string> rows(const std::string& sql) {
    sqlite3_stmt* s = nullptr;
    EXPECT_EQ(sqlite3_prepare_v2(db_, sql.c_str(), -1, &s, nullptr), SQLITE_OK) << sql;
    std::vector<std::string> out;
    while (s && sqlite3_step(s) == SQLITE_ROW) {
      std::string row;
      for (int c = 0; c < sqlite3_column_count(s); ++c) {
        const auto* t = sqlite3_column_text(s, c);
        row += (c ? "|" : "") + std::string(t ? reinterpret_cast<const char*>(t) : "NULL");
      }
      out.push_back(row);
    }
    sqlite3_finalize(s);
    return out;
  }
  std::string one(const std::string& sql) {
    const auto r = rows(sql);
    return r.empty() ? "" : r.front();
  }
  void exec(const std::string& sql) {
    EXPECT_EQ(sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK) << sql;
  }

 private:
  sqlite3* db_ = nullptr;
};

// A bus-like track: a random walk of n points around (530000, 180000), every 7th without a
// geometry (an epoch with no position).
std::vector<std::optional<Vec2>> track(int n) {
  std::mt19937 rng(7);
  std::normal_distribution<double> step(0.0, 6.0);
  std::vector<std::optional<Vec2>> points;
  Vec2 p(530000.0, 180000.0);
  for (int i = 0; i < n; ++i) {
    p += Vec2(step(rng), step(rng));
    points.push_back(i % 7 == 3 ? std::nullopt : std::optional<Vec2>(p));
  }
  return points;
}

std::filesystem::path writeTrack(const std::string& name,
                                 const std::vector<std::optional<Vec2>>& points) {
  const auto path = test::scratchDir(name) / "track.gpkg";
  VectorWriter w(path.string(), "EPSG:27700");
  const int layer = w.addLayer("positions", GeometryType::kPoint25D, {{"i", FieldType::kInteger}});
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::vector<FieldValue> values = {static_cast<std::int64_t>(i)};
    if (points[i]) {
      w.addPoint(layer, {points[i]->x(), points[i]->y(), 10.0}, values);
    } else {
      w.addRecord(layer, values);
    }
  }
  w.commit();
  return path;
}

// fids (1-based, in writing order) of the points inside a window, by brute force.
std::set<std::int64_t> inside(const std::vector<std::optional<Vec2>>& points, double x0, double y0,
                              double x1, double y1) {
  std::set<std::int64_t> ids;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i];
    if (p && p->x() >= x0 && p->x() <= x1 && p->y() >= y0 && p->y() <= y1) ids.insert(i + 1);
  }
  return ids;
}

std::set<std::int64_t> ids(const std::vector<std::string>& rows) {
  std::set<std::int64_t> s;
  for (const auto& r : rows) s.insert(std::stoll(r));
  return s;
}

}  // namespace

TEST(PackedRtree, ASqliteCheckedTreeFindsWhatABruteForceSearchFinds) {
  const auto points = track(6000);  // > 51 x 51: leaves, one inner level, the root
  const auto path = writeTrack("rtree-track", points);
  Sqlite db(path);
  EXPECT_EQ(db.one("SELECT rtreecheck('rtree_positions_geom')"), "ok");
  EXPECT_EQ(
      db.one("SELECT hex(substr(data, 1, 2)) FROM rtree_positions_geom_node WHERE nodeno = 1"),
      "0002");  // the root's depth
  EXPECT_EQ(db.one("SELECT count(*) FROM rtree_positions_geom"),
            db.one("SELECT count(*) FROM positions WHERE geom IS NOT NULL"));
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-400.0, 400.0), size(1.0, 120.0);
  for (int q = 0; q < 60; ++q) {
    const double x0 = 530000.0 + u(rng), y0 = 180000.0 + u(rng);
    const double x1 = x0 + size(rng), y1 = y0 + size(rng);
    const auto exact = inside(points, x0, y0, x1, y1);
    char sql[256];
    std::snprintf(sql, sizeof sql,
                  "SELECT id FROM rtree_positions_geom WHERE maxx >= %.17g AND minx <= %.17g AND "
                  "maxy >= %.17g AND miny <= %.17g",
                  x0, x1, y0, y1);
    const auto found = ids(db.rows(sql));
    for (auto id : exact) EXPECT_TRUE(found.count(id)) << "query " << q << " missed fid " << id;
    // Extra hits are only the float rounding of the stored boxes: a few centimetres out.
    const auto near = inside(points, x0 - 0.07, y0 - 0.07, x1 + 0.07, y1 + 0.07);
    for (auto id : found) EXPECT_TRUE(near.count(id)) << "query " << q << " found fid " << id;
  }
}

TEST(PackedRtree, BoxesAreRoundedOutwardsToFloats) {
  // Floats are 1/16 m apart here: both points lie between two floats, so a box rounded to
  // the nearest float would miss them in a window of a centimetre.
  const std::vector<std::optional<Vec2>> points = {Vec2(530000.01, 180000.99),
                                                   Vec2(530000.05, 180000.93)};
  Sqlite db(writeTrack("rtree-rounding", points));
  for (std::size_t i = 0; i < points.size(); ++i) {
    char sql[256];
    std::snprintf(sql, sizeof sql,
                  "SELECT id FROM rtree_positions_geom WHERE maxx >= %.17g AND minx <= %.17g AND "
                  "maxy >= %.17g AND miny <= %.17g",
                  points[i]->x() - 0.005, points[i]->x() + 0.005, points[i]->y() - 0.005,
                  points[i]->y() + 0.005);
    EXPECT_EQ(db.one(sql), std::to_string(i + 1));
  }
}

TEST(PackedRtree, GdalSeesTheIndexAndItsSpatialFilterAgreesWithABruteForceSearch) {
  const auto points = track(3000);
  const auto path = writeTrack("rtree-gdal", points);
  GDALAllRegister();
  std::unique_ptr<GDALDataset> ds(GDALDataset::Open(path.string().c_str(), GDAL_OF_VECTOR));
  ASSERT_TRUE(ds);
  OGRLayer* has = ds->ExecuteSQL("SELECT HasSpatialIndex('positions', 'geom')", nullptr, nullptr);
  ASSERT_TRUE(has);
  std::unique_ptr<OGRFeature> flag(has->GetNextFeature());
  EXPECT_EQ(flag->GetFieldAsInteger(0), 1);
  ds->ReleaseResultSet(has);
  OGRLayer* layer = ds->GetLayerByName("positions");
  EXPECT_TRUE(layer->TestCapability(OLCFastSpatialFilter));
  layer->SetSpatialFilterRect(529950.0, 179900.0, 530080.0, 180010.0);
  std::set<std::int64_t> found;
  for (auto& f : *layer) found.insert(f->GetFID());
  const auto exact = inside(points, 529950.0, 179900.0, 530080.0, 180010.0);
  EXPECT_GT(exact.size(), 20u);
  EXPECT_EQ(found, exact);
}

TEST(PackedRtree, TriggersAndExtensionRowAreGdalsOwn) {
  const auto ours = writeTrack("rtree-ours", track(200));
  // The same table written by GDAL with its own index.
  const auto theirs = test::scratchDir("rtree-theirs") / "gdal.gpkg";
  GDALAllRegister();
  {
    std::unique_ptr<GDALDataset> ds(GetGDALDriverManager()->GetDriverByName("GPKG")->Create(
        theirs.string().c_str(), 0, 0, 0, GDT_Unknown, nullptr));
    OGRSpatialReference srs;
    srs.importFromEPSG(27700);
    OGRLayer* l = ds->CreateLayer("positions", &srs, wkbPoint25D, nullptr);
    OGRFieldDefn i("i", OFTInteger);
    ASSERT_EQ(l->CreateField(&i), OGRERR_NONE);
    OGRFeature f(l->GetLayerDefn());
    f.SetGeometry(std::make_unique<OGRPoint>(530000.0, 180000.0, 1.0).get());
    ASSERT_EQ(l->CreateFeature(&f), OGRERR_NONE);
  }
  const std::string triggers =
      "SELECT name, sql FROM sqlite_master WHERE type = 'trigger' AND name LIKE 'rtree%' "
      "ORDER BY name";
  const std::string extension = "SELECT * FROM gpkg_extensions ORDER BY table_name";
  const auto expected = Sqlite(theirs).rows(triggers);
  EXPECT_EQ(expected.size(), 6u);
  EXPECT_EQ(Sqlite(ours).rows(triggers), expected);
  EXPECT_EQ(Sqlite(ours).rows(extension), Sqlite(theirs).rows(extension));
}

TEST(PackedRtree, EditsThroughGdalKeepTheIndexCurrent) {
  const auto path = writeTrack("rtree-edits", track(500));
  GDALAllRegister();
  {
    std::unique_ptr<GDALDataset> ds(
        GDALDataset::Open(path.string().c_str(), GDAL_OF_VECTOR | GDAL_OF_UPDATE));
    ASSERT_TRUE(ds);
    OGRLayer* l = ds->GetLayerByName("positions");
    OGRFeature added(l->GetLayerDefn());
    added.SetGeometry(std::make_unique<OGRPoint>(540000.0, 190000.0, 0.0).get());
    ASSERT_EQ(l->CreateFeature(&added), OGRERR_NONE);
    std::unique_ptr<OGRFeature> moved(l->GetFeature(10));
    moved->SetGeometry(std::make_unique<OGRPoint>(520000.0, 170000.0, 0.0).get());
    ASSERT_EQ(l->SetFeature(moved.get()), OGRERR_NONE);
    ASSERT_EQ(l->DeleteFeature(20), OGRERR_NONE);
  }
  Sqlite db(path);
  EXPECT_EQ(db.one("SELECT rtreecheck('rtree_positions_geom')"), "ok");
  EXPECT_EQ(db.one("SELECT id FROM rtree_positions_geom WHERE minx > 539999 AND maxx < 540001"),
            "501");
  EXPECT_EQ(db.one("SELECT minx, miny FROM rtree_positions_geom WHERE id = 10"),
            "520000.0|170000.0");
  EXPECT_EQ(db.one("SELECT count(*) FROM rtree_positions_geom WHERE id = 20"), "0");
}

TEST(PackedRtree, EmptyAndSingleFeatureLayersGiveValidTrees) {
  for (int n : {0, 1}) {
    const auto path = writeTrack("rtree-small-" + std::to_string(n), track(n));
    Sqlite db(path);
    EXPECT_EQ(db.one("SELECT rtreecheck('rtree_positions_geom')"), "ok") << n;
    EXPECT_EQ(db.one("SELECT count(*) FROM rtree_positions_geom"), std::to_string(n));
  }
}

TEST(PackedRtree, AGeometryItCannotBoxIsReportedByTableAndFeature) {
  const auto path = writeTrack("rtree-bad", track(20));
  {
    Sqlite db(path);
    db.exec("CREATE TABLE lines (fid INTEGER PRIMARY KEY, geom BLOB)");
    // A GeoPackage header without an envelope around a WKB line string: nothing to box.
    db.exec("INSERT INTO lines VALUES (1, X'4750000100000000010200000000000000')");
    db.exec("INSERT INTO lines VALUES (2, X'0102')");
  }
  try {
    buildPackedRtrees(path.string(), {{"lines", "fid", "geom"}});
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("table 'lines', feature 1"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("not a point"), std::string::npos) << e.what();
  }
  EXPECT_EQ(Sqlite(path).one("SELECT count(*) FROM sqlite_master WHERE name LIKE 'rtree_lines%'"),
            "0");  // rolled back
}
