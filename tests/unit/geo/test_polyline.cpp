// Joining multi-part lines in travel order, and the GEOS left offset with analytic truth.
#include <gtest/gtest.h>

#include <cmath>

#include "ommgps/geo/polyline.hpp"

using namespace ommgps;
using namespace ommgps::geo;

namespace {
void expectNear(const Polyline& a, const Polyline& b, double tol) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_LT((a[i] - b[i]).norm(), tol) << "vertex " << i << ": " << a[i].transpose();
  }
}

Polyline circle(double r, int n) {  // counter-clockwise, closed
  Polyline c;
  for (int k = 0; k <= n; ++k)
    c.emplace_back(r * std::cos(2 * kPi * k / n), r * std::sin(2 * kPi * k / n));
  return c;
}
}  // namespace

TEST(JoinInTravelOrder, ChainsShuffledAndFlippedParts) {
  // Travel 0 -> 300 along x in three parts, given out of order and one of them flipped.
  const Polyline a{{0, 0}, {100, 0}}, b{{200, 0}, {100.5, 0}}, c{{200, 0}, {300, 0}};
  const JoinedLine j = joinInTravelOrder({a, c, b});
  expectNear(j.vertices, {{0, 0}, {100, 0}, {100.5, 0}, {200, 0}, {300, 0}}, 1e-12);
  EXPECT_EQ(j.parts, 3u);
  EXPECT_EQ(j.reversed_parts, 1u);
  EXPECT_NEAR(j.max_gap_m, 0.5, 1e-12);
  const JoinedLine r = joinInTravelOrder({a, c, b}, true);
  EXPECT_EQ(r.vertices.front(), Vec2(300, 0));
  EXPECT_EQ(r.vertices.back(), Vec2(0, 0));
}

TEST(JoinInTravelOrder, AttachesPartsBeforeTheFirst) {
  // The first part given is in the middle of the route: the rest go at both of its ends.
  const Polyline mid{{100, 0}, {200, 0}}, before{{0, 0}, {100, 0}}, after{{300, 0}, {200, 0}};
  const JoinedLine j = joinInTravelOrder({mid, after, before});
  expectNear(j.vertices, {{0, 0}, {100, 0}, {200, 0}, {300, 0}}, 1e-12);
  EXPECT_EQ(j.reversed_parts, 1u);
  EXPECT_EQ(j.max_gap_m, 0.0);
  EXPECT_TRUE(joinInTravelOrder({}).vertices.empty());
}

TEST(OffsetLeft, StraightLineMovesToTheLeftOfTravel) {
  expectNear(offsetLeft({{0, 0}, {100, 0}}, 5.0), {{0, 5}, {100, 5}}, 1e-9);
  expectNear(offsetLeft({{100, 0}, {0, 0}}, 5.0), {{100, -5}, {0, -5}}, 1e-9);  // westbound
  expectNear(offsetLeft({{0, 0}, {100, 0}}, -5.0), {{0, -5}, {100, -5}}, 1e-9);
}

TEST(OffsetLeft, LShapesMitreOnTheOutsideAndTrimOnTheInside) {
  // East 100 then north 100: a left turn, so the left offset is on the inside of the corner.
  expectNear(offsetLeft({{0, 0}, {100, 0}, {100, 100}}, 5.0), {{0, 5}, {95, 5}, {95, 100}}, 1e-9);
  // East then south: a right turn, the left offset is outside, mitred at (105, 5).
  expectNear(offsetLeft({{0, 0}, {100, 0}, {100, -100}}, 5.0), {{0, 5}, {105, 5}, {105, -100}},
             1e-9);
}

TEST(OffsetLeft, TightCornerLeavesNoLoop) {
  // A 3 m chamfer between two 45-degree left turns is shorter than 5 m x 2 tan(22.5 deg):
  // a per-segment offset would reverse it into a loop. The true offset has one corner.
  const double c = 3.0 / std::sqrt(2.0);
  const Polyline line{{0, 0}, {100, 0}, {100 + c, c}, {100 + c, 100 + c}};
  const Polyline off = offsetLeft(line, 5.0);
  expectNear(off, {{0, 5}, {95 + c, 5}, {95 + c, 100 + c}}, 1e-6);
  EXPECT_NEAR(length2d(off), (95 + c) + (95 + c), 1e-6);
}

TEST(OffsetLeft, CircleShrinksByTheOffset) {
  // Counter-clockwise: the centre is on the left. Offsetting a regular n-gon inwards by d,
  // mitred vertices lie at a / cos(pi/n) from the centre (a = R cos(pi/n) - d is the offset
  // apothem), cuts between offset runs (segment midpoints) at a, and the open seam at the
  // start/end vertex at hypot(a, R sin(pi/n)).
  const int n = 72;
  const double r = 200.0, d = 5.0, t = kPi / n;
  const Polyline off = offsetLeft(circle(r, n), d);
  const double a = r * std::cos(t) - d;
  for (const auto& p : off) {
    const double q = p.norm();
    EXPECT_TRUE(std::fabs(q - a / std::cos(t)) < 1e-6 || std::fabs(q - a) < 1e-6 ||
                std::fabs(q - std::hypot(a, r * std::sin(t))) < 1e-6)
        << q;
  }
  EXPECT_NEAR(length2d(off), 2 * (n - 1) * a * std::tan(t) + 2 * r * std::sin(t), 1e-6);
  // Still counter-clockwise (travel order kept): the signed area is positive.
  double area = 0.0;
  for (std::size_t k = 0; k + 1 < off.size(); ++k)
    area += off[k].x() * off[k + 1].y() - off[k + 1].x() * off[k].y();
  EXPECT_GT(area, 0.0);
}

TEST(OffsetLeft, RefusesDegenerateLines) {
  EXPECT_THROW(offsetLeft({{1, 1}}, 5.0), std::invalid_argument);
  EXPECT_THROW(offsetLeft({{1, 1}, {1, 1}}, 5.0), std::invalid_argument);
}

TEST(OffsetLeft, KeepsBothLegsOfARouteThatDoublesBack) {
  // East 500 m and straight back: the two legs' left sides are 10 m apart, on either side.
  const Polyline off = offsetLeft({{0, 0}, {100, 0}, {500, 0}, {100, 0}, {0, 0}}, 5.0);
  double east = 0.0, west = 0.0;
  for (std::size_t k = 0; k + 1 < off.size(); ++k) {
    const Vec2 d = off[k + 1] - off[k];
    if (std::fabs(off[k].y() - 5.0) < 1e-6 && d.x() > 0) east += d.norm();
    if (std::fabs(off[k].y() + 5.0) < 1e-6 && d.x() < 0) west += d.norm();
  }
  EXPECT_NEAR(east, 500.0, 5.0 + 1e-6);  // up to the turn's bevel
  EXPECT_NEAR(west, 500.0, 5.0 + 1e-6);
}

TEST(OffsetLeft, LongRoutesAreOffsetRunByRunWithoutGaps) {
  // 40 segments of a gentle arc (radius 1000 m, left-curving): offset radius 995 m, joined.
  Polyline arc;
  for (int k = 0; k <= 40; ++k)
    arc.emplace_back(1000 * std::sin(k * 0.01), 1000 - 1000 * std::cos(k * 0.01));
  const Polyline off = offsetLeft(arc, 5.0);
  // Mitred vertices lie at (R cos(a/2) - d) / cos(a/2), the cuts between runs (segment
  // midpoints) at R cos(a/2) - d, the two open ends at hypot(R cos(a/2) - d, R sin(a/2)).
  const double mitre = (1000 * std::cos(0.005) - 5.0) / std::cos(0.005);
  const double cut = 1000 * std::cos(0.005) - 5.0;
  for (const auto& p : off) {
    const double r = (p - Vec2(0, 1000)).norm();
    EXPECT_TRUE(std::fabs(r - mitre) < 1e-6 || std::fabs(r - cut) < 1e-6 ||
                std::fabs(r - std::hypot(cut, 1000 * std::sin(0.005))) < 1e-6)
        << r;
  }
  for (std::size_t k = 0; k + 1 < off.size(); ++k) EXPECT_LT((off[k + 1] - off[k]).norm(), 12.0);
}
