#pragma once
// What stays fixed for a trip, shared by every estimator: the route lines, the frames, the
// DTM and the broadcast navigation data. Estimators keep references: they must outlive them.

#include "ommgps/geo/frames.hpp"
#include "ommgps/geo/route.hpp"
#include "ommgps/geo/terrain.hpp"
#include "ommgps/gnss/navigation_store.hpp"

namespace ommgps::engine {

struct TripContext {
  const geo::Route& centreline;  // the road centre-line L (criterion 4, the gate)
  const geo::Route& route;       // the offset line R: snapping, odometer walk, output
  const geo::Frames& frames;
  const geo::Terrain* terrain = nullptr;              // DTM; nullptr: route vertex heights
  const gnss::NavigationStore* navigation = nullptr;  // RINEX mode only
};

}  // namespace ommgps::engine
