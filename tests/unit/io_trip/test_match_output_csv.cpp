#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "ommgps/io/match_output.hpp"
#include "test_support.hpp"

using namespace ommgps;
using namespace ommgps::io;

namespace {

std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A function, not a global: fromCalendar must not run before gps_time.cpp's own statics.
GpsTime t0() {
  return GpsTime::fromCalendar({2024, 3, 12, 9, 0, 0.0});
}

// No position and no Raw yet; its reason text needs CSV quoting.
engine::EpochSolution epochWithoutRaw() {
  engine::EpochSolution e;
  e.time = t0();
  e.reject = matching::RejectReason::no_raw;
  e.no_raw_reason = "gate, \"far\"";
  return e;
}

// Accepted, with every column filled: huge and tiny magnitudes, a NaN check, integers.
engine::EpochSolution acceptedEpoch() {
  engine::EpochSolution e;
  e.time = t0() + 1.0;
  e.source = engine::PositionSource::gps;
  geo::RoutePosition p;
  p.point = Vec2(527000.8339, 180005.0);
  p.s2 = 0.833868423;
  p.s3 = 1e21;
  e.position = p;
  e.height_m = 30.76881197;
  e.accepted = true;
  e.reject = matching::RejectReason::none;
  engine::RawFix raw;
  raw.en = Vec2(527000.8339, 180004.2914);
  raw.h_ellipsoidal = 86.15269256;
  raw.nsat = 8;
  raw.pdop = 3.462876497;
  raw.hdop = 1.6;
  raw.height_aided = true;
  raw.centreline_distance_m = 4.291413526;
  raw.within_gate = true;
  e.raw = raw;
  e.criteria.distance_error = {true, 1.117751202, true};
  e.criteria.bearing_error = {true, 0.5, true};  // rad: 28.6478897565 deg
  e.criteria.cdop_residual = {true, -1.5e-12, true};
  e.criteria.centreline_distance = {true, 4.291413526, true};
  e.criteria.satellite_count = {true, 0.0, true};
  e.criteria.odometer_step = {true, std::nan(""), true};  // not a number: NULL
  e.cdop = 0.63245553203;
  e.cor = raw.en;
  e.cor_corrected = true;
  e.dd_m = 0.833868423;
  e.dD_m = 123456789012.0;
  e.calibration.factor = 1.0000001;
  e.calibration.c_global = 0.99;
  e.calibration.ct = 1.5;
  e.calibration.c0 = -2.5e-5;
  e.calibration.branch = odometer::CalibrationBranch::gps_runin_j_ge_k;
  return e;
}

}  // namespace

// The CSV tables as text, written by hand from printf's %.10g: NULLs as empty fields, quoting
// of a text with a comma and quotes, exponent forms, and the raw_fixes table beside it.
TEST(MatchOutputCsv, RowsAreTheContractText) {
  const auto dir = test::scratchDir("match_output_csv");
  MatchOutput out((dir / "m.csv").string(), "EPSG:27700");
  out.add(epochWithoutRaw());
  const auto accepted_epoch = acceptedEpoch();
  out.add(accepted_epoch);
  out.addRawFix(accepted_epoch);
  out.commit();

  const std::string header =
      "time,x,y,z,chainage,chainage_3d,source,accepted,reject_reason,no_raw_reason,raw_x,raw_y,"
      "raw_h,raw_distance_m,distance_error_m,bearing_error_deg,cdop_residual_m,"
      "centreline_distance_m,nsat_change,odometer_step_error_m,cdop,nsat,pdop,height_aided,"
      "cor_corrected,longtrack_shift_m,odometer_step_m,gps_step_m,factor,C,Ct,C0,branch,"
      "sigma_along_m,bound95_m,speed_mps,odo_scale,clock_bias_m,nsat_used\n";
  const std::string no_estimate(6, ',');  // the paper's loop has no covariance: NULL
  const std::string without_raw =
      "2024-03-12T09:00:00.000,,,,,,none,0,no_raw,\"gate, \"\"far\"\"\"" +
      std::string(18, ',') +  // raw_x .. gps_step_m: NULL
      ",1,1,,,odo_only" + no_estimate + "\n";
  const std::string accepted =
      "2024-03-12T09:00:01.000,527000.8339,180005,30.76881197,0.833868423,1e+21,gps,1,,,"
      "527000.8339,180004.2914,86.15269256,4.291413526,1.117751202,28.64788976,-1.5e-12,"
      "4.291413526,0,,0.632455532,8,3.462876497,1,1,0,0.833868423,1.23456789e+11,1.0000001,"
      "0.99,1.5,-2.5e-05,gps_runin_j_ge_k" +
      no_estimate + "\n";
  EXPECT_EQ(readText(dir / "m.csv"), header + without_raw + accepted);
  EXPECT_EQ(readText(dir / "m-raw_fixes.csv"),
            "time,x,y,h,nsat,pdop,hdop,height_aided,centreline_distance_m,within_gate,accepted,"
            "reject_reason,estimated_error_m\n"
            "2024-03-12T09:00:01.000,527000.8339,180004.2914,86.15269256,8,3.462876497,1.6,1,"
            "4.291413526,1,1,,\n");
  EXPECT_EQ(readText(dir / "m-satellites.csv"),  // no satellite rows: the header alone
            "time,sat,elevation_deg,azimuth_deg,residual_m,weight,used\n");
}

// Each run writes every table, so that none of an earlier run to the same name is left
// beside this one's: a trip without a position has no post-processed row.
TEST(MatchOutputCsv, EveryTableIsWrittenSoThatNoneOfAnEarlierRunStays) {
  const auto dir = test::scratchDir("match_output_csv_rerun");
  const auto header = [&](const char* table) {
    const std::string text = readText(dir / table);
    return text.substr(0, text.find('\n') + 1);
  };
  {
    MatchOutput out((dir / "m.csv").string(), "EPSG:27700");
    engine::SmoothedEpoch smoothed;
    smoothed.time = acceptedEpoch().time;
    smoothed.position = *acceptedEpoch().position;
    out.addPostprocessed(smoothed, 30.0);
    out.commit();
  }
  ASSERT_GT(readText(dir / "m-postprocessed.csv").size(), header("m-postprocessed.csv").size());
  MatchOutput again((dir / "m.csv").string(), "EPSG:27700");
  again.add(epochWithoutRaw());
  again.commit();
  for (const char* table :
       {"m-raw_fixes.csv", "m-postprocessed.csv", "m-beacons.csv", "m-satellites.csv"}) {
    EXPECT_EQ(readText(dir / table), header(table)) << table;
    EXPECT_GT(header(table).size(), 20u) << table;
  }
}

// Under the tight estimator the paper's columns are NULL, its own are filled, and each
// satellite of the epoch is a row of the satellites table.
TEST(MatchOutputCsv, TightEpochsFillTheirOwnColumnsAndTheSatellitesTable) {
  const auto dir = test::scratchDir("match_output_csv_tight");
  MatchOutput out((dir / "m.csv").string(), "EPSG:27700");
  engine::EpochSolution e = acceptedEpoch();
  e.estimator = engine::EstimatorKind::tight;
  e.estimate = {0.75, 4.5, 12.25, 1.0125, -1234.5, 7};
  e.satellites = {{{gnss::System::Gps, 5}, 30.5, 181.25, -2.5, 0.875, true},
                  {{gnss::System::Galileo, 12}, 8.0, 90.0, 61.0, 0.0, false}};
  e.raw->estimated_error_m = 3.25;
  out.add(e);
  out.addRawFix(e);
  out.commit();
  EXPECT_EQ(readText(dir / "m.csv").substr(readText(dir / "m.csv").find('\n') + 1),
            "2024-03-12T09:00:01.000,527000.8339,180005,30.76881197,0.833868423,1e+21,gps,,,,"
            "527000.8339,180004.2914,86.15269256,4.291413526,,,,,,,,8,3.462876497,1,,,"
            "0.833868423,,,,,,,0.75,4.5,12.25,1.0125,-1234.5,7\n");
  EXPECT_EQ(
      readText(dir / "m-raw_fixes.csv").substr(readText(dir / "m-raw_fixes.csv").find('\n') + 1),
      "2024-03-12T09:00:01.000,527000.8339,180004.2914,86.15269256,8,3.462876497,1.6,1,"
      "4.291413526,1,,,3.25\n");
  EXPECT_EQ(readText(dir / "m-satellites.csv"),
            "time,sat,elevation_deg,azimuth_deg,residual_m,weight,used\n"
            "2024-03-12T09:00:01.000,G05,30.5,181.25,-2.5,0.875,1\n"
            "2024-03-12T09:00:01.000,E12,8,90,61,0,0\n");
}

// Rows past the writer's block size arrive whole and in order.
TEST(MatchOutputCsv, ManyRowsAreAllWritten) {
  const auto dir = test::scratchDir("match_output_csv_many");
  MatchOutput out((dir / "m.csv").string(), "EPSG:27700");
  engine::EpochSolution e = epochWithoutRaw();
  const int n = 5000;  // about 400 kB: several blocks
  for (int i = 0; i < n; ++i) {
    e.time = t0() + double(i);
    out.add(e);
  }
  out.commit();
  std::ifstream in(dir / "m.csv");
  std::string line, last;
  int rows = -1;  // the header
  while (std::getline(in, line)) {
    ++rows;
    last = line;
  }
  EXPECT_EQ(rows, n);
  EXPECT_EQ(last.substr(0, 24), (t0() + double(n - 1)).iso() + ",");
}
