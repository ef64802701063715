#pragma once
// The beacons' truth points (ALGORITHMS.md 6): each detection's normal intersect with the
// route line, near where the output track was at its detection time, so that a route
// passing a beacon twice takes the leg the vehicle was on. The beacons are few and known up
// front; of the track, each keeps the chainage of the first epoch at or after its time as
// the epochs stream by. runTrip and the QGIS plugin's Evaluate beacons share it.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "ommgps/evaluation/beacon_evaluation.hpp"
#include "ommgps/geo/route.hpp"
#include "ommgps/io/beacon_csv_reader.hpp"

namespace ommgps::io {

class BeaconLocator {
 public:
  // source names the detections in error messages (a CSV path, a layer); each detection's
  // line is its line (or feature) there.
  BeaconLocator(std::vector<BeaconDetection> detections, std::string source);

  // The output track's epochs, in time order, with their chainage on the route given to
  // locate().
  void add(const evaluation::TrackEpoch& e);

  // The beacons with their ids and times only, for the evaluators until located.
  std::vector<evaluation::Beacon> detections() const;

  // The located beacons in input order: the foot point on `route` in the chainage window
  // around the track's chainage at the detection time, else anywhere on the route (the
  // track far off, or none at or after the time). InputError naming the source and line for
  // a beacon farther than rp.beacon_max_offset_m from the route.
  std::vector<evaluation::Beacon> locate(const geo::Route& route,
                                         const geo::RouteParameters& rp) const;

 private:
  std::string source_;
  std::vector<BeaconDetection> detections_;
  std::vector<std::optional<double>> s_pred_;  // as detections_: the track's chainage then
  std::vector<std::size_t> order_;             // detections_ by time
  std::size_t next_ = 0;                       // into order_: the first without s_pred_
};

}  // namespace ommgps::io
