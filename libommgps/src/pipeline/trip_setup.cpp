#include "ommgps/pipeline/trip_setup.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ommgps/core/input_error.hpp"
#include "ommgps/geo/crs_transform.hpp"
#include "ommgps/geo/polyline.hpp"
#include "ommgps/gnss/rinex_navigation_reader.hpp"

namespace ommgps::pipeline {

TripSetup::TripSetup(const TripSetupOptions& o, const geo::RouteParameters& rp)
    : TripSetup(io::readRouteLine(o.route, o.route_options), o, rp) {}

TripSetup::TripSetup(io::RouteLine line, const TripSetupOptions& o, const geo::RouteParameters& rp)
    : line_(std::move(line)), frames_(std::make_unique<geo::Frames>(line_.crs, o.frames)) {
  notes_ = line_.notes;
  notes_.push_back("route: " + line_.description + ", CRS " + line_.crs_name);
  notes_.push_back("geoid: " + frames_->geoidDescription());
  for (const auto& w : frames_->warnings()) notes_.push_back("warning: " + w);
  if (!o.dtm.empty()) {
    geo::TerrainOptions to;
    to.search_paths = o.frames.search_paths;
    terrain_ = std::make_unique<geo::Terrain>(o.dtm, line_.crs, to);
  }
  const auto build = [&](geo::Polyline vertices) {
    return terrain_ && o.use_3d_distance ? std::make_unique<geo::Route>(geo::Route::withTerrain(
                                               std::move(vertices), *terrain_))
                                         : std::make_unique<geo::Route>(std::move(vertices));
  };
  try {
    centreline_ = build(line_.vertices);
    route_ = build(geo::offsetLeft(line_.vertices, rp.offset_m, rp.offset));
  } catch (const std::invalid_argument& e) {
    throw InputError(line_.description, std::string("unusable route line: ") + e.what());
  }
  if (terrain_ && route_->segmentsWithout3d() > 0) {
    notes_.push_back("warning: the DTM " + o.dtm + " misses heights on " +
                     std::to_string(route_->segmentsWithout3d()) + " of " +
                     std::to_string(route_->segmentCount()) +
                     " route segments; their 2D length is used");
  }
  if (!o.navigation.empty()) {
    gnss::RinexNavigationReader reader;
    for (const auto& nav : o.navigation) reader.read(nav);
    if (!reader.defects().empty())
      notes_.push_back("navigation: skipped " + reader.defects().summary());
    navigation_ = std::make_unique<gnss::NavigationStore>(reader.data());
    navigation_files_ = o.navigation;
  }
}

TripSetup::~TripSetup() = default;

namespace {

std::string place(const Geodetic& g) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.5f, %.5f", g.lat * kRadToDeg, g.lon * kRadToDeg);
  return std::string("the receiver's first fix (lat, lon ") + buf + ")";
}

std::string metres(double m) {
  char buf[32];
  std::snprintf(buf, sizeof buf, m >= 10000.0 ? "%.0f km" : "%.0f m", m >= 10000.0 ? m / 1000 : m);
  return buf;
}

bool inside(const std::array<double, 4>& area, double lon, double lat) {
  const auto [west, south, east, north] = area;
  const bool in_lon = west <= east ? lon >= west && lon <= east : lon >= west || lon <= east;
  return in_lon && lat >= south && lat <= north;
}

}  // namespace

std::vector<std::string> TripSetup::firstFixWarnings(const Vec3& ecef, const Vec2& en,
                                                     double max_route_distance_m) const {
  std::vector<std::string> out;
  const Geodetic g = ecefToGeodetic(ecef);
  const double to_route = centreline_->snap(en).distance;
  if (to_route > max_route_distance_m) {
    out.push_back("the route " + line_.description + " is " + metres(to_route) + " from " +
                  place(g) + ", more than first_fix_max_route_distance_m " +
                  metres(max_route_distance_m));
  }
  if (terrain_ && !terrain_->height(en)) {
    double nearest = INFINITY;
    const auto& heights = route_->heights();
    for (std::size_t i = 0; i < heights.size(); ++i) {
      if (heights[i]) nearest = std::min(nearest, (route_->vertices()[i] - en).norm());
    }
    out.push_back("the DTM " + terrain_->path() + " has no height at " + place(g) +
                  (std::isfinite(nearest)
                       ? "; the nearest route vertex it covers is " + metres(nearest) + " away"
                       : "; it covers no route vertex"));
  }
  const auto area = geo::describeCrs(line_.crs).area_of_use;
  if (area && !inside(*area, g.lon * kRadToDeg, g.lat * kRadToDeg)) {
    char box[96];
    std::snprintf(box, sizeof box, "lon %.2f to %.2f, lat %.2f to %.2f", (*area)[0], (*area)[2],
                  (*area)[1], (*area)[3]);
    out.push_back(place(g) + " lies outside the area of use of the route CRS " + line_.crs_name +
                  " (" + box + ")");
  }
  return out;
}

engine::TripContext TripSetup::context() const {
  return {*centreline_, *route_, *frames_, terrain_.get(), navigation_.get()};
}

namespace {

bool routeSaysItsAccuracy(const io::RunParameters& params, const io::RouteLine& line) {
  return params.route_sigma_from_route && line.accuracy_m.has_value() &&
         params.engine.estimator == engine::EstimatorKind::tight;
}

}  // namespace

io::RunParameters withRouteAccuracy(io::RunParameters params, const io::RouteLine& line) {
  if (routeSaysItsAccuracy(params, line)) params.engine.tight.route_sigma_m = *line.accuracy_m;
  return params;
}

std::string routeAccuracyNote(const io::RunParameters& params, const io::RouteLine& line) {
  if (!routeSaysItsAccuracy(params, line)) return "";
  char text[200];
  std::snprintf(text, sizeof text,
                "route: its %s field gives the line's own error, %g m (1 sigma), for "
                "route_sigma_m (%g m without it; route_sigma_from_route=false keeps that)",
                io::kRouteAccuracyField, *line.accuracy_m, params.engine.tight.route_sigma_m);
  return text;
}

}  // namespace ommgps::pipeline
