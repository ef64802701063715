#pragma once
// The epochs of a trip, streamed in time order from the files: the GNSS epochs (RINEX
// observations or fixes) merged with the odometer readings, so that an odometer reading
// far from any GNSS epoch (an outage) is still an epoch: the vehicle is always positioned. The
// odometer is cleaned (wrap, reset, reversal) in reading order and interpolated onto GNSS
// epochs that fall between readings.

#include <memory>
#include <optional>
#include <string>

#include "ommgps/core/defect_tally.hpp"
#include "ommgps/engine/epoch_input.hpp"
#include "ommgps/gnss/rinex_observation_reader.hpp"
#include "ommgps/io/fix_source.hpp"
#include "ommgps/io/odometer_csv_reader.hpp"
#include "ommgps/odometer/odometer_counter.hpp"

namespace ommgps::pipeline {

struct TripStreams {
  std::string observations;  // RINEX observation file, or empty
  std::string fixes;         // fixes file (see fix_source.hpp), or empty
  std::string fix_time_field = "time";
  std::string odometer;            // odometer CSV, or empty
  double pulses_per_metre = 0.0;   // for a `count` odometer; 0: from odo_m_per_count
  double odo_time_offset_s = 0.0;  // s, io::RunParameters::odo_time_offset_s
  double odo_merge_s = 0.5;        // s, io::RunParameters::odo_merge_s
  odometer::OdometerCounterParams counter;
};

class TripEpochSource {
 public:
  // InputError for a missing or unreadable file, a `count` odometer without a pulse rate.
  explicit TripEpochSource(const TripStreams& streams);
  ~TripEpochSource();

  // The next epoch; pointers inside stay valid until the next call. False at the end.
  bool next(engine::EpochInput& epoch);

  const odometer::CounterEventCounts& odometerEvents() const;
  // Everything skipped or repaired, by input, for the run report.
  DefectTally defects() const;
  const gnss::RinexObservationReader* observationReader() const;
  // How far through the trip the epochs given out are (0 to 1): the share of the odometer
  // file read, since its readings span the trip and it is plain text of known size (a
  // compressed RINEX file's position says little). Nullopt without an odometer.
  std::optional<double> fractionRead() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ommgps::pipeline
