// The urban canyon from its own geometry: which satellites a wall blocks, and the extra
// path of a reflection, recomputed here from an explicit mirror construction.
#include <gtest/gtest.h>

#include <cmath>

#include "ommgps/core/geodesy.hpp"
#include "ommgps/geo/route.hpp"
#include "ommgps/simulation/urban_canyon.hpp"

namespace ommgps::sim {
namespace {

// Street running north; antenna 5 m left (west) of the centre-line, 4 m up.
const AntennaPose kPose{0.0, 5.0, 4.0, 0.0};

// A west wall 10 m from the centre-line (5 m from the antenna), 20 m high, s in [-100, 100].
UrbanCanyon westWall(std::vector<Block> east = {}) {
  return UrbanCanyon({{-100.0, 100.0, 20.0, 10.0}}, std::move(east));
}

// Elevation of the wall top seen at `off` (rad) from the wall's normal, by plain trigonometry.
double wallTop(double off) {
  return std::atan2(20.0 - 4.0, 5.0 / std::cos(off));
}

TEST(UrbanCanyon, WallBlocksExactlyTheSatellitesBelowItsTop) {
  const UrbanCanyon canyon = westWall();
  for (const double off_deg : {0.0, 30.0, -45.0, 60.0}) {
    const double off = off_deg * kDegToRad;
    const double az = 1.5 * kPi + off;  // west, turned by off
    const double top = wallTop(off);
    EXPECT_EQ(canyon.trace(kPose, az, top - 1e-4).kind, PathKind::Blocked) << off_deg;
    EXPECT_EQ(canyon.trace(kPose, az, top + 1e-4).kind, PathKind::LineOfSight) << off_deg;
  }
  // Satellites on the open (east) side are never blocked.
  EXPECT_EQ(canyon.trace(kPose, 0.5 * kPi, 5.0 * kDegToRad).kind, PathKind::LineOfSight);
  // Rays that pass the end of the block (s > 100) go through the gap.
  const double off = 80.0 * kDegToRad;  // hits the facade plane at s = 5 tan 80 = 28 m
  const AntennaPose near_end{90.0, 5.0, 4.0, 0.0};
  EXPECT_EQ(canyon.trace(near_end, 1.5 * kPi + off, 0.05).kind, PathKind::LineOfSight);
  EXPECT_EQ(canyon.trace(kPose, 1.5 * kPi + off, 0.05).kind, PathKind::Blocked);
}

TEST(UrbanCanyon, ReflectionExtraPathMatchesTheMirrorGeometry) {
  // East wall 12 m from the centre-line (17 m from the antenna), 30 m high.
  const UrbanCanyon canyon = westWall({{-100.0, 100.0, 30.0, 12.0}});
  const double az = 1.5 * kPi + 20.0 * kDegToRad, el = 40.0 * kDegToRad;
  const SignalPath path = canyon.trace(kPose, az, el);
  ASSERT_EQ(path.kind, PathKind::Reflected);

  // Explicit construction in (east, north, up): the wave arrives along -u; it reflected at R
  // on the east facade, where the mirrored direction from the antenna meets it.
  const Vec3 u{std::cos(el) * std::sin(az), std::cos(el) * std::cos(az), std::sin(el)};
  const Vec3 mirrored{-u.x(), u.y(), u.z()};
  const Vec3 antenna{-5.0, 0.0, 4.0};
  const double t = (12.0 - antenna.x()) / mirrored.x();
  const Vec3 r = antenna + t * mirrored;
  ASSERT_LT(r.z(), 30.0);  // the reflection point is on the building
  // Plane wave: range to X is D - X.u, so reflected - direct = |A - R| + (A - R).u.
  const double expected = (antenna - r).norm() + (antenna - r).dot(u);
  EXPECT_NEAR(path.extra_path_m, expected, 1e-9);
  EXPECT_NEAR(path.extra_path_m, 2.0 * 17.0 * std::cos(el) * std::cos(20.0 * kDegToRad), 1e-9);
}

TEST(UrbanCanyon, NoReflectionWhereTheMirrorPointIsAboveTheOppositeRoof) {
  // East wall only 6 m high: the mirrored ray at 40 deg meets its plane 14 m above the antenna.
  const UrbanCanyon canyon = westWall({{-100.0, 100.0, 6.0, 12.0}});
  EXPECT_EQ(canyon.trace(kPose, 1.5 * kPi, 40.0 * kDegToRad).kind, PathKind::Blocked);
}

TEST(UrbanCanyon, ReflectedLegMustClearTheNearWall) {
  // A west wall so high that even the mirror image's ray (34 m further out) is below it.
  const UrbanCanyon canyon({{-500.0, 500.0, 200.0, 10.0}}, {{-500.0, 500.0, 200.0, 12.0}});
  EXPECT_EQ(canyon.trace(kPose, 1.5 * kPi, 60.0 * kDegToRad).kind, PathKind::Blocked);
}

// An L-shaped route: 200 m north, then 200 m east. Both streets have 20 m walls at 10 m
// from the centre-line on both sides, junction gaps of 14 m at the corner (s = 200).
UrbanCanyon lStreets(bool reflections) {
  const std::vector<Block> side{{-150.0, 193.0, 20.0, 10.0}, {207.0, 550.0, 20.0, 10.0}};
  return UrbanCanyon(side, side, reflections,
                     {{0.0, 200.0, 20.0, 10.0}, {200.0, 400.0, 20.0, 10.0}});
}

// The antenna on the route centre-line at (east, north), 4 m up, posed as the trip simulator
// poses it: chainage, cross-track and bearing of the centre-line snap.
AntennaPose onRoute(const geo::Route& route, const Vec2& en) {
  const geo::Snap snap = route.snap(en);
  return {snap.at.s2, snap.cross_track, 4.0, snap.bearing};
}

TEST(UrbanCanyon, TurningRouteChangesWhichSatellitesAreSeen) {
  const geo::Route route(geo::Polyline{{0.0, 0.0}, {0.0, 200.0}, {200.0, 200.0}});
  const AntennaPose north_street = onRoute(route, {0.0, 100.0});
  const AntennaPose east_street = onRoute(route, {100.0, 200.0});
  ASSERT_NEAR(north_street.street_azimuth, 0.0, 1e-12);
  ASSERT_NEAR(east_street.street_azimuth, 0.5 * kPi, 1e-12);
  ASSERT_NEAR(east_street.chainage_m, 300.0, 1e-9);
  const double el = 30.0 * kDegToRad;  // below the walls' 58 deg (atan(16 / 10)) seen across
  for (const bool reflections : {false, true}) {
    const UrbanCanyon canyon = lStreets(reflections);
    // Due north: along the north-south street, across the east-west one.
    EXPECT_EQ(canyon.trace(north_street, 0.0, el).kind, PathKind::LineOfSight);
    const SignalPath across = canyon.trace(east_street, 0.0, el);
    // Due east: the other way round.
    EXPECT_EQ(canyon.trace(east_street, 0.5 * kPi, el).kind, PathKind::LineOfSight);
    EXPECT_NE(canyon.trace(north_street, 0.5 * kPi, el).kind, PathKind::LineOfSight);
    if (!reflections) {
      EXPECT_EQ(across.kind, PathKind::Blocked);
      continue;
    }
    // Off the south facade (10 m beyond the centre-line, the antenna on it): 2 d cos(el).
    ASSERT_EQ(across.kind, PathKind::Reflected);
    EXPECT_NEAR(across.extra_path_m, 2.0 * 10.0 * std::cos(el), 1e-9);
  }
}

TEST(UrbanCanyon, StreetEndsInTheFacadeOfTheStreetItTurnsInto) {
  const UrbanCanyon canyon = lStreets(true);
  const geo::Route route(geo::Polyline{{0.0, 0.0}, {0.0, 200.0}, {200.0, 200.0}});
  // 20 m before the corner, looking north: the east-west street's north facade stands at
  // 30 m, 20 m high; the ray clears it above atan(16 / 30) = 28.07 deg.
  const AntennaPose near_corner = onRoute(route, {0.0, 180.0});
  const double top = std::atan2(16.0, 30.0);
  EXPECT_EQ(canyon.trace(near_corner, 0.0, top - 1e-4).kind, PathKind::Blocked);
  EXPECT_EQ(canyon.trace(near_corner, 0.0, top + 1e-4).kind, PathKind::LineOfSight);
  // Looking back south along the first street: no street behind it, nothing closes the view.
  EXPECT_EQ(canyon.trace(near_corner, kPi, 5.0 * kDegToRad).kind, PathKind::LineOfSight);
  // 20 m into the east-west street, looking back west: the north-south street's west facade
  // at 20 + 10 = 30 m.
  const AntennaPose past_corner = onRoute(route, {20.0, 200.0});
  EXPECT_EQ(canyon.trace(past_corner, 1.5 * kPi, top - 1e-4).kind, PathKind::Blocked);
  EXPECT_EQ(canyon.trace(past_corner, 1.5 * kPi, top + 1e-4).kind, PathKind::LineOfSight);
}

TEST(UrbanCanyon, GeneratedStreetsEachHaveTheirOwnHeightAndWidth) {
  CanyonOptions o;
  Rng rng(11);
  const std::vector<double> turns{400.0, 900.0};
  const UrbanCanyon canyon = UrbanCanyon::generate(o, 1500.0, turns, {}, rng);
  const auto& streets = canyon.streets();
  ASSERT_EQ(streets.size(), 3u);
  EXPECT_EQ(streets[0].start_m, 0.0);
  EXPECT_EQ(streets[1].start_m, 400.0);
  EXPECT_EQ(streets[2].end_m, 1500.0);
  EXPECT_NE(streets[0].height_m, streets[1].height_m);
  // Each street's blocks scatter around its own mean: the block mean of a street is within
  // 3 standard errors of the street's height.
  for (const Street& street : streets) {
    double sum = 0.0;
    int n = 0;
    for (const auto* side : {&canyon.left(), &canyon.right()}) {
      for (const Block& b : *side) {
        if (b.start_m >= street.start_m && b.start_m < street.end_m) sum += b.height_m, ++n;
      }
    }
    ASSERT_GE(n, 4);
    EXPECT_NEAR(sum / n, street.height_m, 3.0 * o.wall_height_sd_m / std::sqrt(n) + 1e-9);
  }
}

TEST(UrbanCanyon, GeneratedBlocksLeaveGapsAtJunctions) {
  CanyonOptions o;
  Rng rng(7);
  const std::vector<double> junctions{300.0, 750.0};
  const UrbanCanyon canyon = UrbanCanyon::generate(o, 1000.0, {}, junctions, rng);
  for (const auto* side : {&canyon.left(), &canyon.right()}) {
    ASSERT_GT(side->size(), 5u);
    for (const Block& b : *side) {
      EXPECT_GE(b.height_m, o.wall_height_min_m);
      EXPECT_GE(b.setback_m, o.setback_min_m);
      for (const double j : junctions) {
        EXPECT_FALSE(b.start_m < j + 0.5 * o.junction_gap_m - 1e-9 &&
                     b.end_m > j - 0.5 * o.junction_gap_m + 1e-9)
            << "block " << b.start_m << ".." << b.end_m << " spans junction " << j;
      }
    }
    for (size_t i = 1; i < side->size(); ++i) EXPECT_GE((*side)[i].start_m, (*side)[i - 1].end_m);
  }
}

}  // namespace
}  // namespace ommgps::sim
