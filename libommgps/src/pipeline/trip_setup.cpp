#include "ommgps/pipeline/trip_setup.hpp"

#include "ommgps/core/input_error.hpp"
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
  }
}

TripSetup::~TripSetup() = default;

engine::TripContext TripSetup::context() const {
  return {*centreline_, *route_, *frames_, terrain_.get(), navigation_.get()};
}

}  // namespace ommgps::pipeline
