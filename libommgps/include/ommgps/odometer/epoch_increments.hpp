#pragma once
// Odometer readings that are not on the GNSS epochs, or are missing at some, resampled onto
// the epochs (ALGORITHMS.md 1.2): the cleaned cumulative distance is linearly interpolated
// between the readings around each epoch, and dd is the difference between epochs.

#include <optional>
#include <vector>

#include "ommgps/core/gps_time.hpp"
#include "ommgps/odometer/odometer_counter.hpp"

namespace ommgps::odometer {

struct OdometerReading {
  GpsTime t;           // GPST (after odo_time_offset_s)
  double value = 0.0;  // cumulative reading in counter units
};

struct EpochIncrement {
  GpsTime t;
  // Distance since the previous epoch that had one, m; nullopt for the first such epoch and
  // for epochs in a gap (outside the readings, or between readings farther apart than
  // max_interp_gap_s).
  std::optional<double> dd_m;
  std::optional<double> cumulative_m;  // the cleaned distance at t, where known
  bool interpolated = false;           // t fell between two readings
  bool after_gap = false;              // dd_m spans one or more epochs without a distance
  CounterEvents events;                // of the readings in (previous epoch, t]
};

struct EpochIncrements {
  std::vector<EpochIncrement> epochs;  // one per input epoch, same order
  CounterEventCounts counts;
};

// readings and epochs must each be strictly increasing in time (InputError otherwise).
EpochIncrements incrementsAtEpochs(const std::vector<OdometerReading>& readings,
                                   const std::vector<GpsTime>& epochs,
                                   const OdometerCounterParams& p);

}  // namespace ommgps::odometer
