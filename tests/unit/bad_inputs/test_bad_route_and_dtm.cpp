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

TEST(BadRouteAndDtm, RasterThatIsNotARaster) {
  const auto f = badInput("dtm_not_a_raster.tif");
  EXPECT_EQ(inputErrorOf([&] { geo::Terrain terrain(f, "EPSG:27700"); }),
            f + ": cannot be read as a raster (no GDAL raster driver)");
  pipeline::TripSetupOptions options;
  options.route = badInput("route_ok.geojson");
  options.dtm = f;
  EXPECT_EQ(inputErrorOf([&] { pipeline::TripSetup setup(options, {}); }),
            f + ": cannot be read as a raster (no GDAL raster driver)");
}

}  // namespace
}  // namespace ommgps::test
