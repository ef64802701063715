#pragma once
// The report of a matched trip: a JSON document (keys are a contract, see README) and the
// paper-style tables (Tables 1-3 of Taylor et al. 2006) as text.

#include <string>
#include <utility>
#include <vector>

#include "ommgps/pipeline/trip_runner.hpp"

namespace ommgps::pipeline {

// Keys: ommgps, ommgps_95, gps_only (each n, mean, sd, range, min, max, in m), epochs
// (total, gps, odometer, none, ...), truth (mean, p95, ...) when a truth file was given,
// postprocessed (the same for the forward-backward track), calibration, odometer, defects,
// notes.
std::string reportJson(const TripRunReport& report, const io::RunParameters& params);
void writeReportJson(const std::string& path, const TripRunReport& report,
                     const io::RunParameters& params);

std::string paperTables(const TripRunReport& report);

// Estimators side by side on one trip: Table 2's columns at the beacons (mean, sd, max of
// the causal and the post-processed track) and the per-epoch truth error (mean, p95, share
// within bound95_m), a row each.
std::string estimatorComparison(
    const std::vector<std::pair<std::string, TripRunReport>>& named_reports);

}  // namespace ommgps::pipeline
