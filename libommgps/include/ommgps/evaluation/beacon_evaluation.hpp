#pragma once
// Accuracy at the beacons (paper section 4, Tables 2 and 3; ALGORITHMS.md 6): OMMGPS's
// position at each detection time, linearly interpolated between the epochs around it,
// against the beacon's normal intersect with the offset line; the same for the raw GPS
// fixes as the "GPS only" baseline; and the trip statistics with the cut-off rule.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ommgps/evaluation/evaluation_params.hpp"
#include "ommgps/evaluation/track_epoch.hpp"

namespace ommgps::evaluation {

struct Beacon {
  std::string id;
  GpsTime t;                    // detection time (beacon_time_offset_s is added to it)
  Vec2 truth = Vec2::Zero();    // B_b: the beacon's foot point on the offset line R, m
  double chainage_m = 0.0;      // s_b, chainage of B_b on R, m
  std::optional<Vec2> tangent;  // unit route direction at B_b, for the cross-track error
};

enum class EstimateSource { gps_anchored, odometer, mixed };  // of the epochs used
enum class GpsOnlyMethod { none, interpolated, nearest };

struct BeaconError {
  std::string id;
  GpsTime t;  // detection time in GPST
  // OMMGPS; absent ("no estimate") when an epoch around t is missing.
  std::optional<Vec2> estimate;
  double error_m = ErrorStatistics::kNaN;  // |P - B|, 2D
  double along_m = ErrorStatistics::kNaN;  // s(P) - s_b, positive ahead of the beacon
  std::optional<double> cross_m;           // tangent x (P - B), positive left of travel
  EstimateSource source = EstimateSource::mixed;
  // GPS only: Raw interpolated when both epochs around t have one, else the nearest Raw
  // within gps_only_max_gap_s, else none ("no GPS").
  GpsOnlyMethod gps_method = GpsOnlyMethod::none;
  std::optional<Vec2> gps_estimate;
  double gps_error_m = ErrorStatistics::kNaN;
};

struct BeaconReport {
  std::vector<BeaconError> beacons;  // input order
  ErrorStatistics ommgps;            // over the beacons with an estimate
  CutoffResult ommgps_cutoff;        // the same after the cut-off rule
  ErrorStatistics gps_only;          // over the beacons with GPS
  std::size_t no_estimate = 0;
  std::size_t no_gps = 0;
  std::size_t from_gps = 0, from_odometer = 0, from_mixed = 0;  // sources of the estimates
};

// The evaluation as the epochs stream by: the beacons are known up front, so only the last
// epoch of each series is kept and a beacon is settled as soon as an epoch after its time
// arrives. Memory is flat in the number of epochs.
class BeaconEvaluator {
 public:
  // Beacons in any order (the report keeps it); InputError for a tangent that is not a unit.
  BeaconEvaluator(std::vector<Beacon> beacons, EvaluationParams p);

  // Beacon i's foot point, chainage and tangent (its id and time stay), any time before
  // finish(): the estimates depend only on the detection times, so a caller may locate the
  // beacons on the route as the track passes them (runTrip).
  void locate(std::size_t i, const Beacon& located);

  // Each series in time order (InputError otherwise); the two series are independent.
  void addTrack(const TrackEpoch& epoch);
  void addRaw(const RawFix& fix);

  // Settles the beacons after the last epochs and computes the errors and statistics; call
  // it once.
  BeaconReport finish();

 private:
  template <class Record>
  struct Series {
    explicit Series(std::string name) : what(std::move(name)) {}
    std::string what;             // for the error message
    std::optional<Record> last;   // the latest record: the "before" of pending beacons
    std::size_t count = 0;        // records so far
    std::size_t next_beacon = 0;  // into order_: the first not yet settled
  };
  template <class Record>
  using Settle = void (BeaconEvaluator::*)(std::size_t, const Record*, const Record*);
  template <class Record>
  void add(Series<Record>& s, const Record* incoming, Settle<Record> settle);
  void settleTrack(std::size_t b, const TrackEpoch* before, const TrackEpoch* after);
  void settleRaw(std::size_t b, const RawFix* before, const RawFix* after);
  void measure(std::size_t b);  // the errors of the settled estimates against the beacon

  std::vector<Beacon> beacons_;
  EvaluationParams p_;
  std::vector<BeaconError> errors_;  // as beacons_, filled as the series pass them
  std::vector<double> chainage_m_;   // as beacons_: the estimate's chainage, m
  std::vector<std::size_t> order_;   // beacon indices by detection time
  Series<TrackEpoch> track_{"output track"};
  Series<RawFix> raw_{"raw fixes"};
};

// The same over whole series: track and raw must be time-ordered (InputError otherwise).
BeaconReport evaluateBeacons(const std::vector<TrackEpoch>& track, const std::vector<RawFix>& raw,
                             const std::vector<Beacon>& beacons, const EvaluationParams& p);

}  // namespace ommgps::evaluation
