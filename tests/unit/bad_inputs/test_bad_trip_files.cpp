// The trip inputs (odometer, fixes, truth, beacons CSV and NMEA) with times out of order or
// repeated, odometers going backwards or wrapping, huge, infinite and NaN numbers, text that
// is not UTF-8, empty files and one 10 MB line: the exact message the user sees.
#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "bad_input_files.hpp"
#include "ommgps/io/beacon_csv_reader.hpp"
#include "ommgps/io/fix_csv_reader.hpp"
#include "ommgps/io/nmea_reader.hpp"
#include "ommgps/io/odometer_csv_reader.hpp"
#include "ommgps/io/truth_csv_reader.hpp"
#include "ommgps/pipeline/trip_epoch_source.hpp"

namespace ommgps::test {
namespace {

// Reads every row with Reader; returns the rows.
template <class Reader, class Row>
std::vector<Row> readAll(Reader& reader) {
  std::vector<Row> rows;
  Row row;
  while (reader.next(row)) rows.push_back(row);
  return rows;
}

template <class Reader, class Row>
std::string errorOf(const std::string& path) {
  return inputErrorOf([&] {
    Reader reader(path);
    readAll<Reader, Row>(reader);
  });
}

std::string odometerError(const std::string& name) {
  return errorOf<io::OdometerCsvReader, io::OdometerReading>(badInput(name));
}

// The message of a row whose time goes back (the CSV readers share it).
std::string backwards(const std::string& path, int line, const std::string& time,
                      const std::string& previous) {
  return path + ":" + std::to_string(line) + ": time " + time + " is before the previous row's " +
         previous + ": expected rows in increasing time";
}

TEST(BadTripFiles, OdometerTimeRepeatedThenBackwards) {
  const auto f = badInput("odometer_time_backwards.csv");
  io::OdometerCsvReader reader(f);
  io::OdometerReading r;
  // 09:00:00, :01, :02 (the second :01 skipped)
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(reader.next(r));
  EXPECT_DOUBLE_EQ(r.value, 20.0);
  EXPECT_EQ(reader.defects().summary(), "1 repeated time (first at line 4)");
  EXPECT_EQ(inputErrorOf([&] { reader.next(r); }),
            backwards(f, 6, "2024-03-12T09:00:01.500", "2024-03-12T09:00:02.000"));
}

TEST(BadTripFiles, FixesAndTruthTimeRepeatedThenBackwards) {
  const auto fixes = badInput("fixes_time_backwards.csv");
  EXPECT_EQ((errorOf<io::FixCsvReader, gnss::PositionFix>(fixes)),
            backwards(fixes, 5, "2024-03-12T09:00:00.500", "2024-03-12T09:00:01.000"));
  const auto truth = badInput("truth_time_backwards.csv");
  EXPECT_EQ((errorOf<io::TruthCsvReader, io::TruthSample>(truth)),
            backwards(truth, 4, "2024-03-12T08:59:59.000", "2024-03-12T09:00:00.000"));
}

// The cleaned odometer distance at each epoch of a trip made of the odometer file alone.
std::vector<double> cleanedOdometer(const std::string& name, double modulus_counts,
                                    odometer::CounterEventCounts& events) {
  pipeline::TripStreams streams;
  streams.odometer = badInput(name);
  streams.counter.modulus_counts = modulus_counts;
  streams.pulses_per_metre = modulus_counts > 0.0 ? 1.0 : 0.0;
  pipeline::TripEpochSource source(streams);
  std::vector<double> distances;
  engine::EpochInput epoch;
  while (source.next(epoch)) distances.push_back(epoch.odometer_m.value_or(-1.0));
  events = source.odometerEvents();
  return distances;
}

TEST(BadTripFiles, OdometerGoingBackwardsOrWrapping) {
  // 100, 110, 104, 114 m: the 6 m reversal is clamped (the distance stays at 10 m) and 114
  // counts from the highest reading, 110.
  odometer::CounterEventCounts backwards;
  EXPECT_EQ(cleanedOdometer("odometer_distance_backwards.csv", 0.0, backwards),
            (std::vector<double>{0.0, 10.0, 10.0, 14.0}));
  // 65000, 65500, 464, 964 pulses at 1 pulse/m on a 16-bit counter: +500 m every step.
  odometer::CounterEventCounts wrapping;
  EXPECT_EQ(cleanedOdometer("odometer_counter_wraps.csv", 65536.0, wrapping),
            (std::vector<double>{0.0, 500.0, 1000.0, 1500.0}));
  EXPECT_EQ(std::make_pair(backwards.reversals, backwards.wraps), std::make_pair(1L, 0L));
  EXPECT_EQ(std::make_pair(wrapping.reversals, wrapping.wraps), std::make_pair(0L, 1L));
}

TEST(BadTripFiles, PulseCounterWithoutPulseRate) {
  const auto f = badInput("odometer_counter_wraps.csv");
  pipeline::TripStreams streams;
  streams.odometer = f;
  EXPECT_EQ(inputErrorOf([&] { pipeline::TripEpochSource source(streams); }),
            f + ": the odometer gives pulse counts (column 'count'): expected --pulses-per-metre "
                "or the parameter odo_m_per_count");
}

TEST(BadTripFiles, HugeInfiniteAndNanNumbers) {
  // 1e308 is a double; 1e309, inf and nan are not finite numbers.
  EXPECT_EQ(odometerError("odometer_huge.csv"),
            badInput("odometer_huge.csv") +
                ":3: column 'distance_m': expected a finite number, found '1e309'");
  EXPECT_EQ(odometerError("odometer_inf.csv"),
            badInput("odometer_inf.csv") +
                ":2: column 'distance_m': expected a finite number, found 'inf'");
  EXPECT_EQ(odometerError("odometer_nan.csv"),
            badInput("odometer_nan.csv") +
                ":2: column 'distance_m': expected a finite number, found 'nan'");
  const auto fixes = badInput("fixes_huge_latitude.csv");
  EXPECT_EQ((errorOf<io::FixCsvReader, gnss::PositionFix>(fixes)),
            fixes + ":2: lat/lon out of range: expected degrees, lat within +-90");
  // Fuzzing found this count cast to int unchecked (undefined behaviour).
  const auto nsat = badInput("fixes_huge_satellite_count.csv");
  EXPECT_EQ((errorOf<io::FixCsvReader, gnss::PositionFix>(nsat)),
            nsat + ":3: column 'nsat': expected a satellite count from 0 to 999, found '7.7e42'");
  const auto truth = badInput("truth_huge_year.csv");
  EXPECT_EQ((errorOf<io::TruthCsvReader, io::TruthSample>(truth)),
            truth +
                ":3: column 'time': expected an ISO 8601 time such as 2024-03-12T09:00:00 "
                "(GPS) or ...Z (UTC), found '99999-03-12T09:00:01'");
}

TEST(BadTripFiles, Latin1TextIsQuotedAsBytes) {
  // The message quotes the file; bytes that are not UTF-8 (Latin-1 e-acute, micro sign) are
  // written \xHH so that QGIS and JSON reports can show the message.
  EXPECT_EQ(odometerError("odometer_latin1_header.csv"),
            badInput("odometer_latin1_header.csv") +
                ":1: no column 'time' in the header row 'ti\\xE9me,distance_m': expected columns "
                "time and distance_m (metres) or count (pulses)");
  EXPECT_EQ(odometerError("odometer_latin1_value.csv"),
            badInput("odometer_latin1_value.csv") +
                ":2: column 'distance_m': expected a finite number, found '1\\xB50'");
}

TEST(BadTripFiles, EmptyAndBlankFiles) {
  for (const char* name : {"empty.csv", "blank_lines.csv"}) {
    const std::string expected = badInput(name) + ": the file is empty: expected a header row";
    EXPECT_EQ(odometerError(name), expected);
    EXPECT_EQ(inputErrorOf([&] { io::readBeaconCsv(badInput(name)); }), expected);
  }
  const auto nmea = badInput("empty.nmea");
  EXPECT_EQ((errorOf<io::NmeaReader, gnss::PositionFix>(nmea)),
            nmea + ": the file is empty: expected NMEA sentences");
}

TEST(BadTripFiles, BinaryNmeaIsSkippedAndCounted) {
  io::NmeaReader reader(badInput("nmea_binary.nmea"));
  EXPECT_TRUE((readAll<io::NmeaReader, gnss::PositionFix>(reader)).empty());
  EXPECT_EQ(reader.defects().summary(),
            "1 not an NMEA sentence (first at line 1); 1 sentence without checksum (first at "
            "line 2)");
}

TEST(BadTripFiles, HugeNumbersInNmeaFieldsAreSkippedAndCounted) {
  // Fuzzing found these cast to int unchecked (undefined behaviour): a 120-digit latitude, a
  // time of 1e+300, an RMC date of 1e+100 (6 characters) and 1e300 satellites.
  io::NmeaReader reader(badInput("nmea_huge_numbers.nmea"), CalendarTime{2024, 3, 12, 0, 0, 0.0});
  const auto fixes = readAll<io::NmeaReader, gnss::PositionFix>(reader);
  ASSERT_EQ(fixes.size(), 1u);
  EXPECT_EQ(fixes[0].line, 4);
  EXPECT_EQ(fixes[0].nsat, -1);
  EXPECT_NEAR(fixes[0].lat * kRadToDeg, 51.0 + 30.9 / 60.0, 1e-12);
  EXPECT_EQ(reader.defects().summary(),
            "2 malformed GGA (first at line 1); 1 malformed RMC (first at line 3)");
}

TEST(BadTripFiles, TenMegabyteSingleLine) {
  const auto csv = longLineFile("long.csv", "time,distance_m\n", 'x', kTenMegabytes);
  EXPECT_EQ((errorOf<io::OdometerCsvReader, io::OdometerReading>(csv)),
            csv +
                ":2: column 'time': expected an ISO 8601 time such as 2024-03-12T09:00:00 "
                "(GPS) or ...Z (UTC), found '" +
                std::string(40, 'x') + "...'");
  const auto nmea = longLineFile("long.nmea", "$GPGGA,", '1', kTenMegabytes);
  io::NmeaReader reader(nmea);
  EXPECT_TRUE((readAll<io::NmeaReader, gnss::PositionFix>(reader)).empty());
  EXPECT_EQ(reader.defects().summary(), "1 sentence without checksum (first at line 1)");
}

}  // namespace
}  // namespace ommgps::test
