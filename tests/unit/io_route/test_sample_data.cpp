// The bundled sample route and DTM keep their contract: a 4-6 km route in EPSG:27700 whose DTM
// covers it with a margin of at least 1.5 km, heights 14-45 m, slopes of a few per cent.
#include <gtest/gtest.h>

#include <cmath>

#include "ommgps/geo/route.hpp"
#include "ommgps/geo/terrain.hpp"
#include "ommgps/io/route_source.hpp"
#include "test_support.hpp"

using namespace ommgps;

TEST(SampleData, RouteAndDtmFitTogether) {
  const auto root = test::sourceDir() / "data";
  const io::RouteLine line = io::readRouteLine((root / "sample-route.geojson").string(), {});
  EXPECT_EQ(line.crs_name, "OSGB36 / British National Grid");
  const geo::Terrain dtm((root / "sample-dtm.tif").string(), "EPSG:27700");
  const geo::Route route = geo::Route::withTerrain(line.vertices, dtm);
  EXPECT_GT(route.length2d(), 4000.0);
  EXPECT_LT(route.length2d(), 6000.0);
  EXPECT_EQ(route.segmentsWithout3d(), 0u);
  double max_grade = 0.0;
  for (double s = 0.0; s < route.length2d(); s += 10.0) {
    const Vec2 p = route.atChainage2d(s).point;
    for (const Vec2& d : {Vec2(1500, 0), Vec2(-1500, 0), Vec2(0, 1500), Vec2(0, -1500)}) {
      ASSERT_TRUE(dtm.height(p + d)) << "no DTM 1.5 km from chainage " << s;
    }
    const double h = *dtm.height(p);
    EXPECT_GT(h, 14.0);
    EXPECT_LT(h, 45.0);
    const Vec2 ahead = route.atChainage2d(s + 10.0).point;
    if ((ahead - p).norm() > 9.0) {
      max_grade = std::max(max_grade, std::fabs(*dtm.height(ahead) - h) / (ahead - p).norm());
    }
  }
  EXPECT_GT(max_grade, 0.01);  // a few per cent, not flat
  EXPECT_LT(max_grade, 0.05);
}
