#pragma once
// What one epoch gives the engine: code observations (RINEX mode) or a position computed
// elsewhere (GPS-derived coordinates mode), and the odometer distance at the epoch.

#include <optional>

#include "ommgps/gnss/observation.hpp"
#include "ommgps/gnss/position_fix.hpp"

namespace ommgps::engine {

struct EpochInput {
  GpsTime time;
  const gnss::ObservationEpoch* observations = nullptr;  // RINEX mode
  const gnss::PositionFix* fix = nullptr;                // GPS-derived coordinates mode
  // Cleaned cumulative odometer distance at `time` (after wrap and reset handling and
  // interpolation onto the epoch), m; nullopt where the odometer has no reading.
  std::optional<double> odometer_m;
};

// Values no reader delivers but an API caller might, refused before they reach PROJ: an
// InputError naming the epoch for a non-finite odometer distance or fix.
void checkEpochInput(const EpochInput& in);

}  // namespace ommgps::engine
