#pragma once
// Hours of a simulated trip: the files `ommgps simulate` writes, cut to a time window, so
// that trips of every length share one route, DTM and navigation file and differ only in
// their number of epochs (what "memory flat in trip length" is about), and a long trip gives
// a fleet of short ones.

#include <filesystem>

#include "ommgps/core/gps_time.hpp"

namespace ommgps::bench {

// Copies the epochs in [start, end) of trip folder `from` into `to`: observations.rnx
// (RINEX 3, header kept), odometer.csv (cumulative, so it starts where the trip was),
// beacons.csv and truth.csv (header row kept). The route, DTM and navigation files are not
// copied.
struct CutCounts {
  long epochs = 0;   // observation epochs kept
  long beacons = 0;  // beacon rows kept (a short trip may pass none)
};
CutCounts cutTrip(const std::filesystem::path& from, const std::filesystem::path& to, GpsTime start,
                  GpsTime end);

}  // namespace ommgps::bench
