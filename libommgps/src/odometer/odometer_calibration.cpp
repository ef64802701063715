#include "ommgps/odometer/odometer_calibration.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "ommgps/core/input_error.hpp"

namespace ommgps::odometer {

std::string_view branchName(CalibrationBranch b) {
  switch (b) {
    case CalibrationBranch::gps_not_runin:
      return "gps_not_runin";
    case CalibrationBranch::gps_runin_j_lt_k:
      return "gps_runin_j_lt_k";
    case CalibrationBranch::gps_runin_j_ge_k:
      return "gps_runin_j_ge_k";
    case CalibrationBranch::odo_only:
      return "odo_only";
  }
  return "unknown";
}

double blendFactor(int j, double rho, double ct, double c_global) {
  const double w = std::pow(rho, j);
  return (1.0 - w) * ct + w * c_global;
}

namespace {

OdometerCalibrationParams validated(const OdometerCalibrationParams& p) {
  validate(p);
  return p;
}

}  // namespace

OdometerCalibration::OdometerCalibration(const OdometerCalibrationParams& p)
    : p_(validated(p)), window_(p_), global_(p_.c_init, p_.eps_sum2_m2), c_hold_(p_.c_init) {}

CalibrationStep OdometerCalibration::update(const std::optional<CalibrationSample>& sample) {
  if (sample && !(std::isfinite(sample->dD) && std::isfinite(sample->dd))) {
    throw InputError("odometer calibration sample",
                     "dD and dd must be finite, got dD=" + std::to_string(sample->dD) +
                         " dd=" + std::to_string(sample->dd));
  }
  if (!sample || !passesGuards(*sample)) {
    ++epochs_without_sample_;
    prev_had_sample_ = false;
    CalibrationStep s;
    s.factor = c_hold_;
    s.sample_rejected = sample.has_value();
    return finish(s);
  }
  const bool reset = restartsRunIn();
  if (reset) restartRunIn();
  epochs_without_sample_ = 0;
  prev_had_sample_ = seen_sample_ = true;
  CalibrationStep s = j_ < p_.l ? runIn(*sample) : steady(*sample);
  s.reset = reset;
  return finish(s);
}

// The optional guards of ALGORITHMS.md 4.6; both are off by default.
bool OdometerCalibration::passesGuards(const CalibrationSample& x) const {
  if (p_.min_sample_dd_m > 0.0 && x.dd < p_.min_sample_dd_m) return false;
  if (!p_.outlier_gate) return true;
  return std::abs(x.dD - c_hold_ * x.dd) <= std::max(p_.gate_abs_m, p_.gate_rel * x.dd);
}

// Algorithm 6 "if GPS just became available then reset" is tested before "during run-in"
// (documented choice, G17): a return of GPS starts a new run-in, as the paper's 2.2.4 ("GPS
// data recently online") and 2.3.1 ("each time the GPS signal was available the stack was
// reset") describe. Nesting the test inside the run-in branch, as the printed layout does,
// would skip the reset whenever an earlier run-in had completed. 6m never resets [P], except
// after the optional long outage.
bool OdometerCalibration::restartsRunIn() const {
  if (!seen_sample_) return false;  // the first run-in starts, nothing to forget
  if (p_.algorithm == CalibrationAlgorithm::alg6 && !prev_had_sample_) return true;
  return epochs_without_sample_ >= p_.reset_after_outage_epochs;
}

// Forgets C_t with its window ("effectively forgetting the value of C_t prior to GPS signal
// cut-out" [P]); the global C is ongoing and kept.
void OdometerCalibration::restartRunIn() {
  window_.clear();
  ct_.reset();
  j_ = 0;
}

// Division guard of 4.3: a window without motion keeps the previous C_t.
void OdometerCalibration::refreshCt() {
  if (const auto r = window_.ratio(p_.eps_sum2_m2)) ct_ = *r;
}

CalibrationStep OdometerCalibration::steady(const CalibrationSample& x) {
  window_.push(x);
  refreshCt();
  global_.update(x);
  CalibrationStep s;
  s.branch = CalibrationBranch::gps_not_runin;
  s.factor = c_hold_ = ct_.value_or(c_hold_);
  s.return_gps = p_.algorithm == CalibrationAlgorithm::alg6;
  return s;
}

CalibrationStep OdometerCalibration::runIn(const CalibrationSample& x) {
  CalibrationStep s;
  if (j_ < p_.k) {
    // The position uses the current C before this sample updates anything [P order].
    s.branch = CalibrationBranch::gps_runin_j_lt_k;
    s.factor = global_.value();
    window_.push(x);  // eq. (8): the window is never full here, so nothing is dropped
    if (p_.global_update_in_early_runin) global_.update(x);
  } else {
    s.branch = CalibrationBranch::gps_runin_j_ge_k;
    window_.push(x);
    global_.update(x);
    refreshCt();
    const int j_blend = p_.blend_j_origin == BlendOrigin::runin_start ? j_ : j_ - p_.k;
    s.c0 = ct_ ? blendFactor(j_blend, p_.rho, *ct_, global_.value()) : global_.value();
    s.factor = *s.c0;
  }
  c_hold_ = ct_.value_or(s.factor);
  ++j_;
  return s;
}

CalibrationStep OdometerCalibration::finish(CalibrationStep s) const {
  if (p_.clamp_factor) s.factor = std::clamp(s.factor, p_.c_min, p_.c_max);
  s.ct = ct_;
  s.c_global = global_.value();
  s.j = j_;
  s.n = global_.n();
  return s;
}

}  // namespace ommgps::odometer
