// RINEX observation, navigation and Compact RINEX files that are cut, of the wrong version,
// empty, out of time order or one 10 MB line: the exact message the user sees.
#include <gtest/gtest.h>

#include "bad_input_files.hpp"
#include "ommgps/gnss/rinex_navigation_reader.hpp"
#include "ommgps/gnss/rinex_observation_reader.hpp"
#include "ommgps/gnss/satellite_position.hpp"

namespace ommgps::test {
namespace {

// Reads every epoch; returns how many were delivered.
long readObservations(const std::string& path, DefectTally* defects = nullptr) {
  gnss::RinexObservationReader reader(path);
  gnss::ObservationEpoch epoch;
  while (reader.next(epoch)) {
  }
  if (defects) *defects = reader.defects();
  return reader.epochsRead();
}

std::string observationError(const std::string& path) {
  return inputErrorOf([&] { readObservations(path); });
}

std::string navigationError(const std::string& path) {
  return inputErrorOf([&] { gnss::readRinexNavigation(path); });
}

// Whether the records give satellite `sat` a position for a signal received at `receive`
// (a MEO pseudorange of 22 000 km).
bool hasSatellite(const gnss::NavigationData& data, const gnss::SatId& sat,
                  const GpsTime& receive) {
  return gnss::satelliteAtTransmission(gnss::NavigationStore(data), sat, receive, 2.2e7)
      .has_value();
}

TEST(BadRinex, ObservationFileCutBetweenSatelliteRecords) {
  // The epoch line announces 3 satellites; the file ends after the second.
  const auto f = badInput("obs_truncated_r3.rnx");
  EXPECT_EQ(observationError(f),
            f + ":9: file ends early: expected a satellite observation record");
}

TEST(BadRinex, ObservationVersionOne) {
  const auto f = badInput("obs_version_1.rnx");
  EXPECT_EQ(observationError(f), f + ":1: unsupported RINEX version 1.00: expected 2.xx or 3.xx");
}

TEST(BadRinex, NavigationVersionFour) {
  const auto f = badInput("nav_version_4.rnx");
  EXPECT_EQ(navigationError(f), f + ":1: unsupported RINEX version 4.01: expected 2.xx or 3.xx");
}

TEST(BadRinex, EmptyFiles) {
  const auto f = badInput("empty.rnx");
  const std::string expected = f + ":1: empty file: expected a RINEX VERSION / TYPE record";
  EXPECT_EQ(observationError(f), expected);
  EXPECT_EQ(navigationError(f), expected);
}

TEST(BadRinex, CompactRinexCutInsideAnEpoch) {
  // 17 whole lines, then the file stops in the middle of G07's differences (line 18).
  const auto f = badInput("crx_cut.21d");
  EXPECT_EQ(observationError(f),
            f + ":19: file ends early: expected the receiver clock offset line (Compact RINEX)");
}

TEST(BadRinex, RepeatedAndBackwardsEpochsAreCountedWithTheirLine) {
  // Epochs at 30 s (line 6), 30 s again (line 8) and 0 s (line 10): delivered in file order,
  // the two out of order counted from line 8, so the run report names them.
  DefectTally defects;
  EXPECT_EQ(readObservations(badInput("obs_repeated_epoch_r3.rnx"), &defects), 3);
  EXPECT_EQ(defects.count(gnss::rinex_defect::kEpochOutOfOrder), 2);
  EXPECT_EQ(defects.entries().at(gnss::rinex_defect::kEpochOutOfOrder).first_line, 8);
}

TEST(BadRinex, NavigationRecordCutIsSkippedAndCounted) {
  // The second GPS record (line 17) stops after 5 of its 8 lines: the first record is kept.
  DefectTally defects;
  const auto data = gnss::readRinexNavigation(badInput("nav_truncated.21n"), &defects);
  ASSERT_EQ(data.kepler.size(), 1u);
  EXPECT_EQ(data.kepler[0].sat.prn, 6);
  EXPECT_EQ(defects.summary(), "1 truncated navigation record (first at line 17)");
}

TEST(BadRinex, NavigationReferenceTimeOfOneQuadrillionSecondsIsSkipped) {
  // Fuzzing found a toe of 1e15 s turning nearest() week by week for hours (a hang).
  DefectTally defects;
  EXPECT_TRUE(gnss::readRinexNavigation(badInput("nav_huge_toe.21n"), &defects).kepler.empty());
  EXPECT_EQ(defects.summary(), "1 bad navigation record (first at line 9)");
}

TEST(BadRinex, GlonassRecordWithAHugeClockOffsetIsNotUsed) {
  // Fuzzing found tau_n = 1e15 s sending the RK4 orbit integration 1e15 s from tb in 60 s
  // steps (a hang). A record whose clock is off by more than 1 s gives no satellite.
  gnss::GlonassEphemeris g;
  g.sat = {gnss::System::Glonass, 3};
  g.toe = GpsTime::fromCalendar({2021, 4, 28, 18, 0, 0.0});
  g.pos = {1.0e7, 2.0e7, 0.0};
  g.vel = {0.0, 0.0, 3.0e3};
  gnss::NavigationData data;
  data.glonass.push_back(g);
  const GpsTime receive = g.toe + 60.0;
  EXPECT_TRUE(hasSatellite(data, g.sat, receive));
  data.glonass[0].tau_n = 1e15;
  EXPECT_FALSE(hasSatellite(data, g.sat, receive));
}

TEST(BadRinex, KeplerRecordWithAnOverflowingClockPolynomialIsNotUsed) {
  // Fuzzing found af2 = 1e300: af2 dt^2 overflows to infinity, and the transmission time
  // computed from it was undefined behaviour. A clock beyond 1 s gives no satellite.
  gnss::KeplerEphemeris k;
  k.sat = {gnss::System::Gps, 5};
  k.toe = k.toc = GpsTime::fromCalendar({2021, 4, 28, 18, 0, 0.0});
  k.sqrt_a = 5153.7;
  k.accuracy = 2.0;
  gnss::NavigationData data;
  data.kepler.push_back(k);
  const GpsTime receive = k.toe + 600.0;
  EXPECT_TRUE(hasSatellite(data, k.sat, receive));
  data.kepler[0].af2 = 1e300;
  EXPECT_FALSE(hasSatellite(data, k.sat, receive));
  data.kepler[0].af2 = 0.0;
  data.kepler[0].af0 = 2.0;  // finite, but no clock
  EXPECT_FALSE(hasSatellite(data, k.sat, receive));
}

TEST(BadRinex, TenMegabyteSingleLine) {
  const auto f = longLineFile("long.obs", "", 'x', kTenMegabytes);
  EXPECT_EQ(observationError(f),
            f + ":1: expected the RINEX VERSION / TYPE record (label in columns 61-80)");
  EXPECT_EQ(navigationError(f),
            f + ":1: expected the RINEX VERSION / TYPE record (label in columns 61-80)");
}

}  // namespace
}  // namespace ommgps::test
