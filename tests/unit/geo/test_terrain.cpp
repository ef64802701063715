// Terrain: bilinear interpolation is exact on a tilted plane; holes, edges, other CRSs, the
// block cache, and real rasters compared with GDAL's own RasterIO values.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <optional>
#include <random>

#include "ommgps/core/input_error.hpp"
#include "ommgps/geo/crs_transform.hpp"
#include "ommgps/geo/terrain.hpp"
#include "raster_fixture.hpp"
#include "test_support.hpp"

using namespace ommgps;
using namespace ommgps::geo;

namespace {
// A plane through central London: 20 m at (530000, 180000), 3 % up to the east, 1 % south.
double plane(double e, double n) {
  return 20.0 + 0.03 * (e - 530000.0) - 0.01 * (n - 180000.0);
}

test::RasterSpec londonSpec() {
  test::RasterSpec s;
  s.x0 = 529000.0;
  s.y0 = 181000.0;
  s.cell = 10.0;
  s.cols = 200;
  s.rows = 150;
  return s;
}

// Pixel centre (i, j) of a raster in its own CRS.
Vec2 centre(const double gt[6], int i, int j) {
  return {gt[0] + (i + 0.5) * gt[1], gt[3] + (j + 0.5) * gt[5]};
}

double gdalValue(GDALDataset* ds, int i, int j) {
  double v = 0.0;
  EXPECT_EQ(
      ds->GetRasterBand(1)->RasterIO(GF_Read, i, j, 1, 1, &v, 1, 1, GDT_Float64, 0, 0, nullptr),
      CE_None);
  return v;
}
}  // namespace

TEST(Terrain, BilinearIsExactOnATiltedPlane) {
  const auto path = (test::scratchDir("terrain-plane") / "plane.tif").string();
  test::writeRaster(path, londonSpec(), plane);
  const Terrain t(path, "EPSG:27700");
  EXPECT_FALSE(t.reprojects());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> e(529005.0, 530995.0), n(179505.0, 180995.0);
  for (int k = 0; k < 2000; ++k) {
    const Vec2 p(e(rng), n(rng));
    const auto h = t.height(p);
    ASSERT_TRUE(h) << p.transpose();
    EXPECT_NEAR(*h, plane(p.x(), p.y()), 1e-9);
  }
  // A node centre and the last node of the grid.
  EXPECT_NEAR(*t.height({529005.0, 180995.0}), plane(529005.0, 180995.0), 1e-12);
  EXPECT_NEAR(*t.height({530995.0, 179505.0}), plane(530995.0, 179505.0), 1e-12);
  EXPECT_EQ(t.stats().outside + t.stats().nodata, 0u);
}

TEST(Terrain, BilinearBetweenNodesIsTheWeightedMean) {
  // Node values 0, 1, 2, 3 around one cell: at (u, v) = (0.25, 0.5) the value is known.
  test::RasterSpec s;
  s.cols = 2;
  s.rows = 2;
  s.cell = 1.0;
  s.y0 = 2.0;
  const auto path = (test::scratchDir("terrain-cell") / "cell.tif").string();
  test::writeRaster(path, s,
                    [](double x, double y) { return (x > 1 ? 1.0 : 0.0) + (y < 1 ? 2.0 : 0.0); });
  const Terrain t(path);
  // Nodes at x = 0.5, 1.5 and y = 1.5 (top row), 0.5 (bottom row).
  const double u = 0.25, v = 0.5;  // from the top-left node, v downwards
  const double expected = (1 - u) * (1 - v) * 0 + u * (1 - v) * 1 + (1 - u) * v * 2 + u * v * 3;
  EXPECT_NEAR(*t.height({0.5 + u, 1.5 - v}), expected, 1e-12);
}

TEST(Terrain, NodataAndOutsideAreReportedNotZero) {
  test::RasterSpec s = londonSpec();
  const auto path = (test::scratchDir("terrain-holes") / "holes.tif").string();
  // One hole: the node at pixel (50, 40), centre (529505, 180595).
  test::writeRaster(path, s, [&](double x, double y) {
    return std::fabs(x - 529505.0) < 1 && std::fabs(y - 180595.0) < 1 ? s.nodata : plane(x, y);
  });
  const Terrain t(path, "EPSG:27700");
  // The four cells around the hole have no height; one cell further they do.
  for (const Vec2& p :
       {Vec2(529501, 180599), Vec2(529509, 180599), Vec2(529501, 180591), Vec2(529509, 180591)}) {
    EXPECT_FALSE(t.height(p)) << p.transpose();
  }
  EXPECT_TRUE(t.height({529515.0, 180599.0}));
  EXPECT_EQ(t.stats().nodata, 4u);
  // Outside: beyond the raster, and in the half cell between the edge and the first node.
  EXPECT_FALSE(t.height({528000.0, 180000.0}));
  EXPECT_FALSE(t.height({529002.0, 180500.0}));
  EXPECT_TRUE(t.height({529005.0, 180500.0}));
  EXPECT_EQ(t.stats().outside, 2u);
  EXPECT_EQ(t.stats().queries, 8u);
}

TEST(Terrain, TransformsQueriesIntoTheRasterCrs) {
  // The plane is defined in UTM 30N coordinates; queries come in British National Grid.
  const CrsTransform bng_to_utm("EPSG:27700", "EPSG:32630");
  const Vec2 c = *bng_to_utm.forward(Vec2(530000.0, 180000.0));
  const auto utm_plane = [&](double x, double y) {
    return 10.0 + 0.02 * (x - c.x()) + 0.01 * (y - c.y());
  };
  test::RasterSpec s;
  s.crs = "EPSG:32630";
  s.x0 = c.x() - 1000.0;
  s.y0 = c.y() + 1000.0;
  s.cols = s.rows = 200;
  const auto path = (test::scratchDir("terrain-utm") / "utm.tif").string();
  test::writeRaster(path, s, utm_plane);
  const Terrain t(path, "EPSG:27700");
  EXPECT_TRUE(t.reprojects());
  for (const Vec2& p : {Vec2(530000, 180000), Vec2(530400, 179700), Vec2(529500, 180800)}) {
    const Vec2 q = *bng_to_utm.forward(p);
    ASSERT_TRUE(t.height(p));
    EXPECT_NEAR(*t.height(p), utm_plane(q.x(), q.y()), 1e-6);
  }
}

TEST(Terrain, BlockCacheKeepsATripCheap) {
  const auto path = (test::scratchDir("terrain-cache") / "plane.tif").string();
  test::writeRaster(path, londonSpec(), plane);
  TerrainOptions o;
  o.block_size = 64;
  o.cache_blocks = 4;
  const Terrain t(path, "EPSG:27700", o);
  // 10,000 lookups along a 1.9 km line crossing 4 block columns, back and forth 5 times.
  for (int pass = 0; pass < 5; ++pass) {
    for (int k = 0; k < 2000; ++k) t.height({529050.0 + k * 0.95, 180300.0});
  }
  EXPECT_EQ(t.stats().queries, 10000u);
  EXPECT_LE(t.stats().block_reads, 4u * 5u * 2u);  // re-reads only when the line comes back
  EXPECT_GE(t.stats().block_reads, 4u);
}

// A stripped (GDAL's default layout) 512 x 512 Float64 plane: 4 KiB strips of one row.
std::string stripedPlane(const std::string& folder) {
  const auto path = (test::scratchDir(folder) / "plane.tif").string();
  test::RasterSpec spec = londonSpec();
  spec.cols = spec.rows = 512;
  test::writeRaster(path, spec, plane);
  return path;
}

// GDAL's cache use for n of the plane's strips: their bytes and GDAL's few per block.
void expectStripsCached(GIntBig used, int n) {
  const GIntBig strips = static_cast<GIntBig>(n) * 512 * sizeof(double);
  EXPECT_GE(used, strips);
  EXPECT_LE(used, strips + n * 256);
}

TEST(Terrain, GdalKeepsTheStripsUnderSeveralBlocksWithinItsBudget) {
  // A west-east pass over one row of 64 x 64 blocks reads the same 64 strips eight times:
  // GDAL keeps them, so they are decoded once; the next row's strips join them while the
  // budget holds both, and replace them when it holds one.
  const auto path = stripedPlane("terrain-gdal-strips");
  const test::RasterSpec spec = londonSpec();
  const std::size_t band = 64 * 512 * sizeof(double);
  for (const std::size_t budget : {2 * band, band}) {
    SCOPED_TRACE(budget);
    const GIntBig before = GDALGetCacheUsed64();
    TerrainOptions o;
    o.block_size = 64;
    o.file_cache_bytes = budget;
    const Terrain t(path, "EPSG:27700", o);
    for (int i = 0; i < 8; ++i) t.height({spec.x0 + 5.0 + i * 640.0, spec.y0 - 5.0});
    EXPECT_EQ(t.stats().block_reads, 8u);
    expectStripsCached(GDALGetCacheUsed64() - before, 64);
    t.height({spec.x0 + 5.0, spec.y0 - 645.0});  // the next row of blocks
    expectStripsCached(GDALGetCacheUsed64() - before, budget == band ? 64 : 128);
  }
}

TEST(Terrain, GdalsCopyStaysWithinTheBudgetAndGoesWithTheTerrain) {
  // Past file_cache_bytes GDAL's copy is dropped, so over a large DTM it never grows towards
  // GDAL_CACHEMAX; closing the Terrain gives GDAL's cache back.
  const auto path = stripedPlane("terrain-gdal-cache");
  const test::RasterSpec spec = londonSpec();
  const GIntBig before = GDALGetCacheUsed64();
  {
    TerrainOptions o;
    o.block_size = 64;
    o.file_cache_bytes = 3 * 64 * 512 * sizeof(double);
    const Terrain t(path, "EPSG:27700", o);
    GIntBig most = 0;
    for (int k = 0; k < 500; ++k) {
      const double f = k / 500.0;
      t.height({spec.x0 + 20.0 + f * 5000.0, spec.y0 - 20.0 - f * 5000.0});
      most = std::max(most, GDALGetCacheUsed64() - before);
    }
    EXPECT_GE(t.stats().block_reads, 8u);  // the diagonal crossed all 8 rows of blocks
    EXPECT_GE(most, static_cast<GIntBig>(2 * 64 * 512 * sizeof(double)));
    EXPECT_LE(most, static_cast<GIntBig>(o.file_cache_bytes + 3 * 64 * 256));
  }
  EXPECT_EQ(GDALGetCacheUsed64(), before);
}

// A band of `type` whose node (i, j) holds value(i, j), read back through GDAL's own RasterIO
// as the truth, and the Terrain's height at every node and cell middle.
// tile > 0: a tiled GeoTIFF whose tiles are the cache's blocks.
void expectNodesExact(GDALDataType type, const std::function<double(int, int)>& value,
                      std::size_t bytes_per_node, int tile = 0) {
  SCOPED_TRACE(std::string(GDALGetDataTypeName(type)) + " tile " + std::to_string(tile));
  test::RasterSpec s = londonSpec();
  s.type = type;
  s.tile = tile;
  s.cols = 90;
  s.rows = 70;
  // A folder per test: ctest runs the tests that share this helper in parallel.
  const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const auto path = (test::scratchDir("terrain-types-" + name) / "band.tif").string();
  const auto ij = [&](double x, double y) {
    return value(static_cast<int>((x - s.x0) / s.cell), static_cast<int>((s.y0 - y) / s.cell));
  };
  test::writeRaster(path, s, ij);
  TerrainOptions o;
  o.block_size = 32;
  const GIntBig gdal_cache = GDALGetCacheUsed64();
  std::optional<Terrain> t(std::in_place, path, "", o);
  GDALDataset* ds = GDALDataset::FromHandle(GDALOpen(path.c_str(), GA_ReadOnly));
  ASSERT_NE(ds, nullptr);
  double gt[6];
  ds->GetGeoTransform(gt);
  for (int j = 0; j + 1 < s.rows; ++j) {
    for (int i = 0; i + 1 < s.cols; ++i) {
      const double v = gdalValue(ds, i, j);
      ASSERT_EQ(t->height(centre(gt, i, j)).value_or(NAN), v) << i << ", " << j;
      const double mean = 0.25 * (v + gdalValue(ds, i + 1, j) + gdalValue(ds, i, j + 1) +
                                  gdalValue(ds, i + 1, j + 1));
      const Vec2 mid = 0.5 * (centre(gt, i, j) + centre(gt, i + 1, j + 1));
      ASSERT_NEAR(t->height(mid).value_or(NAN), mean, 1e-9 * (1 + std::fabs(mean)));
    }
  }
  GDALClose(ds);
  EXPECT_EQ(t->stats().block_buffers, 9u);  // 3 x 3 blocks of 32 x 32 nodes, all cached
  EXPECT_EQ(t->stats().cache_bytes, 9u * 32 * 32 * bytes_per_node);
  t.reset();
  EXPECT_EQ(GDALGetCacheUsed64(), gdal_cache);  // the file's blocks went with the Terrain
}

TEST(Terrain, BandsFloatHoldsExactlyAreCachedAsFloatWithTheirValues) {
  // Float32 values that no shorter float rounds to, and the full range of the integer types.
  expectNodesExact(
      GDT_Float32, [](int i, int j) { return 1000.0 / 3.0 + i * 0.1 - j * 1e-3; }, 4);
  expectNodesExact(
      GDT_Int16, [](int i, int j) { return -32767 + 700 * i + 7 * j; }, 4);
  expectNodesExact(
      GDT_UInt16, [](int i, int j) { return 65535 - 727 * i - 5 * j; }, 4);
  expectNodesExact(
      GDT_Byte, [](int i, int j) { return (3 * i + j) % 256; }, 4);
}

TEST(Terrain, BandsFloatWouldRoundKeepTheirDoubles) {
  // 20.1 + ... and 2^24 + 1 are not floats: cached as float they would come back changed.
  expectNodesExact(
      GDT_Float64, [](int i, int j) { return 20.1 + i * 1e-7 + j * 1e-3; }, 8);
  expectNodesExact(
      GDT_Int32, [](int i, int j) { return 16777217 + 2 * i + 1000 * j; }, 8);
}

TEST(Terrain, FileTilesAreDecodedStraightIntoTheCache) {
  // 90 x 70 nodes in 32 x 32 tiles: the edge tiles hold 26 columns and 6 rows, padded.
  const auto value = [](int i, int j) { return 1000.0 / 3.0 + i * 0.1 - j * 1e-3; };
  expectNodesExact(GDT_Float32, value, 4, 32);
  expectNodesExact(GDT_Float64, value, 8, 32);
  // Tiles in a type the cache converts: read through RasterIO, the same values.
  expectNodesExact(
      GDT_Int16, [](int i, int j) { return -32767 + 700 * i + 7 * j; }, 4, 32);
}

TEST(Terrain, EvictedBlockBuffersAreReusedForTheNextBlock) {
  const auto path = (test::scratchDir("terrain-reuse") / "plane.tif").string();
  test::RasterSpec s = londonSpec();
  test::writeRaster(path, s, plane);
  TerrainOptions o;
  o.block_size = 16;
  o.cache_blocks = 2;
  const Terrain t(path, "EPSG:27700", o);
  // Along a row of nodes: 13 blocks of 16 columns, each read once into one of 2 buffers,
  // the last column's 8 nodes in a buffer that held 16 columns of another block before.
  for (int i = 0; i < s.cols; ++i) {
    const double e = s.x0 + (i + 0.5) * s.cell, n = s.y0 - 40.5 * s.cell;
    ASSERT_NEAR(t.height({e, n}).value_or(NAN), plane(e, n), 1e-9) << i;
  }
  EXPECT_EQ(t.stats().block_reads, 13u);
  EXPECT_EQ(t.stats().block_buffers, 2u);
  EXPECT_EQ(t.stats().cache_bytes, 2u * 16 * 16 * sizeof(double));
}

TEST(Terrain, ABlockLargerThanABufferChunkGetsOneOfItsOwn) {
  // 600 x 600 doubles (2.9 MB) exceed the 2 MiB chunks block buffers are carved from.
  const auto path = (test::scratchDir("terrain-big-block") / "plane.tif").string();
  const test::RasterSpec s = londonSpec();
  test::writeRaster(path, s, plane);
  TerrainOptions o;
  o.block_size = 600;
  const Terrain t(path, "EPSG:27700", o);
  for (int j = 0; j < s.rows; j += 7) {
    for (int i = 0; i < s.cols; i += 5) {
      const double e = s.x0 + (i + 0.5) * s.cell, n = s.y0 - (j + 0.5) * s.cell;
      ASSERT_NEAR(t.height({e, n}).value_or(NAN), plane(e, n), 1e-9) << i << ", " << j;
    }
  }
  EXPECT_EQ(t.stats().block_buffers, 1u);
  EXPECT_EQ(t.stats().cache_bytes, 600u * 600 * sizeof(double));
}

TEST(Terrain, RealRastersMatchGdalAtNodesAndInterpolateBetween) {
  for (const char* name :
       {"dem-samples/olinda_dem_utm25s.tif", "dem-samples/terra_elev_luxembourg.tif"}) {
    SCOPED_TRACE(name);
    const auto file = test::sharedData() / name;
    if (!std::filesystem::exists(file)) GTEST_SKIP() << "real data set absent: " << file;
    GDALAllRegister();
    GDALDataset* ds = GDALDataset::FromHandle(GDALOpen(file.c_str(), GA_ReadOnly));
    ASSERT_NE(ds, nullptr);
    double gt[6];
    ds->GetGeoTransform(gt);
    int has_nodata = 0;
    const double nodata = ds->GetRasterBand(1)->GetNoDataValue(&has_nodata);
    const Terrain t(file.string());
    std::size_t compared = 0;
    for (int j = 1; j + 2 < ds->GetRasterYSize(); j += 7) {
      for (int i = 1; i + 2 < ds->GetRasterXSize(); i += 5) {
        const double v = gdalValue(ds, i, j);
        const auto h = t.height(centre(gt, i, j));
        // Near NODATA the cell holding the node centre decides: skip the whole neighbourhood.
        bool near_hole = false;
        for (int dj = -1; dj <= 1; ++dj) {
          for (int di = -1; di <= 1; ++di)
            near_hole |= has_nodata && gdalValue(ds, i + di, j + dj) == nodata;
        }
        if (near_hole) {
          if (v == nodata) {
            EXPECT_FALSE(h);
          }
          continue;
        }
        ASSERT_TRUE(h);
        EXPECT_NEAR(*h, v, 1e-9 * (1 + std::fabs(v)));  // at the node: its value
        const double quad[] = {v, gdalValue(ds, i + 1, j), gdalValue(ds, i, j + 1),
                               gdalValue(ds, i + 1, j + 1)};
        const Vec2 mid = 0.5 * (centre(gt, i, j) + centre(gt, i + 1, j + 1));
        EXPECT_NEAR(*t.height(mid), 0.25 * (quad[0] + quad[1] + quad[2] + quad[3]), 1e-9);
        ++compared;
      }
    }
    EXPECT_GT(compared, 100u);
    GDALClose(ds);
  }
}

TEST(Terrain, BadInputNamesTheFile) {
  const auto dir = test::scratchDir("terrain-bad");
  const auto text = (dir / "not-a-raster.tif").string();
  std::ofstream(text) << "hello";
  for (const std::string& path : {text, (dir / "missing.tif").string()}) {
    try {
      Terrain t(path);
      FAIL() << "accepted " << path;
    } catch (const InputError& e) {
      EXPECT_EQ(e.source(), path);
    }
  }
  const auto plane_path = (dir / "plane.tif").string();
  test::writeRaster(plane_path, londonSpec(), plane);
  TerrainOptions o;
  o.band = 2;
  EXPECT_THROW(Terrain(plane_path, "", o), InputError);
  EXPECT_THROW(Terrain(plane_path, "EPSG:999999"), InputError);
}
