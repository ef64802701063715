#pragma once
// What the engine returns for one epoch: the output position on the route and everything
// that led to it (Raw, Cor, Ref, Ref', each criterion, the calibration), so that a user can
// see why an epoch was accepted or rejected.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ommgps/engine/engine_parameters.hpp"
#include "ommgps/geo/route.hpp"
#include "ommgps/gnss/observation.hpp"
#include "ommgps/matching/cdop.hpp"
#include "ommgps/matching/criteria.hpp"
#include "ommgps/odometer/odometer_calibration.hpp"

namespace ommgps::engine {

// Where this epoch's position comes from (the paper's GPS / odometer epoch counts).
enum class PositionSource {
  gps,       // accepted by the map-matching criteria
  odometer,  // walked along the route by the calibrated odometer distance
  none,      // no position yet (before the first accepted epoch)
};
std::string_view sourceName(PositionSource s);

struct RawFix {
  Vec3 ecef = Vec3::Zero();
  Vec2 en = Vec2::Zero();      // route CRS, m
  double h_ellipsoidal = 0.0;  // m
  int nsat = -1;               // -1 where a given fix does not say
  double pdop = NAN, hdop = NAN;
  bool height_aided = false;
  double centreline_distance_m = NAN;  // D_L
  bool within_gate = false;            // D_L <= gate_dist_m; outside, the Raw is not used
  std::vector<gnss::SatId> satellites;
  // m, horizontal distance from the smoothed position at its time: how far off this fix
  // is thought to be (the paper's purpose); set by the trip runner once known.
  std::optional<double> estimated_error_m;
};

// What an estimator that carries a covariance knows of its own state at an epoch (the tight
// estimator); NaN and -1 in the paper's loop, which has none.
struct EstimateState {
  double sigma_along_m = NAN;  // m, 1 sigma of the chainage
  double bound95_m = NAN;      // m, radius holding the true position with 95 % probability
  double speed_mps = NAN;      // m/s, along the route
  double odo_scale = NAN;      // odometer scale factor (the paper's C)
  double clock_bias_m = NAN;   // m, c * receiver clock of the first system used
  int nsat_used = -1;          // satellites whose measurements entered the update
};

// One satellite's part in an epoch's solution.
struct SatelliteResidual {
  gnss::SatId sat;
  double elevation_deg = NAN, azimuth_deg = NAN;
  double residual_m = NAN;  // m, pseudorange post-fit residual
  double weight = NAN;      // robust weight in [0, 1]: 1 full, near 0 an outlier voted down
  bool used = false;        // entered the solution (false: masked, gated or excluded)
};

struct EpochSolution {
  GpsTime time;
  EstimatorKind estimator = EstimatorKind::paper;  // tight: the paper's fields stay empty
  PositionSource source = PositionSource::none;
  std::optional<geo::RoutePosition> position;  // Out, on the route line R
  std::optional<double> height_m;              // ground height at Out (DTM, orthometric)
  bool end_of_route = false;                   // the odometer walk ran off an end

  bool accepted = false;
  matching::RejectReason reject = matching::RejectReason::no_raw;
  std::string no_raw_reason;  // why there is no usable Raw (SPP status, gate), if none

  std::optional<RawFix> raw;
  std::optional<Vec2> cor;                         // Raw with the virtual-DGPS corrections
  bool cor_corrected = false;                      // false: Cor = Raw (no usable corrections)
  std::optional<geo::Snap> ref;                    // Cor snapped onto R (step 5a)
  std::optional<geo::RoutePosition> ref_adjusted;  // Ref' after the long-track step
  double longtrack_shift_m = 0.0;

  matching::CriteriaResult criteria;
  double cdop = INFINITY;
  std::optional<double> cdop_sigma0;  // m
  Vec2 cdop_bias = Vec2::Zero();      // the window's error vector b, m

  std::optional<double> dd_m;  // odometer distance since the previous epoch, m
  std::optional<double> dD_m;  // GPS distance of the calibration sample, m
  odometer::CalibrationStep calibration;

  EstimateState estimate;
  std::vector<SatelliteResidual> satellites;  // the epoch's pseudoranges, used or not
};

}  // namespace ommgps::engine
