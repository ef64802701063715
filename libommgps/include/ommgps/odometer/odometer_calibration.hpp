#pragma once
// The event-driven calibration of the odometer correction factor (paper section 2.3,
// Algorithms 6 and 6m; ALGORITHMS.md 4.5, normative). Called once per epoch, after the
// map-matching acceptance decision; it says which factor f_t the odometer walk of this
// epoch uses. No I/O and no route knowledge: plain numbers in, plain numbers out.

#include <optional>
#include <string_view>

#include "ommgps/odometer/calibration_params.hpp"
#include "ommgps/odometer/calibration_window.hpp"
#include "ommgps/odometer/global_factor.hpp"

namespace ommgps::odometer {

enum class CalibrationBranch {
  gps_not_runin,     // sample, run-in over: f_t = C_t
  gps_runin_j_lt_k,  // sample, first k run-in samples: f_t = global C, window rebuilt (eq. 8)
  gps_runin_j_ge_k,  // sample, k <= j < l: f_t = C^0 = rho^j C + (1 - rho^j) C_t
  odo_only,          // no sample: f_t = the factor held from the last sample
};
std::string_view branchName(CalibrationBranch b);  // the enumerator's name, stable

struct CalibrationStep {
  double factor = 1.0;  // f_t: multiply this epoch's odometer increment dd by it
  CalibrationBranch branch = CalibrationBranch::odo_only;
  bool return_gps = false;       // Algorithm 6 on gps_not_runin: output Ref', not Odo [P]
  std::optional<double> ct;      // C_t, once Algorithm 3 has produced one
  double c_global = 1.0;         // C (C_init before the first global update)
  std::optional<double> c0;      // C^0, on gps_runin_j_ge_k epochs only
  int j = 0;                     // run-in samples so far (stops at l)
  long n = 1;                    // Algorithm 4 counter: global updates so far + 1
  bool reset = false;            // the run-in restarted (FIFO, sums and j cleared) this epoch
  bool sample_rejected = false;  // a sample was given but a guard dropped it (odo_only then)
};

// Algorithm 5 with the lost "-" restored (G13).
double blendFactor(int j, double rho, double ct, double c_global);

class OdometerCalibration {
 public:
  // Throws InputError when a parameter is out of range.
  explicit OdometerCalibration(const OdometerCalibrationParams& p);

  // One epoch. sample: present iff this and the previous epoch were accepted and dd is valid
  // (ALGORITHMS.md 2.4 step 3); absent for an odometer-only epoch. Throws InputError on a
  // non-finite sample.
  CalibrationStep update(const std::optional<CalibrationSample>& sample);

  const CalibrationWindow& window() const { return window_; }
  const GlobalFactor& global() const { return global_; }
  const OdometerCalibrationParams& params() const { return p_; }

 private:
  bool passesGuards(const CalibrationSample& x) const;
  bool restartsRunIn() const;
  void restartRunIn();
  void refreshCt();
  CalibrationStep steady(const CalibrationSample& x);
  CalibrationStep runIn(const CalibrationSample& x);
  CalibrationStep finish(CalibrationStep s) const;

  OdometerCalibrationParams p_;
  CalibrationWindow window_;
  GlobalFactor global_;
  std::optional<double> ct_;
  double c_hold_;  // factor for odometer-only epochs: the last C_t, else the last factor used
  int j_ = 0;
  bool prev_had_sample_ = false;
  bool seen_sample_ = false;
  long epochs_without_sample_ = 0;
};

}  // namespace ommgps::odometer
