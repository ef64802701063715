// The calibration on real data: smartLoc Berlin Potsdamer Platz (TU Chemnitz, CC BY-SA 4.0),
// a car's wheel-speed odometry against its NovAtel reference trajectory. The wheel speed,
// integrated, is the cumulative odometer; the reference gives the true distance per epoch.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cleaned_distances.hpp"
#include "ommgps/core/geodesy.hpp"
#include "ommgps/odometer/odometer_calibration.hpp"
#include "test_support.hpp"

using namespace ommgps;
using namespace ommgps::odometer;
using ommgps::test::RawReading;

namespace {

const char* kDir = "smartloc-berlin-potsdamer-platz";
const GpsTime kT0 = GpsTime::fromWeekTow(1900, 126641.7);  // libRSF t = 0 (README.txt)

// Rows of a libRSF file starting with tag: the numbers after the tag.
std::vector<std::vector<double>> rows(const std::string& file, const std::string& tag) {
  std::ifstream in(ommgps::test::sharedData() / kDir / file);
  std::vector<std::vector<double>> out;
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    std::string head;
    if (!(fields >> head) || head != tag) continue;
    out.emplace_back();
    for (double v; fields >> v;) out.back().push_back(v);
  }
  return out;
}

// Wheel speed (odom3 column vx) integrated by the trapezoid rule: a cumulative odometer.
std::vector<RawReading> integratedWheelSpeed() {
  std::vector<RawReading> r;
  double distance = 0.0, t_prev = 0.0, v_prev = 0.0;
  for (const auto& row : rows("Berlin_Potsdamer_Platz_Input.txt", "odom3")) {
    if (!r.empty()) distance += 0.5 * (row[1] + v_prev) * (row[0] - t_prev);
    r.push_back({kT0 + row[0], distance});
    t_prev = row[0];
    v_prev = row[1];
  }
  return r;
}

// Reference position (ECEF) at whole seconds, interpolated between its ~5 Hz samples.
std::vector<Vec3> truthAtSeconds(int last) {
  const auto gt = rows("Berlin_Potsdamer_Platz_GT.txt", "point3");
  std::vector<Vec3> out;
  std::size_t i = 0;
  for (int s = 0; s <= last; ++s) {
    while (i + 2 < gt.size() && gt[i + 1][0] <= s) ++i;
    const double f = (s - gt[i][0]) / (gt[i + 1][0] - gt[i][0]);
    const Vec3 a(gt[i][1], gt[i][2], gt[i][3]), b(gt[i + 1][1], gt[i + 1][2], gt[i + 1][3]);
    out.push_back(a + f * (b - a));
  }
  return out;
}

// The trip on whole seconds: odometer increments and reference distances per epoch.
struct Trip {
  int last = 0;                // last whole second with odometry
  std::vector<double> dd, dD;  // index s: travel over (s - 1, s]; index 0 unused
  long epochs_without_distance = 0;
  CounterEventCounts counts;
};

Trip loadTrip() {
  const std::vector<RawReading> readings = integratedWheelSpeed();
  Trip trip;
  trip.last = static_cast<int>(std::floor(readings.back().t - kT0));
  std::vector<GpsTime> epochs;
  for (int s = 0; s <= trip.last; ++s) epochs.push_back(kT0 + double(s));
  const auto odometer = ommgps::test::cleanedDistancesAt(readings, epochs);
  trip.counts = odometer.counts;
  const std::vector<Vec3> truth = truthAtSeconds(trip.last);
  const std::vector<std::optional<double>>& d = odometer.at_epoch_m;
  trip.epochs_without_distance = std::count(d.begin(), d.end(), std::nullopt);
  trip.dd.assign(1, 0.0);
  trip.dD.assign(1, 0.0);
  for (int s = 1; s <= trip.last; ++s) {
    trip.dd.push_back(d[s] && d[s - 1] ? *d[s] - *d[s - 1] : std::nan(""));
    trip.dD.push_back((truth[s] - truth[s - 1]).norm());
  }
  return trip;
}

#define REQUIRE_SMARTLOC()                                                        \
  OMMGPS_REQUIRE_SHARED(std::string(kDir) + "/Berlin_Potsdamer_Platz_Input.txt"); \
  OMMGPS_REQUIRE_SHARED(std::string(kDir) + "/Berlin_Potsdamer_Platz_GT.txt")

// The paper's estimator as printed: without the engine's robustness guards, so that the
// global C equals the closed-form least squares over every sample.
OdometerCalibrationParams paperLiteral() {
  OdometerCalibrationParams p;
  p.clamp_factor = false;
  p.min_sample_dd_m = 0.0;
  return p;
}

}  // namespace

TEST(SmartLocCalibration, WheelOdometerScaleAgainstTheReference) {
  REQUIRE_SMARTLOC();
  const Trip trip = loadTrip();
  ASSERT_EQ(trip.last, 282);
  ASSERT_EQ(trip.epochs_without_distance, 0);
  EXPECT_EQ(trip.counts.reversals, 0);
  OdometerCalibration cal{paperLiteral()};
  double sum_dd_dD = 0.0, sum_dd2 = 0.0, raw = 0.0, calibrated = 0.0, true_m = 0.0;
  std::vector<CalibrationSample> samples;
  for (int s = 1; s <= trip.last; ++s) {
    const double dd = trip.dd[s], dD = trip.dD[s];
    const CalibrationStep step = cal.update(CalibrationSample{dD, dd});
    samples.push_back({dD, dd});
    if (s > 10) {  // the global C skips the first k run-in samples (literal Algorithm 6m)
      sum_dd_dD += dd * dD;
      sum_dd2 += dd * dd;
    }
    raw += dd;
    calibrated += step.factor * dd;
    true_m += dD;
  }
  // Eq. (1) written out here, against Algorithm 4's running means.
  const double c_ls = sum_dd_dD / sum_dd2;
  EXPECT_NEAR(cal.global().value(), c_ls, 1e-12 * c_ls);
  // The last C_t against eq. (3) over the 11 newest samples.
  double num = 0.0, den = 0.0;
  for (int m = 0; m <= 10; ++m) {
    const CalibrationSample& x = samples[samples.size() - 1 - m];
    num += std::pow(0.8, m) * x.dD * x.dd;
    den += std::pow(0.8, m) * x.dd * x.dd;
  }
  EXPECT_NEAR(*cal.update(std::nullopt).ct, num / den, 1e-12);
  // The dataset README finds the integrated wheel distance 0.65 % long (ratio 1.0065).
  EXPECT_NEAR(c_ls, 1.0 / 1.0065, 0.004);
  EXPECT_LT(std::abs(calibrated - true_m), std::abs(raw - true_m));
  std::cout << "smartLoc " << trip.last << " s: reference " << true_m << " m, odometer " << raw
            << " m (" << 100.0 * (raw / true_m - 1.0) << " %), calibrated 6m " << calibrated
            << " m (" << 100.0 * (calibrated / true_m - 1.0) << " %), global C " << c_ls << "\n";
}

// GPS for 20 s, then none for 20 s, repeated: over the odometer-only epochs the held C_t
// (Algorithm 6m) should beat the raw odometer distance against the reference.
TEST(SmartLocCalibration, HeldFactorBridgesOutages) {
  REQUIRE_SMARTLOC();
  const Trip trip = loadTrip();
  ASSERT_EQ(trip.epochs_without_distance, 0);
  OdometerCalibration cal{paperLiteral()};
  double raw_err = 0.0, held_err = 0.0, bridged = 0.0;
  for (int s = 1; s <= trip.last; ++s) {
    const double dd = trip.dd[s], dD = trip.dD[s];
    const bool gps = (s / 20) % 2 == 0;
    const CalibrationStep step =
        cal.update(gps ? std::optional(CalibrationSample{dD, dd}) : std::nullopt);
    if (gps) continue;
    raw_err += dd - dD;
    held_err += step.factor * dd - dD;
    bridged += dD;
  }
  EXPECT_LT(std::abs(held_err), std::abs(raw_err));
  std::cout << "smartLoc outages: " << bridged << " m bridged, raw odometer error " << raw_err
            << " m, held C_t error " << held_err << " m\n";
}
