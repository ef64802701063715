#pragma once
// A GTFS shape (shapes.txt) as a polyline: from a feed folder or a .zip (GDAL /vsizip/),
// points of one shape_id ordered by shape_pt_sequence. GTFS is WGS84 longitude/latitude.

#include <optional>
#include <string>
#include <vector>

#include "ommgps/geo/polyline.hpp"

namespace ommgps::io {

struct GtfsShape {
  std::string shape_id;
  geo::Polyline lonlat;                              // degrees, travel order
  std::vector<std::optional<double>> dist_traveled;  // shape_dist_traveled (feed units)
};

// Throws InputError naming shapes.txt (and the line) for a missing feed or file, missing
// columns, bad numbers, duplicate sequence numbers, fewer than 2 points, or an unknown
// shape_id (listing some that exist). An empty shape_id is the feed's only shape; with more,
// it throws, listing them.
GtfsShape readGtfsShape(const std::string& feed, const std::string& shape_id);

// A feed folder or zip holding shapes.txt, or shapes.txt itself.
bool isGtfsFeed(const std::string& path);

// The shapes.txt path GDAL can open for a feed folder or zip ("/vsizip/feed.zip/shapes.txt").
std::string gtfsShapesPath(const std::string& feed);

}  // namespace ommgps::io
