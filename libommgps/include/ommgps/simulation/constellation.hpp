#pragma once
// A realistic broadcast constellation: GPS in six planes, Galileo and BeiDou-3 MEO in three
// each (both on by default; either can be switched off), written as the broadcast records a
// navigation file carries. Records of one satellite at successive reference times describe
// one continuous orbit and clock, so switching records never makes the simulated satellite
// jump. BeiDou is MEO only (no GEO or IGSO); its records are referred to BDT (GPST - 14 s),
// as the RINEX file writes them, with reference times on whole BDT hours.

#include <vector>

#include "ommgps/core/gps_time.hpp"
#include "ommgps/gnss/ephemeris.hpp"
#include "ommgps/simulation/random.hpp"

namespace ommgps::sim {

struct ConstellationOptions {
  double gps_satellites = 31;       // count, 24..32 over six planes (2024 has 31) [S]
  double gps_interval_s = 7200;     // s, spacing of GPS toe (2-hourly uploads) [S]
  double galileo = 1;               // 1 = add Galileo, 0 = leave it out [R]
  double galileo_satellites = 24;   // count, 3 planes, Walker 24/3/1 [S]
  double galileo_interval_s = 600;  // s, spacing of Galileo IODnav [S]
  double beidou = 1;                // 1 = add BeiDou-3 MEO (B1I), 0 = leave it out [R]
  double beidou_satellites = 24;    // count, 3 planes, Walker 24/3/1, PRN C19.. [S]
  double beidou_interval_s = 3600;  // s, spacing of BeiDou toe (hourly AODE) [S]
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
