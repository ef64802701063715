#include "ommgps/odometer/epoch_increments.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "ommgps/core/input_error.hpp"

namespace ommgps::odometer {
namespace {

constexpr double kSameTimeS = 1e-9;  // epoch and reading times closer than this coincide

template <class T, class TimeOf>
void requireIncreasing(const std::vector<T>& items, TimeOf time_of, const std::string& what) {
  for (std::size_t i = 1; i < items.size(); ++i) {
    if (!(time_of(items[i]) > time_of(items[i - 1]))) {
      throw InputError(what + " " + std::to_string(i), "times must increase strictly, got " +
                                                           time_of(items[i]).iso() + " after " +
                                                           time_of(items[i - 1]).iso());
    }
  }
}

struct CleanedReadings {
  const std::vector<OdometerReading>& raw;
  std::vector<double> distance_m;  // cleaned cumulative distance at each reading
  std::vector<CounterEvents> events;
};

// The cleaned distance at t, interpolated between the readings around it.
std::optional<double> distanceAt(const CleanedReadings& c, const GpsTime& t, double max_gap_s,
                                 bool& interpolated) {
  const auto& r = c.raw;
  const auto after = std::upper_bound(
      r.begin(), r.end(), t, [](const GpsTime& x, const OdometerReading& y) { return x < y.t; });
  const std::size_t i = static_cast<std::size_t>(after - r.begin());
  if (i > 0 && std::abs(t - r[i - 1].t) <= kSameTimeS) return c.distance_m[i - 1];
  if (i < r.size() && std::abs(r[i].t - t) <= kSameTimeS) return c.distance_m[i];
  if (i == 0 || i == r.size()) return std::nullopt;
  const double span = r[i].t - r[i - 1].t;
  if (span > max_gap_s) return std::nullopt;
  interpolated = true;
  const double f = (t - r[i - 1].t) / span;
  return c.distance_m[i - 1] + f * (c.distance_m[i] - c.distance_m[i - 1]);
}

}  // namespace

EpochIncrements incrementsAtEpochs(const std::vector<OdometerReading>& readings,
                                   const std::vector<GpsTime>& epochs,
                                   const OdometerCounterParams& p) {
  requireIncreasing(
      readings, [](const OdometerReading& r) { return r.t; }, "odometer reading");
  requireIncreasing(
      epochs, [](const GpsTime& t) { return t; }, "epoch");
  OdometerCounter counter(p);
  CleanedReadings cleaned{readings, {}, {}};
  for (const OdometerReading& r : readings) {
    cleaned.events.push_back(counter.next(r.value).events);
    cleaned.distance_m.push_back(counter.distance());
  }
  EpochIncrements out;
  out.counts = counter.counts();
  std::size_t next_reading = 0;
  std::optional<double> prev_distance;
  bool missed = false;
  for (const GpsTime& t : epochs) {
    EpochIncrement e;
    e.t = t;
    while (next_reading < readings.size() && readings[next_reading].t - t <= kSameTimeS) {
      e.events |= cleaned.events[next_reading++];
    }
    e.cumulative_m = distanceAt(cleaned, t, p.max_interp_gap_s, e.interpolated);
    out.counts.interpolated += e.interpolated;
    if (!e.cumulative_m) {
      ++out.counts.gaps;
      missed = true;
    } else {
      if (prev_distance) e.dd_m = *e.cumulative_m - *prev_distance;
      e.after_gap = e.dd_m && missed;
      missed = false;
      prev_distance = e.cumulative_m;
    }
    out.epochs.push_back(e);
  }
  return out;
}

}  // namespace ommgps::odometer
