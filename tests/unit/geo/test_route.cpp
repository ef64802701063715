// Route: chainage, snapping, positions and the Algorithm 1 walk on routes with analytic truth
// (straight, L-shaped, circular, doubling back), and the spatial index against brute force.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <random>

#include "ommgps/geo/route.hpp"
#include "ommgps/geo/terrain.hpp"
#include "raster_fixture.hpp"
#include "test_support.hpp"

using namespace ommgps;
using namespace ommgps::geo;

namespace {
Polyline circle(double r, int n) {  // counter-clockwise, closed
  Polyline c;
  for (int k = 0; k <= n; ++k)
    c.emplace_back(r * std::cos(2 * kPi * k / n), r * std::sin(2 * kPi * k / n));
  return c;
}

double bruteForceDistance(const Polyline& v, const Vec2& p, double s_lo, double s_hi) {
  double best = INFINITY, s = 0.0;
  for (std::size_t k = 0; k + 1 < v.size(); ++k) {
    const Vec2 d = v[k + 1] - v[k];
    const double l = d.norm();
    if (l > 0.0 && s + l >= s_lo && s <= s_hi) {
      const double u = std::clamp((p - v[k]).dot(d) / (l * l), std::max(0.0, (s_lo - s) / l),
                                  std::min(1.0, (s_hi - s) / l));
      best = std::min(best, (p - v[k] - u * d).norm());
    }
    s += l;
  }
  return best;
}
}  // namespace

TEST(Route, StraightRouteSnapsWithSignedCrossTrack) {
  const Route r({{0, 0}, {1000, 0}});
  EXPECT_DOUBLE_EQ(r.length2d(), 1000.0);
  EXPECT_DOUBLE_EQ(r.length3d(), 1000.0);  // no heights: 3D = 2D
  EXPECT_EQ(r.segmentsWithout3d(), 1u);
  const Snap left = r.snap({300, 4});
  EXPECT_NEAR(left.at.s2, 300.0, 1e-12);
  EXPECT_NEAR(left.distance, 4.0, 1e-12);
  EXPECT_NEAR(left.cross_track, 4.0, 1e-12);
  EXPECT_NEAR(left.bearing, kPi / 2, 1e-12);  // eastwards: 90 degrees from grid north
  EXPECT_NEAR((left.normal - Vec2(0, 1)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(r.snap({300, -4}).cross_track, -4.0, 1e-12);
  const Snap beyond = r.snap({1100, 3});
  EXPECT_EQ(beyond.at.u, 1.0);
  EXPECT_NEAR(beyond.distance, std::hypot(100.0, 3.0), 1e-9);
  EXPECT_NEAR(beyond.cross_track, 3.0, 1e-12);  // route end: the left normal
  EXPECT_NEAR(r.atChainage2d(250).point.x(), 250.0, 1e-12);
  EXPECT_EQ(r.atChainage2d(-5).point, Vec2(0, 0));
  EXPECT_EQ(r.atChainage2d(1e6).point, Vec2(1000, 0));
  EXPECT_NEAR(Route({{0, 0}, {-3, -4}}).snap({0, 1}).bearing, std::atan2(-3.0, -4.0), 1e-12);
}

TEST(Route, LShapedCornerNormals) {
  const Route r({{0, 0}, {100, 0}, {100, 100}});  // east, then a left turn north
  // Outer wedge of the corner: the normal is the distance gradient, right of travel here.
  const Snap outer = r.snap({103, -4});
  EXPECT_NEAR((outer.at.point - Vec2(100, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(outer.distance, 5.0, 1e-12);
  EXPECT_NEAR((outer.normal - Vec2(-0.6, 0.8)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(outer.cross_track, -5.0, 1e-12);
  EXPECT_NEAR(outer.at.s2, 100.0, 1e-12);
  // Inside the corner two feet are equally near: the lower chainage, or the one nearer s_pred.
  const Snap inner = r.snap({95, 5});
  EXPECT_NEAR(inner.at.s2, 95.0, 1e-12);
  EXPECT_NEAR(inner.cross_track, 5.0, 1e-12);
  const Snap inner_pred = r.snap({95, 5}, {}, 110.0);
  EXPECT_NEAR(inner_pred.at.s2, 105.0, 1e-12);
  EXPECT_NEAR(inner_pred.bearing, 0.0, 1e-12);
  EXPECT_NEAR(inner_pred.cross_track, 5.0, 1e-12);
  // On the vertex itself: the bisector of the two left normals.
  const Snap on = r.snap({100, 0});
  EXPECT_NEAR((on.normal - Vec2(-1, 1).normalized()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(on.cross_track, 0.0, 1e-12);
}

TEST(Route, CircleLengthAndSides) {
  const int n = 360;
  const double radius = 100.0;
  const Route r(circle(radius, n));
  EXPECT_NEAR(r.length2d(), 2 * n * radius * std::sin(kPi / n), 1e-9);
  // Towards a segment's midpoint (angle (k + 1/2) 2 pi / n) the distance is exact.
  const double apothem = radius * std::cos(kPi / n);
  for (int k : {0, 17, 90, 200, 359}) {
    const double a = (k + 0.5) * 2 * kPi / n;
    const Vec2 dir(std::cos(a), std::sin(a));
    const Snap in = r.snap(50.0 * dir);
    EXPECT_NEAR(in.cross_track, apothem - 50.0, 1e-9);  // centre side = left of travel
    EXPECT_NEAR(in.at.s2, (k + 0.5) * r.length2d() / n, 1e-9);
    EXPECT_NEAR(r.snap(150.0 * dir).cross_track, apothem - 150.0, 1e-9);
  }
}

TEST(Route, DoublingBackSnapsToTheLegOfTheWindow) {
  // East 500 m and back on the same line: every point has two equally near feet.
  const Route same({{0, 0}, {500, 0}, {0, 0}});
  EXPECT_NEAR(same.snap({100, 2}).at.s2, 100.0, 1e-9);
  EXPECT_NEAR(same.snap({100, 2}).cross_track, 2.0, 1e-9);
  const Snap back = same.snap({100, 2}, {850, 1000});
  EXPECT_NEAR(back.at.s2, 900.0, 1e-9);
  EXPECT_NEAR(back.cross_track, -2.0, 1e-9);  // westbound: +y is on the right
  EXPECT_NEAR(same.snap({100, 2}, {}, 880.0).at.s2, 900.0, 1e-9);
  // Out and back on the two sides of a street 10 m apart: the window beats proximity.
  const Route two_way({{0, 0}, {500, 0}, {500, 10}, {0, 10}});
  EXPECT_NEAR(two_way.snap({100, 4}).at.s2, 100.0, 1e-9);
  const RouteParameters params;
  const Snap windowed = two_way.snap({100, 4}, params.windowAround(900.0));
  EXPECT_NEAR(windowed.at.s2, 910.0, 1e-9);
  EXPECT_NEAR(windowed.distance, 6.0, 1e-9);
  // A window past the end shrinks to the end.
  EXPECT_NEAR(two_way.snap({100, 4}, {2000, 3000}).at.s2, two_way.length2d(), 1e-9);
}

// Out along y = 0 and back along y = 10 (chainage 510 + 400 at x = 100): a point at y = 6
// is nearest the way back, 4 m off it, and 6 m off the way out.
TEST(Route, TheHeadingChoosesBetweenTheTwoPassesOfAStreet) {
  const Route two_way({{0, 0}, {500, 0}, {500, 10}, {0, 10}});
  const Vec2 p(100, 6);
  EXPECT_NEAR(two_way.snapHeading(p, {1, 0.1}, 10.0).at.s2, 100.0, 1e-9);
  EXPECT_NEAR(two_way.snapHeading(p, {1, 0.1}, 10.0).distance, 6.0, 1e-9);
  EXPECT_NEAR(two_way.snapHeading(p, {-3, 0}, 10.0).at.s2, 910.0, 1e-9);
  EXPECT_NEAR(two_way.snapHeading(p, {0, 0}, 10.0).at.s2, 910.0, 1e-9);  // nearest
  // Beyond street_m of the nearest pass the other is not a pass here.
  EXPECT_NEAR(two_way.snapHeading(p, {1, 0}, 1.0).at.s2, 910.0, 1e-9);
  // At the turn all three segments are within reach: one pass, whose nearest point stands
  // even against a heading that follows the way out.
  EXPECT_NEAR(two_way.snapHeading({497, 5}, {1, 0}, 10.0).at.s2, 505.0, 1e-9);
}

TEST(Route, SpatialIndexFindsTheSameNearestAsBruteForce) {
  std::mt19937 rng(42);
  std::normal_distribution<double> step(0.0, 1.0);
  Polyline v{{0, 0}};
  Vec2 heading(1, 0);
  for (int k = 0; k < 5000; ++k) {  // a wandering 5000-segment route with long and short steps
    heading = Eigen::Rotation2Dd(0.4 * step(rng)) * heading;
    v.push_back(v.back() + heading * (k % 50 == 0 ? 300.0 : 5.0 + 4.0 * std::fabs(step(rng))));
  }
  const Route r(v);
  std::uniform_real_distribution<double> x(-3000, 12000), y(-6000, 6000);
  for (int q = 0; q < 2000; ++q) {
    const Vec2 p(x(rng), y(rng));
    EXPECT_NEAR(r.snap(p).distance, bruteForceDistance(v, p, 0, INFINITY), 1e-9) << p.transpose();
    const double s = std::uniform_real_distribution<double>(0, r.length2d())(rng);
    const ChainageWindow w{s - 500, s + 3000};  // wide: searched through the index too
    EXPECT_NEAR(r.snap(p, w).distance, bruteForceDistance(v, p, w.s_min, w.s_max), 1e-9);
  }
}

TEST(Route, ThreeDimensionalChainageOnATiltedPlane) {
  // A 3 % grade eastwards: every 3D length is the 2D one times sqrt(1 + 0.03^2).
  const auto path = (test::scratchDir("route-plane") / "plane.tif").string();
  test::RasterSpec s;
  s.x0 = -100;
  s.y0 = 100;
  s.cols = 150;
  s.rows = 20;
  test::writeRaster(path, s, [](double x, double) { return 20.0 + 0.03 * x; });
  const Terrain t(path);
  const Route r = Route::withTerrain({{0, 0}, {400, 0}, {400, 0}, {1200, 0}}, t);
  const double k = std::sqrt(1.0 + 0.03 * 0.03);
  EXPECT_NEAR(r.length3d(), 1200.0 * k, 1e-9);
  EXPECT_EQ(r.segmentsWithout3d(), 0u);
  EXPECT_NEAR(r.snap({1000, 3}).at.s3, 1000.0 * k, 1e-9);
  const RoutePosition p = r.atChainage3d(600.0 * k);
  EXPECT_NEAR(p.point.x(), 600.0, 1e-9);
  EXPECT_NEAR(*r.heightAt(p), 38.0, 1e-9);
  // Off the DTM (it ends at x = 1395) the last vertex has no height: 2D for that segment.
  const Route off = Route::withTerrain({{0, 0}, {1200, 0}, {1500, 0}}, t);
  EXPECT_EQ(off.segmentsWithout3d(), 1u);
  EXPECT_NEAR(off.length3d(), 1200.0 * k + 300.0, 1e-9);
  EXPECT_FALSE(off.heightAt(off.atChainage2d(1300)));
}

TEST(Route, WalkIsAlgorithmOneOnAUnitSquareWithRepeatedVertices) {
  const Route r({{0, 0}, {1, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 1}, {0, 0}});
  const RoutePosition start = r.atChainage2d(0.5);
  const auto to = [&](double d) { return r.walk(start, d); };
  EXPECT_LT((to(1.0).at.point - Vec2(1, 0.5)).norm(), 1e-12);
  EXPECT_LT((to(2.0).at.point - Vec2(0.5, 1)).norm(), 1e-12);
  EXPECT_LT((to(3.0).at.point - Vec2(0, 0.5)).norm(), 1e-12);
  EXPECT_FALSE(to(3.5).end_of_route);
  EXPECT_LT((to(3.5).at.point - Vec2(0, 0)).norm(), 1e-12);
  EXPECT_TRUE(to(3.6).end_of_route);
  EXPECT_EQ(to(3.6).at.point, Vec2(0, 0));
  EXPECT_EQ(to(0.0).at.point, start.point);
  EXPECT_LT((to(-0.25).at.point - Vec2(0.25, 0)).norm(), 1e-12);
  EXPECT_TRUE(to(-0.75).end_of_route);
  // Landing exactly on a vertex, then walking on from there.
  const Walk corner = to(0.5);
  EXPECT_LT((corner.at.point - Vec2(1, 0)).norm(), 1e-12);
  EXPECT_LT((r.walk(corner.at, 0.5).at.point - Vec2(1, 0.5)).norm(), 1e-12);
  EXPECT_NEAR(r.walk(corner.at, 0.5).at.s2, 1.5, 1e-12);
}

TEST(Route, WalkLandsAtTheThreeDimensionalChainagePlusTheDistance) {
  std::vector<std::optional<double>> h{20.0, 25.0, std::nullopt, 22.0, 30.0};
  const Route r({{0, 0}, {200, 0}, {200, 150}, {50, 300}, {50, 500}}, h);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> s(0, r.length3d()), d(-300, 300);
  for (int k = 0; k < 500; ++k) {
    const RoutePosition from = r.atChainage3d(s(rng));
    const double dist = d(rng);
    const Walk w = r.walk(from, dist);
    const double target = from.s3 + dist;
    EXPECT_EQ(w.end_of_route, target < -1e-9 || target > r.length3d() + 1e-9);
    if (!w.end_of_route) {
      EXPECT_NEAR(w.at.s3, target, 1e-9);
      EXPECT_LT((w.at.point - r.atChainage3d(target).point).norm(), 1e-9);
    }
  }
}

TEST(Route, RefusesDegenerateInput) {
  EXPECT_THROW(Route({{0, 0}}), std::invalid_argument);
  EXPECT_THROW(Route({{1, 1}, {1, 1}}), std::invalid_argument);
  EXPECT_THROW(Route({{0, 0}, {1, 1}}, {1.0}), std::invalid_argument);
  EXPECT_THROW(Route({{0, 0}, {NAN, 1}}), std::invalid_argument);
}
