#pragma once
// Single point positioning of a whole RINEX observation file, streamed one epoch at a time:
// the loop that `ommgps spp`, the benchmark and the plugin's "Compute GPS positions" share.
// Owns the navigation records, the optional DTM height aid (h_aid = DTM height + geoid
// undulation + antenna height at the a priori position, ALGORITHMS.md 7.8: the glue between
// terrain and the gnss solver, which knows no terrain) and the a priori position carried
// from epoch to epoch.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ommgps/core/gps_time.hpp"
#include "ommgps/gnss/rinex_observation_reader.hpp"
#include "ommgps/gnss/spp_options.hpp"
#include "ommgps/gnss/spp_solution.hpp"

namespace ommgps::pipeline {

struct SppRunOptions {
  std::string observations;             // RINEX observation file (plain, gzip or Hatanaka)
  std::vector<std::string> navigation;  // RINEX navigation files; their records are merged
  gnss::SppOptions spp;                 // the solver's options (mask, systems, validation)
  std::string dtm;                      // terrain raster for height aiding; empty: no height row
  std::string dtm_crs;                  // CRS the DTM is queried in, e.g. "EPSG:27700" (with dtm)
  double geoid_m = 0.0;             // m, undulation N added to DTM heights (0: ellipsoidal DTM) [R]
  double antenna_height_m = 0.0;    // m, antenna above the DTM surface [R]
  double sigma_h_m = 3.0;           // m, sigma of the height aid (ALGORITHMS.md 7.8) [R]
  double apriori_max_age_s = 60.0;  // s, an older unaided a priori is not trusted [R]
};

// Called once per epoch in file order, failed epochs included (solution.ok() false, the
// status says why). Return false to stop the run.
using SppEpochCallback =
    std::function<bool(const GpsTime& time, const gnss::SppSolution& solution)>;

struct SppRunSummary {
  long epochs = 0;  // epochs solved or not, passed to the callback
  long solved = 0;  // of those, solution.ok()
  bool cancelled = false;
  // Inputs that fit only in part, e.g. navigation data covering some of the epochs.
  std::vector<std::string> warnings;
};

class SppRun {
 public:
  // Reads the navigation files, opens the DTM and the observation header. InputError naming
  // the file for every unreadable input; InputError when no navigation file is given, and
  // where observations and navigation do not fit together (gnss::CoverageWatch).
  explicit SppRun(const SppRunOptions& options);
  ~SppRun();
  SppRun(const SppRun&) = delete;
  SppRun& operator=(const SppRun&) = delete;

  // Solves the remaining epochs. InputError on a malformed observation line, or when no
  // epoch lay in the navigation coverage.
  SppRunSummary run(const SppEpochCallback& on_epoch);

  // Header, defects and epochs read so far of the observation file.
  const gnss::RinexObservationReader& observations() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ommgps::pipeline
