#include <gtest/gtest.h>

#include <fstream>

#include "ommgps/core/geodesy.hpp"
#include "ommgps/core/input_error.hpp"
#include "ommgps/io/beacon_csv_reader.hpp"
#include "ommgps/io/fix_csv_reader.hpp"
#include "ommgps/io/odometer_csv_reader.hpp"
#include "ommgps/io/truth_csv_reader.hpp"
#include "test_support.hpp"

using namespace ommgps;
using namespace ommgps::io;

namespace {
std::string writeFile(const std::string& name, const std::string& text) {
  const auto path = test::scratchDir("io_trip_" + name) / name;
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(OdometerCsv, ReadsMetresAndSkipsRepeatedTimes) {
  const auto path = writeFile("odo.csv",
                              "\xEF\xBB\xBFtime,distance_m\r\n"
                              "2024-03-12T09:00:00,0.0\r\n"
                              "2024-03-12T09:00:01,4.25\r\n"
                              "2024-03-12T09:00:01,4.25\r\n"
                              "\r\n"
                              "2024-03-12T09:00:02Z,9.5\r\n");
  OdometerCsvReader r(path);
  EXPECT_EQ(r.unit(), OdometerCsvReader::Unit::Metres);
  OdometerReading o;
  ASSERT_TRUE(r.next(o));
  EXPECT_EQ(o.time, GpsTime::fromCalendar({2024, 3, 12, 9, 0, 0.0}));
  ASSERT_TRUE(r.next(o));
  EXPECT_DOUBLE_EQ(o.value, 4.25);
  EXPECT_EQ(o.line, 3);
  ASSERT_TRUE(r.next(o));
  EXPECT_DOUBLE_EQ(o.value, 9.5);
  // UTC in 2024: GPST = UTC + 18 s.
  EXPECT_EQ(o.time, GpsTime::fromCalendar({2024, 3, 12, 9, 0, 20.0}));
  EXPECT_FALSE(r.next(o));
  EXPECT_EQ(r.defects().count("repeated time"), 1);
  EXPECT_EQ(r.defects().entries().at("repeated time").first_line, 4);
}

TEST(OdometerCsv, PulsesAndTheErrorsUsersSee) {
  const auto pulses = writeFile("pulses.csv", "time;count\n2024-03-12T09:00:00;120\n");
  OdometerCsvReader r(pulses);
  EXPECT_EQ(r.unit(), OdometerCsvReader::Unit::Pulses);
  OdometerReading o;
  ASSERT_TRUE(r.next(o));
  EXPECT_DOUBLE_EQ(o.value, 120.0);

  const auto no_column = writeFile("nocol.csv", "time,speed\n2024-03-12T09:00:00,3\n");
  EXPECT_EQ(errorOf([&] { OdometerCsvReader x(no_column); }),
            no_column +
                ":1: no column 'distance_m' in the header row 'time,speed': expected columns "
                "time and distance_m (metres) or count (pulses)");

  const auto backwards = writeFile("back.csv",
                                   "time,distance_m\n2024-03-12T09:00:05,1\n"
                                   "2024-03-12T09:00:04,2\n");
  EXPECT_EQ(errorOf([&] {
              OdometerCsvReader x(backwards);
              while (x.next(o)) {
              }
            }),
            backwards +
                ":3: time 2024-03-12T09:00:04.000 is before the previous row's "
                "2024-03-12T09:00:05.000: expected rows in increasing time");

  const auto bad_number = writeFile("bad.csv", "time,distance_m\n2024-03-12T09:00:05,1e999\n");
  EXPECT_EQ(errorOf([&] {
              OdometerCsvReader x(bad_number);
              x.next(o);
            }),
            bad_number + ":2: column 'distance_m': expected a finite number, found '1e999'");

  const auto bad_time = writeFile("badtime.csv", "time,distance_m\n12/03/2024 09:00,1\n");
  EXPECT_NE(errorOf([&] {
              OdometerCsvReader x(bad_time);
              x.next(o);
            }).find(":2: column 'time': expected an ISO 8601 time"),
            std::string::npos);

  EXPECT_EQ(errorOf([] { OdometerCsvReader x("/nonexistent/odo.csv"); }),
            "/nonexistent/odo.csv: cannot open the file for reading");
  const auto empty = writeFile("empty.csv", "\n\n");
  EXPECT_EQ(errorOf([&] { OdometerCsvReader x(empty); }),
            empty + ": the file is empty: expected a header row");
}

TEST(BeaconCsv, ReadsAllAndRefusesDuplicates) {
  const auto path = writeFile("beacons.csv",
                              "id,time,x,y\nB01,2024-03-12T09:01:00.4,529000.5,181000.25\n"
                              "\"B,02\",2024-03-12T09:02:00,529100,181050\n");
  const auto beacons = readBeaconCsv(path);
  ASSERT_EQ(beacons.size(), 2u);
  EXPECT_EQ(beacons[1].id, "B,02");
  EXPECT_DOUBLE_EQ(beacons[0].position.x(), 529000.5);
  EXPECT_NEAR(beacons[0].time - GpsTime::fromCalendar({2024, 3, 12, 9, 1, 0.0}), 0.4, 1e-9);

  const auto dup =
      writeFile("dup.csv", "id,time,x,y\nB1,2024-03-12T09:01:00,1,2\nB1,2024-03-12T09:02:00,1,2\n");
  EXPECT_EQ(errorOf([&] { readBeaconCsv(dup); }), dup + ":3: beacon id 'B1' appears twice");
  const auto none = writeFile("none.csv", "id,time,x,y\n");
  EXPECT_EQ(errorOf([&] { readBeaconCsv(none); }), none + ": no beacon rows after the header");
}

TEST(TruthCsv, OptionalHeightAndExtraColumns) {
  const auto path = writeFile("truth.csv",
                              "time,x,y,z,chainage,speed\n2024-03-12T09:00:00,10,20,30.5,0,0\n"
                              "2024-03-12T09:00:01,11,20,,1,1\n");
  TruthCsvReader r(path);
  TruthSample s;
  ASSERT_TRUE(r.next(s));
  ASSERT_TRUE(s.z);
  EXPECT_DOUBLE_EQ(*s.z, 30.5);
  ASSERT_TRUE(r.next(s));
  EXPECT_FALSE(s.z);
  EXPECT_DOUBLE_EQ(s.position.x(), 11.0);
  EXPECT_FALSE(r.next(s));
}

TEST(FixCsv, ReadsDegreesAndSkipsRowsWithoutPosition) {
  const auto path = writeFile("fixes.csv",
                              "time,x,y,z,lat,lon,h,nsat,pdop,status\n"
                              "2024-03-12T09:00:00,0,0,0,51.5,-0.125,60.2,7,1.9,ok\n"
                              "2024-03-12T09:00:01,,,,,,,2,,no_solution\n"
                              "2024-03-12T09:00:02,0,0,0,51.5001,-0.1251,,5,,ok\n");
  FixCsvReader r(path);
  gnss::PositionFix f;
  ASSERT_TRUE(r.next(f));
  EXPECT_DOUBLE_EQ(f.lat, 51.5 * kDegToRad);
  EXPECT_DOUBLE_EQ(f.lon, -0.125 * kDegToRad);
  ASSERT_TRUE(f.height);
  EXPECT_DOUBLE_EQ(*f.height, 60.2);
  EXPECT_EQ(f.nsat, 7);
  EXPECT_DOUBLE_EQ(f.pdop, 1.9);
  ASSERT_TRUE(r.next(f));
  EXPECT_FALSE(f.height);
  EXPECT_TRUE(std::isnan(f.pdop));
  EXPECT_EQ(f.line, 4);
  EXPECT_FALSE(r.next(f));
  EXPECT_EQ(r.defects().count("row without a position"), 1);
}
