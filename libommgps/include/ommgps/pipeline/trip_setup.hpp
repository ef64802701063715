#pragma once
// What a trip needs before its first epoch, loaded from files: the route centre-line and its
// offset line with DTM heights, the DTM, the frames of the route CRS, and the broadcast
// navigation data. Owns them for the engine's TripContext.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ommgps/engine/paper/ommgps_engine.hpp"
#include "ommgps/geo/frames.hpp"
#include "ommgps/geo/route.hpp"
#include "ommgps/geo/terrain.hpp"
#include "ommgps/gnss/navigation_store.hpp"
#include "ommgps/io/route_source.hpp"
#include "ommgps/io/run_parameters.hpp"

namespace ommgps::pipeline {

struct TripSetupOptions {
  std::string route;  // any line layer OGR reads, or a GTFS feed
  io::RouteSourceOptions route_options;
  std::string dtm;                      // optional raster; without it heights are unknown
  std::vector<std::string> navigation;  // RINEX navigation files (RINEX mode)
  geo::FramesOptions frames;
  bool use_3d_distance = true;  // DTM heights on the route line (Algorithm 2) [P]
};

class TripSetup {
 public:
  // InputError naming the file and problem for every unreadable or unsuitable input.
  TripSetup(const TripSetupOptions& options, const geo::RouteParameters& route_params);
  // The same for a route line read elsewhere (e.g. a QGIS layer selection); options.route
  // and options.route_options are not used.
  TripSetup(io::RouteLine line, const TripSetupOptions& options,
            const geo::RouteParameters& route_params);
  ~TripSetup();

  engine::TripContext context() const;
  const geo::Route& centreline() const { return *centreline_; }
  const geo::Route& route() const { return *route_; }  // the offset line R
  const geo::Frames& frames() const { return *frames_; }
  const geo::Terrain* terrain() const { return terrain_.get(); }
  // The DTM's height at en (route CRS); none without a DTM or off it.
  std::optional<double> groundHeight(const Vec2& en) const {
    return terrain_ ? terrain_->height(en) : std::nullopt;
  }
  const gnss::NavigationStore* navigation() const { return navigation_.get(); }
  const std::vector<std::string>& navigationFiles() const { return navigation_files_; }
  const io::RouteLine& routeLine() const { return line_; }
  // Warnings where the receiver's first fix (ECEF, and en in the route CRS) does not fit
  // the setup: the route farther than max_route_distance_m, the DTM without a height there
  // (with its distance to the nearest route vertex the DTM covers), the fix outside the
  // route CRS's area of use. Each names both sides and the distance.
  std::vector<std::string> firstFixWarnings(const Vec3& ecef, const Vec2& en,
                                            double max_route_distance_m) const;
  // What the user should know: CRS picked, geoid used, fallbacks, DTM coverage, nav defects.
  const std::vector<std::string>& notes() const { return notes_; }

 private:
  io::RouteLine line_;
  std::unique_ptr<geo::Frames> frames_;
  std::unique_ptr<geo::Terrain> terrain_;
  std::unique_ptr<geo::Route> centreline_, route_;
  std::unique_ptr<gnss::NavigationStore> navigation_;
  std::vector<std::string> navigation_files_;
  std::vector<std::string> notes_;
};

// The parameters a trip on `line` runs with: route_sigma_m its own accuracy_m where it has
// one and route_sigma_from_route is on; and the note that says so, empty where it does not.
io::RunParameters withRouteAccuracy(io::RunParameters params, const io::RouteLine& line);
std::string routeAccuracyNote(const io::RunParameters& params, const io::RouteLine& line);

}  // namespace ommgps::pipeline
