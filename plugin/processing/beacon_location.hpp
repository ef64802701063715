#pragma once
// Where the beacons of "Evaluate accuracy at beacons" lie on the route: on R built from the
// route layer as Match trip builds it, or, without the route, on the track line of the
// positions themselves.

// libommgps first: Qt's `signals` keyword macro would rewrite a gnss member of that name.
#include "ommgps/evaluation/beacon_evaluation.hpp"
#include "ommgps/geo/route.hpp"
#include "ommgps/io/route_source.hpp"

#include <vector>

#include "processing/beacon_layers.hpp"

namespace ommgps::plugin {

// The beacons on R as Match trip builds it from the same route line (pipeline::TripSetup;
// without the DTM, whose heights change neither the foot points nor the 2D chainage),
// located as runTrip locates them.
std::vector<evaluation::Beacon> onRoute(Detections d, io::RouteLine route,
                                        const std::vector<evaluation::TrackEpoch>& track,
                                        const geo::RouteParameters& rp);

// Without the route, the track line stands for R: the detections within the track's time
// span are located on it as on R, each with R's chainage interpolated between the track
// line's vertices around its foot point (a chord at a bend). A detection outside the span has
// no OMMGPS estimate; its own point is the truth of its GPS-only error.
std::vector<evaluation::Beacon> onTrackLine(const Detections& d,
                                            const std::vector<evaluation::TrackEpoch>& track,
                                            const geo::RouteParameters& rp);

}  // namespace ommgps::plugin
