// Inputs each good alone that do not fit together: navigation data of another day, or of
// only part of the observation span, and observations of none of the requested systems.
// The navigation file holds one GPS record, G01 with toe 2020-06-25 04:00:00 GPST: with
// the 2 h GPS age limit it serves 02:00 to 06:00.
#include <gtest/gtest.h>

#include "bad_input_files.hpp"
#include "ommgps/pipeline/spp_run.hpp"

namespace ommgps::test {
namespace {

pipeline::SppRunOptions sppOn(const std::string& obs) {
  pipeline::SppRunOptions o;
  o.observations = badInput(obs);
  o.navigation = {badInput("nav_g01_2020_06_25.rnx")};
  return o;
}

const std::string kCoverage = "the G navigation data of " + badInput("nav_g01_2020_06_25.rnx") +
                              " covers 2020-06-25T02:00:00 to 2020-06-25T06:00:00 GPST";

TEST(BadInputFit, NavigationOfAnotherDayIsAnErrorNamingBothSpans) {
  const auto after = sppOn("obs_gps_day_after.rnx");  // known from TIME OF FIRST OBS
  EXPECT_EQ(
      inputErrorOf([&] { pipeline::SppRun run(after); }),
      after.observations + ": no epoch is covered by the navigation data: the observations of " +
          after.observations + " start 2021-04-28T10:00:00 GPST (TIME OF FIRST OBS), " + kCoverage);
  const auto before = sppOn("obs_gps_day_before.rnx");  // known once the epochs are read
  EXPECT_EQ(inputErrorOf([&] { pipeline::SppRun(before).run({}); }),
            before.observations +
                ": no epoch is covered by the navigation data: the observations of " +
                before.observations + " span 2020-06-24T05:00:00 to 2020-06-24T06:00:00 GPST, " +
                kCoverage);
}

TEST(BadInputFit, NavigationCoveringPartOfTheEpochsIsAWarning) {
  const auto o = sppOn("obs_gps_partly_covered.rnx");
  const pipeline::SppRunSummary s = pipeline::SppRun(o).run({});
  EXPECT_EQ(s.epochs, 2);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_EQ(s.warnings[0],
            "the navigation data covers only part of the observations: the observations of " +
                o.observations + " span 2020-06-25T05:00:00 to 2020-06-25T07:00:00 GPST, " +
                kCoverage + "; the epochs outside it have no satellite");
}

TEST(BadInputFit, ObservationsOfNoneOfTheSystemsRequested) {
  auto o = sppOn("obs_gps_partly_covered.rnx");
  o.spp.systems = {gnss::System::Galileo, gnss::System::Beidou};
  EXPECT_EQ(inputErrorOf([&] { pipeline::SppRun run(o); }),
            o.observations +
                ": has no observation of the systems requested (E,C); its header "
                "lists G");
  const auto beidou = sppOn("obs_truncated_r3.rnx");  // C only; systems G by default
  EXPECT_EQ(inputErrorOf([&] { pipeline::SppRun run(beidou); }),
            beidou.observations +
                ": has no observation of the systems requested (G); its header lists C");
}

TEST(BadInputFit, NavigationOfNoneOfTheSystemsRequested) {
  auto o = sppOn("obs_galileo_gps_r305.rnx");  // E and G observed, G navigation only
  o.spp.systems = {gnss::System::Galileo};
  EXPECT_EQ(inputErrorOf([&] { pipeline::SppRun run(o); }),
            badInput("nav_g01_2020_06_25.rnx") +
                ": holds no navigation record of the systems requested (E) for " + o.observations);
}

TEST(BadInputFit, SatellitesUnhealthyInEveryRecordAreAWarningSayingWhy) {
  auto o = sppOn("obs_galileo_gps_r305.rnx");  // E01 observed at 05:00
  o.navigation = {badInput("nav_e01_unhealthy_2020_06_25.rnx")};
  o.spp.systems = {gnss::System::Galileo};
  const pipeline::SppRunSummary s = pipeline::SppRun(o).run({});
  EXPECT_EQ(s.solved, 0);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_EQ(s.warnings[0],
            "the navigation data marks every record of E01 (E1-B signal in test (HS 3)) "
            "unhealthy for the signal used: not used");
}

}  // namespace
}  // namespace ommgps::test
