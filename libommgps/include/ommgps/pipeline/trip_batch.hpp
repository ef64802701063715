#pragma once
// The trips of a list (trip_list.hpp), each run as `ommgps match` would run it, with the
// setups (route, DTM, navigation data) of the last few combinations kept loaded: on a
// fleet's day that is most of the cost of a short trip. `ommgps batch` runs a list in one
// process; the Python fleet runs one TripBatch per Dask worker. The summary CSV (one row per
// trip) is a contract (README).

#include <list>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ommgps/pipeline/trip_list.hpp"
#include "ommgps/pipeline/trip_runner.hpp"
#include "ommgps/pipeline/trip_setup.hpp"

namespace ommgps::pipeline {

struct TripBatchOptions {
  TripSetupOptions defaults;      // route, DTM and navigation for the rows that name none
  double pulses_per_metre = 0.0;  // for the rows that give none
  bool postprocess = true;
};

struct TripOutcome {
  std::string id;
  long line = 0;                        // in the list file
  std::optional<TripRunReport> report;  // empty: the trip failed
  std::string error;                    // why, when it failed
  double cpu_s = 0.0;                   // process CPU time of the trip
};

// The setup options of a trip: its own route, DTM and navigation, else the defaults.
TripSetupOptions setupOptionsOf(const TripListEntry& trip, const TripSetupOptions& defaults);
// Trips with the same key share one setup.
std::string setupKey(const TripSetupOptions& options);

class TripBatch {
 public:
  TripBatch(TripBatchOptions options, io::RunParameters params);
  ~TripBatch();

  // Runs one trip: its outputs and report are written whole or not at all. Any error of the
  // trip is caught into the outcome, so that one bad trip does not stop the fleet.
  TripOutcome run(const TripListEntry& trip);

 private:
  const TripSetup& setup(const TripListEntry& trip);

  TripBatchOptions options_;
  io::RunParameters params_;
  std::list<std::pair<std::string, std::unique_ptr<TripSetup>>> setups_;  // most recent first
};

// Removes the temporaries of the trip's outputs and report that a run killed mid-trip left
// (io::AtomicOutput::removeStrayTemporaries); returns how many. Only once no run of the trip
// can still be writing.
int removeStrayOutputs(const TripListEntry& trip);

// The summary CSV: the header, a trip's row (without the line end), and the whole file from
// its rows, written through a temporary file.
const std::string& summaryHeader();
std::string summaryRow(const TripOutcome& trip);
void writeSummary(const std::string& path, const std::vector<std::string>& rows);

}  // namespace ommgps::pipeline
