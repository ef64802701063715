#pragma once
// Reading the route centre-line: a line layer of any vector format OGR reads, or a GTFS
// shape (gtfs_shapes.hpp), brought into one projected CRS in travel order.

#include <string>
#include <vector>

#include "ommgps/geo/polyline.hpp"

namespace ommgps::io {

struct RouteSourceOptions {
  std::string layer;     // layer name; empty = the only (or first) line layer of the file
  std::string where;     // optional OGR attribute filter, e.g. "route_id = '73'"
  std::string shape_id;  // GTFS feed (folder or .zip): its shapes.txt line; empty: its only one
  bool reverse = false;  // travel against the digitised direction
  // Projected CRS of the route (anything PROJ reads); empty = the layer's own CRS.
  // "utm" picks the WGS84 UTM zone of the route's centroid. A geographic layer CRS without
  // one of these is refused, naming the UTM zone to use. A layer without a CRS is taken to
  // be in this one.
  std::string crs;
};

struct RouteLine {
  geo::Polyline vertices;   // m, in `crs`, travel order
  std::string crs;          // WKT of the route CRS
  std::string crs_name;     // e.g. "OSGB36 / British National Grid"
  std::string description;  // what was read: "layer 'route' of x.geojson, 1 feature(s), 2 part(s)"
  std::string shape_id;     // GTFS: the shape read (the feed's only one where none was named)
  std::vector<std::string> notes;  // CRS picked, parts reversed, gaps bridged: tell the user
  double max_gap_m = 0.0;          // largest gap bridged between parts
};

// Throws InputError naming the file, layer and feature for: an unreadable file, an unknown
// layer (listing those there are), no features, a non-line geometry, an empty line, a layer
// without CRS (unless crs is given), a geographic CRS without crs, or an unknown CRS.
RouteLine readRouteLine(const std::string& path, const RouteSourceOptions& options);

}  // namespace ommgps::io
