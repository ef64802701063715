// libommgps first: Qt's `signals` keyword macro would rewrite a gnss member of that name.
#include "ommgps/core/input_error.hpp"
#include "ommgps/evaluation/track_geometry.hpp"
#include "ommgps/io/beacon_locator.hpp"
#include "ommgps/pipeline/trip_setup.hpp"

#include "processing/beacon_location.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <memory>

namespace ommgps::plugin {

namespace {

// The route line as the track draws it: its positions, in time order, without repeats
// (a stopped bus), with their chainage along R.
struct TrackLine {
  std::unique_ptr<geo::Route> line;
  std::vector<double> chainage;     // R's chainage at each vertex
  std::vector<std::size_t> vertex;  // the line's vertex of each track epoch
};

TrackLine trackLine(const std::vector<evaluation::TrackEpoch>& track) {
  TrackLine t;
  geo::Polyline points;
  for (const auto& e : track) {
    if (points.empty() || (e.en - points.back()).norm() > 1e-6) {
      points.push_back(e.en);
      t.chainage.push_back(e.chainage_m);
    }
    t.vertex.push_back(points.size() - 1);
  }
  if (points.size() < 2) throw InputError("positions", "the vehicle never moved");
  t.line = std::make_unique<geo::Route>(points);
  return t;
}

}  // namespace

std::vector<evaluation::Beacon> onRoute(Detections d, io::RouteLine route,
                                        const std::vector<evaluation::TrackEpoch>& track,
                                        const geo::RouteParameters& rp) {
  const pipeline::TripSetup setup(std::move(route), pipeline::TripSetupOptions{}, rp);
  io::BeaconLocator locator(std::move(d.beacons), d.source);
  for (const auto& e : track) locator.add(e);
  return locator.locate(setup.route(), rp);
}

std::vector<evaluation::Beacon> onTrackLine(const Detections& d,
                                            const std::vector<evaluation::TrackEpoch>& track,
                                            const geo::RouteParameters& rp) {
  const TrackLine line = trackLine(track);
  const auto within = [&](const io::BeaconDetection& b) {
    return !(b.time < track.front().t) && !(track.back().t < b.time);
  };
  std::vector<io::BeaconDetection> inside;
  std::copy_if(d.beacons.begin(), d.beacons.end(), std::back_inserter(inside), within);
  io::BeaconLocator locator(std::move(inside), d.source);
  for (std::size_t i = 0; i < track.size(); ++i) {
    evaluation::TrackEpoch e = track[i];
    e.chainage_m = line.line->chainage2d(line.vertex[i]);  // along the track line
    locator.add(e);
  }
  const std::vector<evaluation::Beacon> located = locator.locate(*line.line, rp);
  std::vector<evaluation::Beacon> out;
  auto next = located.begin();
  for (const auto& b : d.beacons) {
    if (!within(b)) {
      out.push_back({b.id, b.time, b.position, std::nan(""), std::nullopt});
      continue;
    }
    evaluation::Beacon on_line = *next++;
    const geo::RoutePosition at = line.line->atChainage2d(on_line.chainage_m);
    on_line.chainage_m =
        evaluation::lerp(line.chainage[at.segment], line.chainage[at.segment + 1], at.u);
    out.push_back(std::move(on_line));
  }
  return out;
}

}  // namespace ommgps::plugin
