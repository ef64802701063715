#pragma once
// The route line as an agency publishes it (a GTFS shape, an OSM way): the centre-line the
// bus drives beside, with a lateral error that wanders smoothly along it, a Gauss-Markov
// process of sigma published_error_m over published_error_length_m. The simulated trip's
// route file is this line, so that the estimators meet a map that is off by metres, as
// real ones are, while the truth stays the line the bus drove.

#include "ommgps/io/route_source.hpp"
#include "ommgps/simulation/random.hpp"
#include "ommgps/simulation/scenario.hpp"

namespace ommgps::sim {

// m, at most this far apart the published line's vertices carry their own lateral error.
inline constexpr double kPublishedVertexSpacing_m = 5.0;

// The centre-line itself where published_error_m is 0. Its accuracy_m is published_error_m,
// the line's error as its publisher states it (the route file's accuracy_m field).
io::RouteLine publishedRoute(const io::RouteLine& centre, const TripGeometry& g, Rng rng);

}  // namespace ommgps::sim
