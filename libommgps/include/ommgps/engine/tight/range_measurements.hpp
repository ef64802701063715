#pragma once
// One epoch's GNSS measurements as the route-constrained estimator uses them (ALGORITHMS.md
// 12): every pseudorange of the selected systems above the mask, corrected by the shared
// measurement model (gnss/measurement_model.hpp), and its Doppler as a range rate, each
// with its sigma; the rows they give at a state, and the robust cost of a chainage with the
// clocks profiled out, for the search.
//
//   pseudorange  rho = |x_sat - p(s)| + Sagnac + c dt_g,       rows d/ds = -e't, d/dc_g = 1
//   range rate   rho' = e'(v_sat - t ds/dt) + Sagnac' + c dt',  rows d/dv = -e't, d/dd = 1
//
// e the unit vector from the receiver to the satellite, t the route's tangent at s.

#include <Eigen/Core>
#include <vector>

#include "ommgps/core/geodesy.hpp"
#include "ommgps/engine/tight/route_curve.hpp"
#include "ommgps/engine/tight/route_filter.hpp"
#include "ommgps/engine/tight/tight_parameters.hpp"
#include "ommgps/gnss/measurement_model.hpp"

namespace ommgps::engine {

struct RangeMeasurement {
  gnss::SatId sat;
  int clock = 0;                 // index of its system's clock among the state's clocks
  Vec3 position = Vec3::Zero();  // m, ECEF at transmission
  Vec3 velocity = Vec3::Zero();  // m/s
  double pseudorange_m = 0.0;    // model-corrected: P + c dt_sv - I - T
  double sigma_m = 0.0;          // before the route's own error
  bool has_rate = false;
  double range_rate_mps = 0.0;  // -lambda D + c dt_sv'
  double sigma_rate_mps = 0.0;
  AzEl azel;  // at the epoch's reference position
};

class RangeMeasurements {
 public:
  // The clock of each system (QZSS shares GPS's): index in `clocks`.
  RangeMeasurements(const std::vector<gnss::System>& clocks, const TightParameters& params,
                    const gnss::MeasurementModel& model);

  // The epoch's measurements, models evaluated at `reference` (ECEF, m); correlation: the
  // variance factor for errors that persist over epochs (>= 1).
  void build(const gnss::ObservationEpoch& epoch, const std::vector<gnss::SppCandidate>& sats,
             const Vec3& reference, double correlation);
  const std::vector<RangeMeasurement>& ranges() const { return ranges_; }
  int rateCount() const;

  // Pseudorange rows first, one per range in order, then one range-rate row per range that
  // has one.
  void linearise(const RouteCurve& curve, const Eigen::VectorXd& x, Linearisation& out) const;
  // The state's clocks set to each system's weighted median pseudorange residual at x, and
  // the drift to the median range-rate residual: a start the robust update cannot mistake a
  // clock jump for outliers from.
  Eigen::VectorXd withProfiledClocks(const RouteCurve& curve, Eigen::VectorXd x) const;
  // The robust negative log-likelihood of chainage s, each system's clock profiled out.
  double searchCost(const RouteCurve& curve, double s) const;

 private:
  double routeSigma2(const Vec3& los, const RouteCurve::Point& p) const;

  std::vector<int> clock_of_system_;  // by System letter
  const TightParameters& p_;
  const gnss::MeasurementModel& model_;
  std::vector<RangeMeasurement> ranges_;
  int clocks_ = 0;
};

}  // namespace ommgps::engine
