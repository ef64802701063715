#pragma once
// The trip the engine targets run on: an L-shaped 1.2 km route in British National Grid
// (the engine tests' route), its centre-line and the offset line 5 m to the left.

#include "ommgps/engine/paper/ommgps_engine.hpp"
#include "ommgps/geo/polyline.hpp"

namespace ommgps::fuzz {

struct RouteContext {
  geo::Frames frames{"EPSG:27700"};
  geo::Polyline centre{{529000.0, 181000.0}, {529000.0, 181600.0}, {529600.0, 181600.0}};
  geo::Route centreline{centre};
  geo::Route route{geo::offsetLeft(centre, 5.0)};

  engine::TripContext trip() const { return {centreline, route, frames}; }
};

// Built once per process: PROJ set-up is slow next to one fuzz input.
inline const RouteContext& routeContext() {
  static const RouteContext c;
  return c;
}

}  // namespace ommgps::fuzz
