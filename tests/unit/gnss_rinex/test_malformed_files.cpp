// Malformed inputs, one reader at a time: each structural error names the file, the line
// and what was expected (the exact text is the contract); each recoverable defect is
// skipped and counted with the line of its first occurrence. The files are hand-made in
// tests/data/rinex; line numbers are counted in them.

#include <gtest/gtest.h>

#include <fstream>

#include "ommgps/core/input_error.hpp"
#include "ommgps/gnss/rinex_navigation_reader.hpp"
#include "ommgps/gnss/rinex_observation_reader.hpp"
#include "rinex_test_files.hpp"

namespace ommgps::gnss {
namespace {

using test::rinexTestFile;

// Reads the whole observation file; returns the InputError text ("" if none).
std::string observationError(const std::string& path) {
  try {
    RinexObservationReader reader(path);
    ObservationEpoch epoch;
    while (reader.next(epoch)) {
    }
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string navigationError(const std::string& path) {
  try {
    readRinexNavigation(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MalformedObservation, TruncatedHeader) {
  const std::string f = rinexTestFile("truncated_header.obs");
  EXPECT_EQ(observationError(f), f + ":6: file ends before END OF HEADER");
}

TEST(MalformedObservation, WrongVersion) {
  const std::string f = rinexTestFile("wrong_version.obs");
  EXPECT_EQ(observationError(f), f + ":1: unsupported RINEX version 4.01: expected 2.xx or 3.xx");
}

TEST(MalformedObservation, NavigationFileGivenAsObservations) {
  const std::string f = rinexTestFile("nav_bad_number.21n");
  EXPECT_EQ(observationError(f),
            f + ":1: expected an observation file ('O' in column 21), found 'N'");
}

TEST(MalformedObservation, BadEpochLine) {
  const std::string f = rinexTestFile("bad_epoch_line.obs");
  EXPECT_EQ(observationError(f),
            f + ":12: expected a valid epoch date and time (month, day, hour, minute, seconds "
                "F11.7)");
}

TEST(MalformedObservation, NonTextJunkWhereAnEpochIsExpected) {
  const std::string f = rinexTestFile("junk.obs");
  EXPECT_EQ(observationError(f),
            f + ":12: expected an epoch line ' yy mm dd hh mm ss.sssssss  f nnn' (RINEX 2)");
}

TEST(MalformedObservation, FileEndsInsideAnEpoch) {
  const std::string f = rinexTestFile("truncated_epoch.obs");
  EXPECT_EQ(observationError(f),
            f + ":13: file ends early: expected the observation records of satellite G09");
}

TEST(MalformedObservation, MissingAndEmptyFiles) {
  const std::string missing = rinexTestFile("no_such_file.obs");
  EXPECT_EQ(observationError(missing), missing + ": cannot open the file for reading");
  const std::string empty = (test::scratchDir("rinex-empty") / "empty.obs").string();
  std::ofstream{empty};
  EXPECT_EQ(observationError(empty),
            empty + ":1: empty file: expected a RINEX VERSION / TYPE record");
}

TEST(MalformedObservation, UnixCompressIsNamedNotMisread) {
  const std::string z = (test::scratchDir("rinex-unix-compress") / "delf0010.21d.Z").string();
  std::ofstream(z, std::ios::binary) << "\x1f\x9d\x90"
                                     << "compressed bytes";
  EXPECT_EQ(observationError(z),
            z + ": Unix compress (.Z) data: expected plain or gzip text (uncompress it first)");
}

TEST(MalformedObservation, BadNumberIsSkippedAndCounted) {
  RinexObservationReader reader(rinexTestFile("bad_number.obs"));
  ObservationEpoch epoch;
  ASSERT_TRUE(reader.next(epoch));
  ASSERT_EQ(epoch.sats.size(), 2u);
  EXPECT_EQ(epoch.sats[0].signals.size(), 1u);  // C1 kept, the bad L1 skipped
  EXPECT_EQ(epoch.sats[1].signals.size(), 2u);
  EXPECT_FALSE(reader.next(epoch));
  EXPECT_EQ(reader.defects().count(rinex_defect::kBadObservationValue), 1);
  EXPECT_EQ(reader.defects().entries().at(rinex_defect::kBadObservationValue).first_line, 11);
  EXPECT_EQ(reader.defects().summary(), "1 bad observation value (first at line 11)");
}

TEST(MalformedObservation, OutOfOrderEpochIsADefectNotAnError) {
  RinexObservationReader reader(rinexTestFile("out_of_order.obs"));
  ObservationEpoch epoch;
  int n = 0;
  while (reader.next(epoch)) ++n;
  EXPECT_EQ(n, 3);
  EXPECT_EQ(reader.defects().count(rinex_defect::kEpochOutOfOrder), 1);
  EXPECT_EQ(reader.defects().entries().at(rinex_defect::kEpochOutOfOrder).first_line, 12);
}

TEST(MalformedCompactRinex, DifferenceWithoutArcStart) {
  const std::string f = rinexTestFile("crx_no_arc_start.21d");
  EXPECT_EQ(observationError(f),
            f + ":17: difference '21000000000' for a quantity that has no arc started");
}

// Found by fuzz_rinex_observation: a 19-digit value past INT64_MAX overflowed the parser.
TEST(MalformedCompactRinex, ValueBeyond64Bits) {
  const std::string f = rinexTestFile("crx_value_beyond_64_bits.21d");
  EXPECT_EQ(observationError(f), f + ":10: expected an arc start 'order&value' (Compact RINEX), "
                                     "found '3&9300000000000000000'");
}

TEST(MalformedCompactRinex, DifferenceTakingTheValueBeyond64Bits) {
  const std::string f = rinexTestFile("crx_difference_overflow.21d");
  EXPECT_EQ(observationError(f),
            f + ":13: difference '100000000000000000' takes the value beyond 64 bits");
}

TEST(MalformedCompactRinex, UnknownCompactVersion) {
  const std::string f = rinexTestFile("crx_wrong_version.21d");
  EXPECT_EQ(observationError(f),
            f + ":1: unsupported Compact RINEX version 2.0: expected 1.0 or 3.0");
}

TEST(MalformedNavigation, TruncatedHeader) {
  const std::string f = rinexTestFile("nav_truncated_header.21n");
  EXPECT_EQ(navigationError(f), f + ":5: file ends before END OF HEADER");
}

TEST(MalformedNavigation, ObservationFileGivenAsNavigation) {
  const std::string f = rinexTestFile("nav_not_navigation.21n");
  EXPECT_EQ(navigationError(f),
            f + ":1: expected a navigation file ('N', 'G' or 'H' in column 21), found 'O'");
}

TEST(MalformedNavigation, BadNumberSkipsTheRecord) {
  DefectTally defects;
  const NavigationData nav = readRinexNavigation(rinexTestFile("nav_bad_number.21n"), &defects);
  EXPECT_EQ(nav.kepler.size(), 2u);
  EXPECT_EQ(nav.kepler.front().sat.prn, 24);  // the second record; PRN 6 was the bad one
  EXPECT_EQ(defects.count(rinex_defect::kBadNavigationRecord), 1);
  EXPECT_EQ(defects.entries().at(rinex_defect::kBadNavigationRecord).first_line, 9);
}

TEST(MalformedNavigation, TruncatedRecordIsSkipped) {
  DefectTally defects;
  const NavigationData nav =
      readRinexNavigation(rinexTestFile("nav_truncated_record.21n"), &defects);
  EXPECT_EQ(nav.kepler.size(), 1u);
  EXPECT_EQ(defects.count(rinex_defect::kTruncatedNavigationRecord), 1);
  EXPECT_EQ(defects.entries().at(rinex_defect::kTruncatedNavigationRecord).first_line, 17);
}

}  // namespace
}  // namespace ommgps::gnss
