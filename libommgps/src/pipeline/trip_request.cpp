#include "ommgps/pipeline/trip_request.hpp"

namespace ommgps::pipeline {

TripSetupOptions setupOptions(const RouteRequest& r) {
  TripSetupOptions o;
  o.route = r.route;
  o.route_options.layer = r.layer;
  o.route_options.shape_id = r.shape_id;
  o.route_options.reverse = r.reverse;
  o.route_options.crs = r.crs;
  o.dtm = r.dtm;
  if (!r.geoid.empty()) o.frames.geoid = geo::GeoidModel::parse(r.geoid);
  o.frames.search_paths = r.proj_paths;
  o.navigation = r.navigation;
  return o;
}

io::RunParameters runParameters(const std::string& config,
                                const std::vector<std::string>& assignments) {
  io::RunParameters p;
  const io::ParameterRegistry registry;
  if (!config.empty()) registry.applyConfig(p, config);
  for (const auto& a : assignments) registry.assign(p, a);
  return p;
}

}  // namespace ommgps::pipeline
