#pragma once
// Broadcast satellite states for an estimator that asks for every satellite at every epoch.
// Each record's exact state (satellite_position.hpp) is taken at nodes node_spacing_s apart
// in GPS time; between the two nodes around a transmission time, position and clock follow
// the cubic Hermite curve through their values and rates there. The curve's error is at
// most |x''''| h^4 / 384 for spacing h, and an orbit's fourth derivative is about w^4 r
// (w its angular rate in the rotating frame, r its radius): 0.13 mm for a MEO satellite at
// h = 30 s. Over a real day's records of every system the worst was 0.055 mm (GLONASS) and
// 0.04 mm (GPS). The clock polynomial is quadratic, so it is exact, and the relativistic
// term is as smooth as the orbit. One Kepler solution (several sines and an iteration), or
// one GLONASS integration, an epoch and satellite becomes one every h seconds.
//
// It keeps the two nodes of each satellite: memory stays as small as the sky. One cache a
// receiver: not thread-safe.

#include <cstdint>
#include <optional>
#include <vector>

#include "ommgps/gnss/navigation_store.hpp"
#include "ommgps/gnss/satellite_position.hpp"

namespace ommgps::gnss {

class OrbitCache {
 public:
  // Keeps references: nav and model must outlive it. node_spacing_s > 0.
  OrbitCache(const NavigationStore& nav, const SatelliteModel& model, double node_spacing_s);

  // satelliteAtTransmission(), to the curve's error: the same record, transmission time and
  // availability. Where a node has no state (a record that ends between them), the exact one.
  std::optional<SatelliteAtTransmission> atTransmission(const SatId& sat,
                                                        const GpsTime& receive_time,
                                                        double pseudorange_m);

 private:
  struct Span {
    SatId sat;
    BroadcastRecord record;
    std::int64_t node = 0;  // the first node's index: its time is node x spacing
    std::optional<SatelliteAtTransmission> first, second;
  };
  Span& spanOf(const SatId& sat);
  void moveTo(Span& span, const BroadcastRecord& record, std::int64_t node) const;
  GpsTime nodeTime(std::int64_t node) const;

  const NavigationStore& nav_;
  const SatelliteModel& model_;
  double spacing_s_;
  std::vector<Span> spans_;
};

}  // namespace ommgps::gnss
