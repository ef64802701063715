#pragma once
// Time look-ups shared by the evaluations: the pair of epochs around a time, and the epoch
// nearest to it, in a series of records with a GpsTime member t, ordered by time.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "ommgps/core/gps_time.hpp"
#include "ommgps/core/input_error.hpp"

namespace ommgps::evaluation {

constexpr double kSameTimeS = 1e-6;  // times closer than this are the same epoch

// Linear interpolation weight: value = (1 - fraction) s[before] + fraction s[after].
struct Bracket {
  std::size_t before = 0;
  std::size_t after = 0;  // == before when t is an epoch of the series
  double fraction = 0.0;
};

// InputError unless record `index` of `what` (at t) comes after the one before it.
inline void requireAfter(const GpsTime& previous, const GpsTime& t, const std::string& what,
                         std::size_t index) {
  if (!(t - previous > kSameTimeS)) {
    throw InputError(what + " record " + std::to_string(index),
                     "times must increase, got " + t.iso() + " after " + previous.iso());
  }
}

template <class Record>
void requireTimeOrdered(const std::vector<Record>& s, const std::string& what) {
  for (std::size_t i = 1; i < s.size(); ++i) requireAfter(s[i - 1].t, s[i].t, what, i);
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

// The epochs around t, if both exist and are at most max_span_s apart.
template <class Record>
std::optional<Bracket> bracketAt(const std::vector<Record>& s, const GpsTime& t,
                                 double max_span_s) {
  const auto it = std::upper_bound(s.begin(), s.end(), t,
                                   [](const GpsTime& x, const Record& r) { return x < r.t; });
  const std::size_t i = static_cast<std::size_t>(it - s.begin());
  const auto f = fractionBetween(i > 0 ? &s[i - 1].t : nullptr, i < s.size() ? &s[i].t : nullptr, t,
                                 max_span_s);
  if (!f) return std::nullopt;
  if (*f == 0.0) return Bracket{i - 1, i - 1, 0.0};
  if (*f == 1.0) return Bracket{i, i, 0.0};
  return Bracket{i - 1, i, *f};
}

// The record nearest to t, if within max_distance_s.
template <class Record>
std::optional<std::size_t> nearestTo(const std::vector<Record>& s, const GpsTime& t,
                                     double max_distance_s) {
  std::optional<std::size_t> best;
  const auto it = std::lower_bound(s.begin(), s.end(), t,
                                   [](const Record& r, const GpsTime& x) { return r.t < x; });
  const std::size_t i = static_cast<std::size_t>(it - s.begin());
  for (std::size_t j = i > 0 ? i - 1 : 0; j <= i && j < s.size(); ++j) {  // both neighbours
    if (std::abs(s[j].t - t) > max_distance_s + kSameTimeS) continue;
    if (!best || std::abs(s[j].t - t) < std::abs(s[*best].t - t)) best = j;
  }
  return best;
}

}  // namespace ommgps::evaluation
