// The interpolated broadcast states against each record's exact evaluation: every epoch of
// a satellite's pass, through node after node, and across a change of record.

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "ommgps/gnss/orbit_cache.hpp"
#include "ommgps/gnss/rinex_navigation_reader.hpp"
#include "synthetic_sky.hpp"
#include "test_support.hpp"

namespace ommgps::gnss {
namespace {

constexpr double kSpacing_s = 30.0;

struct Worst {
  double position_m = 0.0, velocity_mps = 0.0, clock_m = 0.0, drift_mps = 0.0;
  int compared = 0;
};

// The cache against satelliteAtTransmission at receive times step_s apart over span_s from
// t0, one cache for all the satellites (as a receiver keeps it), pseudorange p.
Worst compare(const NavigationStore& nav, const std::vector<SatId>& sats, const GpsTime& t0,
              double span_s, double step_s, double p) {
  const SatelliteModel model;
  OrbitCache cache(nav, model, kSpacing_s);
  Worst w;
  for (double dt = 0.0; dt <= span_s; dt += step_s) {
    for (const SatId& sat : sats) {
      const auto exact = satelliteAtTransmission(nav, sat, t0 + dt, p, model);
      const auto cached = cache.atTransmission(sat, t0 + dt, p);
      EXPECT_EQ(exact.has_value(), cached.has_value()) << sat.str() << " at " << dt;
      if (!exact || !cached) continue;
      EXPECT_EQ(cached->transmission_time - exact->transmission_time, 0.0) << sat.str();
      EXPECT_EQ(cached->variance_m2, exact->variance_m2) << sat.str();
      w.position_m = std::max(w.position_m, (cached->position - exact->position).norm());
      w.velocity_mps = std::max(w.velocity_mps, (cached->velocity - exact->velocity).norm());
      w.clock_m = std::max(w.clock_m, kSpeedOfLight * std::fabs(cached->clock_s - exact->clock_s));
      w.drift_mps = std::max(w.drift_mps,
                             kSpeedOfLight * std::fabs(cached->clock_drift - exact->clock_drift));
      ++w.compared;
    }
  }
  return w;
}

std::vector<SatId> satellitesOf(const std::vector<KeplerEphemeris>& records) {
  std::vector<SatId> out;
  for (const auto& e : records) {
    if (std::find(out.begin(), out.end(), e.sat) == out.end()) out.push_back(e.sat);
  }
  return out;
}

// GPS orbits of eccentricity up to 0.007 over two hours at 1 Hz, with the relativistic clock
// term: the curve's bound w^4 r h^4 / 384 is 0.13 mm at w = 2.2e-4 rad/s (the orbit's rate
// plus the Earth's), r = 26 600 km.
TEST(OrbitCache, FollowsTheKeplerOrbitToAFractionOfAMillimetre) {
  const GpsTime t = test::epochTime();
  NavigationData data;
  data.kepler = test::constellation(System::Gps, t);
  const NavigationStore nav(data);
  const Worst w = compare(nav, satellitesOf(data.kepler), t - 3600.0, 7200.0, 1.0, 2.2e7);
  EXPECT_EQ(w.compared, 24 * 7201);
  EXPECT_LT(w.position_m, 1e-4);  // measured 0.034 mm
  EXPECT_LT(w.velocity_mps, 1e-5);
  EXPECT_LT(w.clock_m, 1e-6);
  EXPECT_LT(w.drift_mps, 1e-8);
}

// A satellite's record changes within a node interval: from the change on, the new
// record's states, never a curve between two records.
TEST(OrbitCache, TakesTheNewRecordFromItsFirstEpoch) {
  const GpsTime t = test::epochTime();
  NavigationData data;
  data.kepler = test::constellation(System::Gps, t);
  KeplerEphemeris next = data.kepler.front();
  next.toe = next.toc = t + 7200.0;
  next.m0 += 0.01;  // a different orbit: 266 km along it
  next.af0 += 1e-6;
  next.iode = next.iodc = 8;
  data.kepler.push_back(next);
  const NavigationStore nav(data);
  const SatId sat = next.sat;
  const GpsTime change = t + 3600.0;  // the store's switch to the nearer toe
  ASSERT_NE(nav.kepler(sat, change - 10.0), nav.kepler(sat, change + 10.0));
  const Worst w = compare(nav, {sat}, change - 95.0, 190.0, 1.0, 2.2e7);
  EXPECT_EQ(w.compared, 191);
  EXPECT_LT(w.position_m, 1e-4);
  EXPECT_LT(w.clock_m, 1e-6);
}

// Every system of a real day's file: GPS, Galileo, BeiDou MEO, IGSO and GEO (the rotated
// frame), QZSS and GLONASS (integrated, not Keplerian), every 7 s over a day.
TEST(OrbitCache, FollowsEverySystemOfARealDay) {
  OMMGPS_REQUIRE_SHARED("static/esbc-2020-177/ESBC00DNK_R_20201770000_01D_MN.rnx");
  const NavigationData data = readRinexNavigation(
      (ommgps::test::sharedData() / "static/esbc-2020-177/ESBC00DNK_R_20201770000_01D_MN.rnx")
          .string());
  const NavigationStore nav(data);
  std::map<System, std::vector<SatId>> by_system;
  for (const SatId& s : satellitesOf(data.kepler)) by_system[s.system].push_back(s);
  for (const auto& g : data.glonass) {
    auto& v = by_system[System::Glonass];
    if (std::find(v.begin(), v.end(), g.sat) == v.end()) v.push_back(g.sat);
  }
  const GpsTime day = data.kepler.front().toe;
  for (const auto& [system, sats] : by_system) {
    const double p = system == System::Beidou ? 3.6e7 : 2.2e7;
    const Worst w = compare(nav, sats, day, 86400.0, 7.0, p);
    const char letter = static_cast<char>(system);
    EXPECT_GT(w.compared, 1000) << letter;
    EXPECT_LT(w.position_m, 1e-4) << letter;  // measured 0.005 (J) to 0.055 mm (R)
    EXPECT_LT(w.velocity_mps, 1e-5) << letter;
    EXPECT_LT(w.clock_m, 1e-6) << letter;
    std::printf("%c: %d states, worst %.2e m, %.2e m/s, clock %.2e m, %.2e m/s\n", letter,
                w.compared, w.position_m, w.velocity_mps, w.clock_m, w.drift_mps);
  }
}

}  // namespace
}  // namespace ommgps::gnss
