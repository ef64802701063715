#pragma once
// Odometer readings that are not on the GNSS epochs, or are missing at some, resampled onto
// the epochs (ALGORITHMS.md 1.2): the cleaned cumulative distance is linearly interpolated
// between the readings around each epoch. Streamed: readings are fed in time order and only
// the two newest are kept, so the epochs must be asked in time order too.

#include <optional>

#include "ommgps/core/gps_time.hpp"

namespace ommgps::odometer {

struct CleanedReading {
  GpsTime t;                // GPST (after odo_time_offset_s)
  double distance_m = 0.0;  // cleaned cumulative distance (OdometerCounter::distance), m
};

class OdometerResampler {
 public:
  // max_interp_gap_s: OdometerCounterParams::max_interp_gap_s.
  explicit OdometerResampler(double max_interp_gap_s);

  // Feeds the next reading. Throws InputError unless it is later than the previous one.
  void add(const CleanedReading& r);

  // True once a reading at or after t (within 1e-9 s) has been fed: distanceAt(t) then has
  // the readings it needs.
  bool reaches(const GpsTime& t) const;

  // The distance at t: a reading's own when t is within 1e-9 s of it, else interpolated
  // between the two newest readings when t lies between them and they are at most
  // max_interp_gap_s apart. nullopt in a gap, before the first reading, after the newest
  // one, and for a t older than the two newest readings.
  std::optional<double> distanceAt(const GpsTime& t) const;

 private:
  double max_gap_s_;
  std::optional<CleanedReading> older_, newest_;
};

}  // namespace ommgps::odometer
