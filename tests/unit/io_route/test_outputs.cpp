// AtomicOutput and VectorWriter: an interrupted write keeps the previous file; a committed
// GeoPackage reads back with its layers, attributes, NULLs and CRS.
#include <gtest/gtest.h>

#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <fstream>
#include <sstream>

#include "ommgps/io/atomic_output.hpp"
#include "ommgps/io/vector_writer.hpp"
#include "test_support.hpp"

using namespace ommgps;
using namespace ommgps::io;

namespace {
std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

TEST(AtomicOutput, KeepsThePreviousFileUntilCommitted) {
  const auto dir = test::scratchDir("atomic");
  const auto final_path = dir / "result.csv";
  std::ofstream(final_path) << "old\n";
  {
    AtomicOutput out(final_path);
    EXPECT_EQ(out.tempPath().parent_path(), dir);
    EXPECT_EQ(out.tempPath().extension(), ".csv");
    std::ofstream(out.tempPath()) << "half-writ";
    // Interrupted here: no commit.
  }
  EXPECT_EQ(slurp(final_path), "old\n");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1);  // temp removed
  {
    AtomicOutput out(final_path);
    std::ofstream(out.tempPath()) << "new\n";
    out.commit();
    EXPECT_TRUE(out.committed());
  }
  EXPECT_EQ(slurp(final_path), "new\n");
  AtomicOutput nothing(dir / "sub" / "x.txt");  // creates the folder
  EXPECT_TRUE(std::filesystem::is_directory(dir / "sub"));
  EXPECT_THROW(nothing.commit(), std::filesystem::filesystem_error);
}

// What a process killed mid-write leaves (its temporary and SQLite sidecars) is swept, and
// nothing else: not the final file, not the temporary of a longer name sharing the prefix.
TEST(AtomicOutput, RemovesTheStrayTemporariesOfAPathOnly) {
  const auto dir = test::scratchDir("atomic-stray");
  const auto final_path = dir / "trip1.gpkg";
  std::ofstream(final_path) << "whole\n";
  for (const char* name : {".trip1.gpkg.4242-0.tmp.gpkg", ".trip1.gpkg.4242-0.tmp.gpkg-journal",
                           ".trip1.gpkg.17-3.tmp.gpkg-wal"}) {
    std::ofstream(dir / name) << "partial";
  }
  const char* kept[] = {".trip10.gpkg.4242-1.tmp.gpkg", "trip1.gpkg.4242-0.tmp.gpkg",
                        ".trip1.gpkg.x-0.tmp.gpkg", ".trip1.gpkg.4242-.tmp.gpkg",
                        ".trip1.gpkg.4242-0.tmp.gpkg-other"};
  for (const char* name : kept) std::ofstream(dir / name) << "other";
  EXPECT_EQ(AtomicOutput::removeStrayTemporaries(final_path), 3);
  EXPECT_EQ(slurp(final_path), "whole\n");
  for (const char* name : kept) EXPECT_TRUE(std::filesystem::exists(dir / name)) << name;
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 6);
  EXPECT_EQ(AtomicOutput::removeStrayTemporaries(dir / "absent" / "x.csv"), 0);  // no folder
}

TEST(VectorWriter, GeoPackageReadsBack) {
  const auto path = test::scratchDir("vector-writer") / "out.gpkg";
  {
    VectorWriter w(path.string(), "EPSG:27700");
    const int pts = w.addLayer("vertices", GeometryType::kPoint25D,
                               {{"chainage", FieldType::kReal},
                                {"index", FieldType::kInteger},
                                {"time", FieldType::kTime}});
    w.addPoint(pts, {530000.5, 180000.25, 21.5},
               {1.25, std::int64_t{7}, std::string("2006-01-01T00:00:00")});
    w.addPoint(pts, {530010.0, 180000.0, 0.0},
               {std::monostate{}, std::int64_t{8}, std::monostate{}});
    const int line = w.addLayer("line", GeometryType::kLineString, {{"length", FieldType::kReal}});
    w.addLine(line, {{0, 0, 0}, {3, 4, 0}}, {5.0});
    EXPECT_THROW(w.addLine(line, {{0, 0, 0}}, {}), std::invalid_argument);  // 1 value needed
    EXPECT_FALSE(std::filesystem::exists(path));  // nothing in place before commit
    w.commit();
  }
  GDALAllRegister();
  GDALDataset* ds =
      GDALDataset::FromHandle(GDALOpenEx(path.c_str(), GDAL_OF_VECTOR, nullptr, nullptr, nullptr));
  ASSERT_NE(ds, nullptr);
  OGRLayer* v = ds->GetLayerByName("vertices");
  ASSERT_NE(v, nullptr);
  EXPECT_EQ(v->GetFeatureCount(), 2);
  EXPECT_STREQ(v->GetSpatialRef()->GetAuthorityCode(nullptr), "27700");
  OGRFeature* f = v->GetNextFeature();
  EXPECT_DOUBLE_EQ(f->GetFieldAsDouble("chainage"), 1.25);
  EXPECT_EQ(f->GetFieldAsInteger64("index"), 7);
  EXPECT_STREQ(f->GetFieldAsString("time"), "2006-01-01T00:00:00");
  const OGRPoint* p = f->GetGeometryRef()->toPoint();
  EXPECT_DOUBLE_EQ(p->getX(), 530000.5);
  EXPECT_DOUBLE_EQ(p->getZ(), 21.5);
  OGRFeature::DestroyFeature(f);
  f = v->GetNextFeature();
  EXPECT_TRUE(f->IsFieldNull(f->GetFieldIndex("chainage")));
  OGRFeature::DestroyFeature(f);
  OGRLayer* l = ds->GetLayerByName("line");
  f = l->GetNextFeature();
  EXPECT_DOUBLE_EQ(f->GetGeometryRef()->toLineString()->get_Length(), 5.0);
  OGRFeature::DestroyFeature(f);
  GDALClose(ds);
}

TEST(VectorWriter, UncommittedWriteLeavesNoFile) {
  const auto dir = test::scratchDir("vector-writer-abort");
  {
    VectorWriter w((dir / "out.gpkg").string(), "EPSG:27700");
    w.addLayer("x", GeometryType::kPoint, {});
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}
