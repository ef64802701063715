#include "ommgps/odometer/odometer_counter.hpp"

#include <cmath>
#include <string>

#include "ommgps/core/input_error.hpp"

namespace ommgps::odometer {

CounterEvents& CounterEvents::operator|=(const CounterEvents& o) {
  wrap = wrap || o.wrap;
  reset = reset || o.reset;
  reversed = reversed || o.reversed;
  return *this;
}

OdometerCounter::OdometerCounter(const OdometerCounterParams& p) : p_(p) {
  const auto require = [](bool ok, const std::string& problem) {
    if (!ok) throw InputError("odometer counter parameters", problem);
  };
  require(std::isfinite(p.metres_per_count) && p.metres_per_count > 0.0,
          "metres_per_count must be > 0");
  require(std::isfinite(p.modulus_counts) && p.modulus_counts >= 0.0,
          "modulus_counts must be >= 0 (0: no wrap)");
  require(p.wrap_min_drop_fraction > 0.0 && p.wrap_min_drop_fraction < 1.0,
          "wrap_min_drop_fraction must be in (0, 1)");
  require(p.reset_near_zero_m >= 0.0 && p.reset_min_drop_m >= 0.0,
          "reset_near_zero_m and reset_min_drop_m must be >= 0");
}

CounterStep OdometerCounter::next(double reading) {
  const std::size_t index = index_++;
  const bool wraps = p_.modulus_counts > 0.0;
  if (!std::isfinite(reading) || (wraps && !(reading >= 0.0 && reading < p_.modulus_counts))) {
    const std::string range =
        wraps ? " in [0, " + std::to_string(p_.modulus_counts) + ")" : std::string();
    throw InputError(
        "odometer reading " + std::to_string(index),
        "expected a finite cumulative reading" + range + ", got " + std::to_string(reading));
  }
  CounterStep s;
  if (!have_last_) {
    have_last_ = true;
    last_ = reading;
    return s;
  }
  const double step = stepCounts(reading, s.events);
  counts_.wraps += s.events.wrap;
  counts_.resets += s.events.reset;
  counts_.reversals += s.events.reversed;
  // A clamped reversal keeps the highest reading as baseline, so jitter around a standstill
  // adds no distance and travel after a real reversal counts only past the old maximum.
  if (!(s.events.reversed && !p_.allow_reverse)) last_ = reading;
  s.valid = true;
  s.dd_m = step * p_.metres_per_count;
  distance_m_ += s.dd_m;
  return s;
}

// Wrap is tested before reset: a counter near its top that restarts from 0 is
// indistinguishable from a roll-over, and roll-overs are the common case.
double OdometerCounter::stepCounts(double reading, CounterEvents& ev) const {
  const double step = reading - last_;
  if (p_.modulus_counts > 0.0 && step < -p_.wrap_min_drop_fraction * p_.modulus_counts) {
    ev.wrap = true;
    return step + p_.modulus_counts;
  }
  if (step >= 0.0) return step;
  const double mpc = p_.metres_per_count;
  if (reading * mpc <= p_.reset_near_zero_m && -step * mpc >= p_.reset_min_drop_m) {
    ev.reset = true;
    return reading;  // the restarted counter has counted from 0 since the reset
  }
  ev.reversed = true;
  return p_.allow_reverse ? step : 0.0;
}

}  // namespace ommgps::odometer
