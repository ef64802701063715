// GTFS shapes: the real WMATA feed, and small feeds (folder and zip) made here.
#include <gtest/gtest.h>

#include <cpl_vsi.h>

#include <cmath>
#include <fstream>

#include "ommgps/core/input_error.hpp"
#include "ommgps/io/gtfs_shapes.hpp"
#include "ommgps/io/route_source.hpp"
#include "test_support.hpp"

using namespace ommgps;
using namespace ommgps::io;

namespace {
// Great-circle length on a sphere of the mean Earth radius: an independent yardstick.
double haversineLength(const geo::Polyline& lonlat) {
  double total = 0.0;
  for (std::size_t k = 1; k < lonlat.size(); ++k) {
    const double p1 = lonlat[k - 1].y() * kDegToRad, p2 = lonlat[k].y() * kDegToRad;
    const double dl = (lonlat[k].x() - lonlat[k - 1].x()) * kDegToRad;
    const double a = std::pow(std::sin((p2 - p1) / 2), 2) +
                     std::cos(p1) * std::cos(p2) * std::pow(std::sin(dl / 2), 2);
    total += 2 * 6371008.8 * std::asin(std::sqrt(a));
  }
  return total;
}

const char* kShapes =
    "shape_id,shape_pt_lat,shape_pt_lon,shape_pt_sequence\n"
    "s1,51.5000,-0.1300,3\n"
    "s2,51.0000,-0.1000,1\n"
    "s1,51.5010,-0.1300,1\n"
    "s1,51.5010,-0.1290,2\n";

std::string refusal(const std::string& feed, const std::string& id) {
  try {
    readGtfsShape(feed, id);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(GtfsShapes, RealWmataShapeInSequenceOrder) {
  OMMGPS_REQUIRE_SHARED("wmata-bus-avl-gtfs/gtfs/shapes.txt");
  const auto feed = (test::sharedData() / "wmata-bus-avl-gtfs/gtfs").string();
  const GtfsShape s = readGtfsShape(feed, "C53:03");
  ASSERT_EQ(s.lonlat.size(), 1272u);                  // rows of C53:03 in shapes.txt
  EXPECT_NEAR(s.lonlat.front().y(), 38.84528, 1e-9);  // sequence 10001, the first row
  EXPECT_NEAR(s.lonlat.front().x(), -76.987617, 1e-9);

  RouteSourceOptions o;
  o.shape_id = "C53:03";
  const RouteLine r = readRouteLine(feed, o);
  EXPECT_EQ(r.crs_name, "WGS 84 / UTM zone 18N");
  ASSERT_FALSE(r.notes.empty());
  EXPECT_NE(r.notes.front().find("EPSG:32618"), std::string::npos) << r.notes.front();
  // UTM grid length vs great-circle length: equal to the zone's scale (|k - 1| < 1e-3) and the
  // sphere's approximation (< 0.3 %).
  const double grid = geo::length2d(r.vertices), sphere = haversineLength(s.lonlat);
  EXPECT_GT(grid, 4000.0);
  EXPECT_NEAR(grid / sphere, 1.0, 4e-3);
}

TEST(GtfsShapes, FolderAndZipGiveTheSameOrderedShape) {
  const auto dir = test::scratchDir("gtfs-small");
  std::ofstream(dir / "shapes.txt") << kShapes;
  const std::string zip = (dir / "feed.zip").string();
  VSILFILE* f = VSIFOpenL(("/vsizip/" + zip + "/shapes.txt").c_str(), "wb");
  ASSERT_NE(f, nullptr);
  VSIFWriteL(kShapes, 1, std::strlen(kShapes), f);
  VSIFCloseL(f);
  for (const std::string& feed : {dir.string(), zip}) {
    const GtfsShape s = readGtfsShape(feed, "s1");
    const geo::Polyline expected{{-0.1300, 51.5010}, {-0.1290, 51.5010}, {-0.1300, 51.5000}};
    EXPECT_EQ(s.lonlat, expected) << feed;
  }
  EXPECT_EQ(gtfsShapesPath(zip), "/vsizip/" + zip + "/shapes.txt");
}

// A feed given as a route without a shape_id: its only shape, else a refusal listing them.
TEST(GtfsShapes, AnUnnamedShapeIsTheFeedsOnlyOne) {
  const auto dir = test::scratchDir("gtfs-unnamed");
  std::ofstream(dir / "shapes.txt") << kShapes;
  std::string msg;
  try {
    readRouteLine(dir.string(), {});
  } catch (const InputError& e) {
    msg = e.what();
  }
  EXPECT_NE(msg.find("shapes.txt: holds 2 shapes: name the route's shape_id (it has s1, s2)"),
            std::string::npos)
      << msg;
  const std::string one =
      "shape_id,shape_pt_lat,shape_pt_lon,shape_pt_sequence\n"
      "s1,51.5010,-0.1300,1\ns1,51.5010,-0.1290,2\n";
  std::ofstream(dir / "shapes.txt") << one;
  const auto zip = dir / "feed.zip";
  VSILFILE* f = VSIFOpenL(("/vsizip/" + zip.string() + "/shapes.txt").c_str(), "wb");
  ASSERT_NE(f, nullptr);
  VSIFWriteL(one.data(), 1, one.size(), f);
  VSIFCloseL(f);
  for (const auto& feed : {dir, dir / "shapes.txt", zip}) {
    const RouteLine r = readRouteLine(feed.string(), {});
    EXPECT_NE(r.description.find("GTFS shape 's1'"), std::string::npos) << r.description;
    EXPECT_EQ(r.crs_name, "WGS 84 / UTM zone 30N");
    // 0.001 deg of the parallel at 51.501 N on the ellipsoid, 69.439 m, times the UTM scale
    // 2.87 deg from zone 30's central meridian, 1.000086.
    EXPECT_NEAR(geo::length2d(r.vertices), 69.445, 0.01);
  }
}

TEST(GtfsShapes, BadFeedsAreNamedWithTheLine) {
  const auto dir = test::scratchDir("gtfs-bad");
  std::ofstream(dir / "shapes.txt") << kShapes << "s1,51.5020,-0.1310,2\n"
                                    << "s3,north,-0.1,1\n";
  std::string msg = refusal(dir.string(), "s1");
  EXPECT_NE(msg.find("shapes.txt:6: shape_pt_sequence repeats that of line 5"), std::string::npos)
      << msg;
  msg = refusal(dir.string(), "s3");
  EXPECT_NE(msg.find("shapes.txt:7: shape_pt_lat 'north' is not a number"), std::string::npos)
      << msg;
  msg = refusal(dir.string(), "s9");
  EXPECT_NE(msg.find("has no shape_id 's9' (it has s1, s2"), std::string::npos) << msg;
  msg = refusal(dir.string(), "s2");
  EXPECT_NE(msg.find("only one point"), std::string::npos) << msg;
  std::ofstream(dir / "shapes.txt") << "shape_id,lat,lon\ns1,1,2\n";
  msg = refusal(dir.string(), "s1");
  EXPECT_NE(msg.find("has no column 'shape_pt_lat'"), std::string::npos) << msg;
  msg = refusal((dir / "nothing").string(), "s1");
  EXPECT_NE(msg.find("is not a GTFS feed"), std::string::npos) << msg;
}
