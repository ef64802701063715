#pragma once
// Polyline operations that build a route line: joining the parts of a multi-part line in
// travel order, and the left offset line of ALGORITHMS.md section 1.3 (through GEOS).

#include <cstddef>
#include <vector>

#include "ommgps/core/geodesy.hpp"

namespace ommgps::geo {

using Polyline = std::vector<Vec2>;

struct JoinedLine {
  Polyline vertices;
  std::size_t parts = 0;
  std::size_t reversed_parts = 0;  // parts that had to be flipped to follow the travel order
  double max_gap_m = 0.0;          // largest distance bridged between consecutive parts
};

// Chains the parts greedily from the first one: at each step the remaining part with an end
// nearest to either end of the chain is attached there, flipped as needed. The first part's
// digitised direction defines the travel direction; `reverse` flips the result. Empty parts
// are ignored; coincident joints are merged.
JoinedLine joinInTravelOrder(const std::vector<Polyline>& parts, bool reverse = false);

struct OffsetOptions {
  double miter_limit = 4.0;   // mitre joins longer than this x offset become bevels [R] §1.3
  int quadrant_segments = 8;  // GEOS arc resolution where a join is rounded
};

// The line at `left_m` to the left of travel (negative: right), in travel order, without
// the inside-corner loops a naive per-segment offset makes. Throws std::invalid_argument
// when fewer than 2 distinct vertices are given or GEOS returns nothing.
Polyline offsetLeft(const Polyline& line, double left_m, const OffsetOptions& options = {});

double length2d(const Polyline& line);

}  // namespace ommgps::geo
