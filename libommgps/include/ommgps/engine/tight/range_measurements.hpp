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
//
// And, for each satellite whose carrier arc runs on from the previous GNSS epoch (no loss of
// lock), the time-differenced carrier phase, its ambiguity cancelled (ALGORITHMS.md 12):
//
//   L - L' = |x_sat - p(s)| - |x_sat' - p(s')| + c0 - c0',
//   rows d/ds = -e't, d/ds' = e''t', d/dc0 = 1, d/dc0' = -1,
//
// primes at the previous epoch, whose chainage and first clock the filter keeps as clones;
// L = lambda phi + c dt_sv + I - T. One receiver oscillator drives every system's carrier.

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <string>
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
  // The robust loss's scale: sigma_m without the C/N0 factor. A weak signal keeps the small
  // weight its C/N0 gives, but a residual of many code sigmas still marks it a reflection.
  double scale_m = 0.0;
  bool has_rate = false;
  double range_rate_mps = 0.0;  // -lambda D + c dt_sv'
  double sigma_rate_mps = 0.0;
  AzEl azel;  // at the epoch's reference position
};

// One time-differenced carrier phase.
struct CarrierStep {
  int range = 0;                          // index of the satellite's range at this epoch
  Vec3 previous_position = Vec3::Zero();  // m, ECEF at the previous epoch's transmission
  double step_m = 0.0;                    // L - L'
  double sigma_m = 0.0;                   // phase noise part
};

class RangeMeasurements {
 public:
  // The clock of each system (QZSS shares GPS's): index in `clocks`.
  RangeMeasurements(const std::vector<gnss::System>& clocks, const TightParameters& params,
                    const gnss::MeasurementModel& model);

  // The epoch's measurements from the candidates and their models at the reference position
  // (MeasurementModel::evaluateAll, index for index); correlation: the variance factor for
  // errors that persist over epochs (>= 1).
  void build(const gnss::ObservationEpoch& epoch, const std::vector<gnss::SppCandidate>& sats,
             const std::vector<gnss::SppSatellite>& models, double correlation);
  const std::vector<RangeMeasurement>& ranges() const { return ranges_; }
  int rateCount() const;
  // This epoch's carrier steps are not used: the state's clones are not the previous
  // epoch's (the filter has just started or moved).
  void dropCarrierSteps() { steps_.clear(); }

  // Pseudorange rows first, one per range in order, then one range-rate row per range that
  // has one, then one row per carrier step.
  void linearise(const RouteCurve& curve, const Eigen::VectorXd& x, Linearisation& out) const;
  // The state's clocks set to each system's weighted median pseudorange residual at x, the
  // drift to the median range-rate residual, and the chainage and clock steps to what the
  // carrier steps agree on: a start the robust update cannot mistake a clock jump, or a
  // prediction metres off, for outliers from.
  Eigen::VectorXd withProfiledClocks(const RouteCurve& curve, Eigen::VectorXd x) const;
  // The robust negative log-likelihood of chainage s, each system's clock profiled out.
  double searchCost(const RouteCurve& curve, double s) const;

 private:
  // The carrier of satellite r's selected signal at the last GNSS epoch.
  struct Carrier {
    gnss::SatId sat;
    std::array<char, 3> code;  // e.g. "L1C"
    double carrier_m = 0.0;
    Vec3 position = Vec3::Zero();
    double rate_mps = NAN;  // its range rate from Doppler, NaN without
  };

  double routeSigma2(const Vec3& los, const RouteCurve::Point& p) const;
  void addCarrier(const gnss::SatObservation& obs, const std::string& code,
                  const gnss::SppCandidate& c, const gnss::SppSatellite& u, double weak,
                  std::vector<Carrier>& now);
  double stepSigma(const CarrierStep& c, const Vec3& los, const RouteCurve::Point& p) const;
  // range_rows false: the carrier step rows alone, all that carrierStepStart reads (each
  // range and line of sight is still computed: the steps take them).
  void linearise(const RouteCurve& curve, const Eigen::VectorXd& x, bool range_rows,
                 Linearisation& out) const;
  Eigen::Vector2d carrierStepStart(const Linearisation& m) const;

  std::vector<int> clock_of_system_;  // by System letter
  const TightParameters& p_;
  const gnss::MeasurementModel& model_;
  std::vector<RangeMeasurement> ranges_;
  std::vector<CarrierStep> steps_;
  std::vector<Carrier> carriers_;       // of the last GNSS epoch
  std::vector<Carrier> next_carriers_;  // build()'s buffer for this epoch's, swapped in
  GpsTime carriers_time_;
  double step_dt_ = 0.0;  // s, since the last GNSS epoch
  int clocks_ = 0;
};

}  // namespace ommgps::engine
