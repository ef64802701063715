#pragma once
// Time look-ups shared by the evaluations, which follow series of records in time order:
// the order check, and where a time falls between the two records around it.

#include <cmath>
#include <cstddef>
#include <optional>
#include <string>

#include "ommgps/core/gps_time.hpp"
#include "ommgps/core/input_error.hpp"

namespace ommgps::evaluation {

constexpr double kSameTimeS = 1e-6;  // times closer than this are the same epoch

// InputError unless record `index` of `what` (at t) comes after the one before it.
inline void requireAfter(const GpsTime& previous, const GpsTime& t, const std::string& what,
                         std::size_t index) {
  if (!(t - previous > kSameTimeS)) {
    throw InputError(what + " record " + std::to_string(index),
                     "times must increase, got " + t.iso() + " after " + previous.iso());
  }
}

// Where t falls between its neighbours in a series, `before` the last time at or before t
// and `after` the first after it (null at an end of the series): 0 at `before`, 1 at
// `after`, linearly between; none where a neighbour is missing or they are more than
// max_span_s apart (the epoch interval: farther apart means an epoch between is missing).
inline std::optional<double> fractionBetween(const GpsTime* before, const GpsTime* after,
                                             const GpsTime& t, double max_span_s) {
  if (before && std::abs(t - *before) <= kSameTimeS) return 0.0;
  if (after && std::abs(*after - t) <= kSameTimeS) return 1.0;
  if (!before || !after) return std::nullopt;
  const double span = *after - *before;
  if (span > max_span_s + kSameTimeS) return std::nullopt;
  return (t - *before) / span;
}

}  // namespace ommgps::evaluation
