// The urban canyon from its own geometry: which satellites a wall blocks, and the extra
// path of a reflection, recomputed here from an explicit mirror construction.
#include <gtest/gtest.h>

#include <cmath>

#include "ommgps/core/geodesy.hpp"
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

TEST(UrbanCanyon, GeneratedBlocksLeaveGapsAtJunctions) {
  CanyonOptions o;
  Rng rng(7);
  const std::vector<double> junctions{300.0, 750.0};
  const UrbanCanyon canyon = UrbanCanyon::generate(o, 1000.0, junctions, rng);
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
