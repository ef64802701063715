#pragma once
// Cumulative odometer readings (metres, or pulse counts) to per-reading distance increments
// dd (ALGORITHMS.md 2.4 step 0): counter wrap-around, counter resets mid-trip and readings
// going backwards are detected, corrected, flagged and counted, never passed on silently.

#include <cstddef>

namespace ommgps::odometer {

// The odometer input settings, documented once here (ALGORITHMS.md 1.2, 2.4, 8).
struct OdometerCounterParams {
  double metres_per_count = 1.0;  // odo_m_per_count: metres per reading unit (1: metres) [R]
  // Counter modulus in reading units (65536 for a 16-bit, 4294967296 for a 32-bit pulse
  // counter); 0 = the counter never wraps [R].
  double modulus_counts = 0.0;
  double wrap_min_drop_fraction =
      0.5;  // a drop of more than this fraction of the modulus is a wrap [R]
  double reset_near_zero_m = 10.0;  // a reset lands at most this far above 0, m [R]
  double reset_min_drop_m = 100.0;  // and drops at least this far, m (smaller drops: backwards) [R]
  bool allow_reverse = false;       // odo_allow_reverse: keep negative increments [R]
  double max_interp_gap_s = 2.0;    // readings farther apart are not interpolated across (gap) [R]
};

// What happened between the previous reading and this one.
struct CounterEvents {
  bool wrap = false;      // the counter rolled over its modulus; the step was unwrapped
  bool reset = false;     // the counter restarted from 0; the step counts from 0
  bool reversed = false;  // the reading went backwards (clamped to 0 unless allow_reverse)
  CounterEvents& operator|=(const CounterEvents& o);
};

// Totals over a trip, for the run report.
struct CounterEventCounts {
  long wraps = 0;
  long resets = 0;
  long reversals = 0;
};

struct CounterStep {
  bool valid = false;  // false for the first reading: there is no increment yet
  double dd_m = 0.0;   // distance since the previous reading, m
  CounterEvents events;
};

class OdometerCounter {
 public:
  // Throws InputError for a negative modulus, metres_per_count <= 0 or a wrap fraction
  // outside (0, 1).
  explicit OdometerCounter(const OdometerCounterParams& p);

  // Feeds the next cumulative reading. Throws InputError (naming the reading's 0-based index)
  // for a non-finite reading or one outside [0, modulus).
  CounterStep next(double reading);

  double distance() const { return distance_m_; }  // cleaned cumulative distance, m
  const CounterEventCounts& counts() const { return counts_; }

 private:
  double stepCounts(double reading, CounterEvents& ev) const;

  OdometerCounterParams p_;
  std::size_t index_ = 0;
  bool have_last_ = false;
  double last_ = 0.0;  // baseline in reading units: the highest reading while clamping reversals
  double distance_m_ = 0.0;
  CounterEventCounts counts_;
};

}  // namespace ommgps::odometer
