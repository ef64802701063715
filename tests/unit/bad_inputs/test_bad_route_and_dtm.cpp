// Route layers and DTMs that cannot serve a trip: a geographic CRS, a point among the lines,
// an empty layer, a DTM that misses the route, a file that is no raster.
#include <gtest/gtest.h>

#include <algorithm>

#include "bad_input_files.hpp"
#include "ommgps/geo/terrain.hpp"
#include "ommgps/io/route_source.hpp"
#include "ommgps/pipeline/trip_setup.hpp"

namespace ommgps::test {
namespace {

std::string routeError(const std::string& path) {
  return inputErrorOf([&] { io::readRouteLine(path, {}); });
}

TEST(BadRouteAndDtm, RouteLayersThatAreNoRoute) {
  const auto geographic = badInput("route_geographic.geojson");  // Copenhagen, 12.57 E: zone 33
  EXPECT_EQ(routeError(geographic),
            geographic +
                " layer 'copenhagen': is in a geographic CRS (degrees); the route needs "
                "a projected CRS in metres: use --crs EPSG:32633 (WGS 84 / UTM zone "
                "33N) or --crs utm");
  const auto point = badInput("route_with_point.geojson");
  EXPECT_EQ(routeError(point), "feature 1 of " + point + " layer 'route': is a Point, not a line");
  const auto empty = badInput("route_empty.geojson");
  EXPECT_EQ(routeError(empty), empty + " layer 'route': has no features");
  const auto text = badInput("empty.csv");
  EXPECT_EQ(routeError(text), text + ": cannot be read as a vector file");
}

TEST(BadRouteAndDtm, DtmThatDoesNotCoverTheRouteIsAWarning) {
  // A 3 x 3 grid 150 km from the route: every vertex lacks a height, so the trip runs in 2D
  // and says so.
  pipeline::TripSetupOptions options;
  options.route = badInput("route_ok.geojson");
  options.dtm = badInput("dtm_elsewhere.asc");
  const pipeline::TripSetup setup(options, {});
  EXPECT_EQ(setup.route().segmentsWithout3d(), 2u);
  const std::string warning = "warning: the DTM " + options.dtm +
                              " misses heights on 2 of 2 route segments; their 2D length is used";
  EXPECT_NE(std::find(setup.notes().begin(), setup.notes().end(), warning), setup.notes().end());
}

// The receiver's first fix against the setup: on the route but where the DTM (150 km
// away) has no height; 4.4 km off the route's end (529600, 181600): hypot(4400, 300) =
// 4410 m; in Berlin, outside EPSG:27700's area of use (the UK, as PROJ's database bounds it).
TEST(BadRouteAndDtm, FirstFixFarFromTheRouteOrDtmOrOutsideTheCrs) {
  pipeline::TripSetupOptions options;
  options.route = badInput("route_ok.geojson");
  options.dtm = badInput("dtm_elsewhere.asc");
  const pipeline::TripSetup setup(options, {});
  const auto warnings = [&](const Vec2& en) {
    return setup.firstFixWarnings(setup.frames().toEcef(en, 50.0), en, 1000.0);
  };
  const auto on_route = warnings({529000.0, 181300.0});
  ASSERT_EQ(on_route.size(), 1u);
  EXPECT_EQ(on_route[0].substr(0, on_route[0].find(" (lat")),
            "the DTM " + options.dtm + " has no height at the receiver's first fix");
  EXPECT_NE(on_route[0].find("; it covers no route vertex"), std::string::npos);
  const auto off = warnings({534000.0, 181300.0});
  ASSERT_EQ(off.size(), 2u);
  EXPECT_EQ(off[0].substr(0, off[0].find(" from ")),
            "the route " + setup.routeLine().description + " is 4410 m");
  EXPECT_NE(off[0].find("more than first_fix_max_route_distance_m 1000 m"), std::string::npos);
  const Vec3 berlin = geodeticToEcef({52.5 * kDegToRad, 13.4 * kDegToRad, 50.0});
  const auto far = setup.firstFixWarnings(berlin, setup.frames().fromEcef(berlin).en, 1000.0);
  ASSERT_EQ(far.size(), 3u);
  EXPECT_EQ(far[2],
            "the receiver's first fix (lat, lon 52.50000, 13.40000) lies outside the area of use "
            "of the route CRS " +
                setup.routeLine().crs_name + " (lon -9.00 to 2.01, lat 49.75 to 61.01)");
}

TEST(BadRouteAndDtm, RasterThatIsNotARaster) {
  const auto f = badInput("dtm_not_a_raster.tif");
  EXPECT_EQ(inputErrorOf([&] { geo::Terrain terrain(f, "EPSG:27700"); }),
            f + ": cannot be read as a raster (no GDAL raster driver)");
  pipeline::TripSetupOptions options;
  options.route = badInput("route_ok.geojson");
  options.dtm = f;
  EXPECT_EQ(inputErrorOf([&] { pipeline::TripSetup setup(options, {}); }),
            f + ": cannot be read as a raster (no GDAL raster driver)");
  const std::string missing = f + ".missing";
  EXPECT_EQ(inputErrorOf([&] { geo::Terrain terrain(missing, "EPSG:27700"); }),
            missing + ": no such file");
}

}  // namespace
}  // namespace ommgps::test
