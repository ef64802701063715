#pragma once
// A fleet's trips as one CSV file, for matching them all in one process (`ommgps batch`):
// a row per trip, naming its files. Paths are relative to the list's folder. Columns
// (header names, any order, case-insensitive):
//   obs or fixes   RINEX observations, or GPS-derived fixes (one of the two per row)
//   out            the output (.gpkg or .csv)
//   odometer       the odometer CSV; blank or absent: none (the tight estimator's case)
//   id             optional name of the trip (default: "line N")
//   nav            RINEX navigation file(s), several separated by '|'; default: the caller's
//   route, dtm     optional; default: the caller's
//   shape_id       the GTFS shape of the trip, on a GTFS route; default: the caller's
//   pulses_per_metre, fix_time_field, beacons, truth, report   optional, as in `ommgps match`

#include <string>
#include <vector>

#include "ommgps/pipeline/trip_runner.hpp"

namespace ommgps::pipeline {

struct TripListEntry {
  std::string id;
  long line = 0;                        // in the list file
  std::string route, dtm;               // empty: the caller's defaults
  std::string shape_id;                 // empty: the caller's default
  std::vector<std::string> navigation;  // empty: the caller's defaults
  TripRunOptions run;                   // streams, beacons, truth, output
  std::string report;                   // JSON report path, or empty
};

// Reads every row. InputError naming the file, the line and the column for a row without an
// output or exactly one of obs and fixes, or a pulse rate that is no number.
std::vector<TripListEntry> readTripList(const std::string& path);

}  // namespace ommgps::pipeline
