#pragma once
// A realistic broadcast constellation: GPS in six planes (and Galileo in three with the
// multi-GNSS option), written as the broadcast records a navigation file carries. Records of
// one satellite at successive reference times describe one continuous orbit and clock, so
// switching records never makes the simulated satellite jump.

#include <vector>

#include "ommgps/core/gps_time.hpp"
#include "ommgps/gnss/ephemeris.hpp"
#include "ommgps/simulation/random.hpp"

namespace ommgps::sim {

struct ConstellationOptions {
  double gps_satellites = 31;       // count, 24..32 over six planes (2024 has 31) [S]
  double gps_interval_s = 7200;     // s, spacing of GPS toe (2-hourly uploads) [S]
  double galileo = 0;               // 1 = add Galileo (the multi-GNSS option) [R]
  double galileo_satellites = 24;   // count, 3 planes, Walker 24/3/1 [S]
  double galileo_interval_s = 600;  // s, spacing of Galileo IODnav [S]
  double clock_bias_max_s = 5e-4;   // s, |af0| bound of the satellite clocks [S]
  double clock_drift_max = 1e-11;   // s/s, |af1| bound [S]
  double group_delay_max_s = 1e-8;  // s, |TGD| and |BGD| bound [S]
  double accuracy_m = 2.0;          // m, broadcast URA / SISA [S]
};

// Records of every satellite with reference times every interval from before `start` to
// after start + duration_s, so that any epoch of the trip has a record within the interval.
std::vector<gnss::KeplerEphemeris> generateEphemerides(const ConstellationOptions& options,
                                                       const GpsTime& start, double duration_s,
                                                       Rng& rng);

// The broadcast ionosphere parameters of the navigation header (typical mid-latitude day).
gnss::KlobucharParameters broadcastKlobuchar();

}  // namespace ommgps::sim
