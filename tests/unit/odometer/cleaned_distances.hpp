#pragma once
// Raw cumulative readings cleaned by an OdometerCounter and resampled onto epochs by an
// OdometerResampler, streamed the way pipeline::TripEpochSource does it.

#include <cstddef>
#include <optional>
#include <vector>

#include "ommgps/odometer/odometer_counter.hpp"
#include "ommgps/odometer/odometer_resampler.hpp"

namespace ommgps::test {

struct RawReading {
  GpsTime t;
  double value = 0.0;  // cumulative reading in counter units
};

struct CleanedDistances {
  std::vector<std::optional<double>> at_epoch_m;  // one per epoch, same order
  odometer::CounterEventCounts counts;
};

// epochs in increasing time.
inline CleanedDistances cleanedDistancesAt(const std::vector<RawReading>& readings,
                                           const std::vector<GpsTime>& epochs,
                                           const odometer::OdometerCounterParams& p = {}) {
  odometer::OdometerCounter counter(p);
  odometer::OdometerResampler resampler(p.max_interp_gap_s);
  std::size_t next = 0;
  const auto feed = [&] {
    counter.next(readings[next].value);
    resampler.add({readings[next++].t, counter.distance()});
  };
  CleanedDistances out;
  for (const GpsTime& t : epochs) {
    while (next < readings.size() && !resampler.reaches(t)) feed();
    out.at_epoch_m.push_back(resampler.distanceAt(t));
  }
  while (next < readings.size()) feed();  // the counts cover every reading
  out.counts = counter.counts();
  return out;
}

}  // namespace ommgps::test
