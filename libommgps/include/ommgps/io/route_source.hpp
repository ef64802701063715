#pragma once
// Reading the route centre-line: a line layer of any vector format OGR reads, or a GTFS
// shape (gtfs_shapes.hpp), brought into one projected CRS in travel order.

#include <optional>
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
  // m, 1 sigma as route_sigma_m: the error of the line itself as the layer declares it, the
  // largest of its features' accuracy_m field (kRouteAccuracyField) where any has one, as a
  // surveyed line's metadata gives it; none: the line does not say (GTFS, most maps).
  std::optional<double> accuracy_m;
};

inline constexpr const char* kRouteAccuracyField = "accuracy_m";

// Takes one feature's accuracy_m into `accuracy_m`: the larger of it and what is there.
// Throws InputError naming `feature` for a value that is not a distance (negative, NaN,
// infinite).
void addRouteAccuracy(std::optional<double>& accuracy_m, double value, const std::string& feature);
// The same for a value held as text (a GeoJSON string, a CSV column): the whole text must
// be a number, else InputError naming `feature`.
void addRouteAccuracyText(std::optional<double>& accuracy_m, const std::string& text,
                          const std::string& feature);

// Throws InputError naming the file, layer and feature for: an unreadable file, an unknown
// layer (listing those there are), no features, a non-line geometry, an empty line, a layer
// without CRS (unless crs is given), a geographic CRS without crs, or an unknown CRS.
RouteLine readRouteLine(const std::string& path, const RouteSourceOptions& options);

}  // namespace ommgps::io
