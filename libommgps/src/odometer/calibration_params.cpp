#include "ommgps/odometer/calibration_params.hpp"

#include <cmath>
#include <string>

#include "ommgps/core/input_error.hpp"

namespace ommgps::odometer {
namespace {

void require(bool ok, const std::string& problem) {
  if (!ok) throw InputError("odometer calibration parameters", problem);
}

bool finite(double v) {
  return std::isfinite(v);
}

}  // namespace

void validate(const OdometerCalibrationParams& p) {
  const bool literal = p.fifo_mode == FifoMode::paper_literal;
  require(p.k >= (literal ? 1 : 0),
          "k must be >= 0 (>= 1 for paper_literal), got " + std::to_string(p.k));
  require(p.l >= 0, "l must be >= 0, got " + std::to_string(p.l));
  require(finite(p.gamma) && p.gamma > 0.0 && p.gamma <= 1.0,
          "gamma must be in (0, 1], got " + std::to_string(p.gamma));
  require(finite(p.rho) && p.rho > 0.0 && p.rho < 1.0,
          "rho must be in (0, 1), got " + std::to_string(p.rho));
  require(finite(p.c_init) && p.c_init > 0.0,
          "c_init must be > 0, got " + std::to_string(p.c_init));
  require(p.resync_every >= 1, "resync_every must be >= 1");
  require(p.reset_after_outage_epochs >= 1, "reset_after_outage_epochs must be >= 1");
  require(finite(p.eps_sum2_m2) && p.eps_sum2_m2 > 0.0, "eps_sum2_m2 must be > 0");
  require(!p.clamp_factor || (finite(p.c_min) && finite(p.c_max) && p.c_min < p.c_max),
          "c_min must be below c_max");
  require(finite(p.gate_abs_m) && p.gate_abs_m >= 0.0 && finite(p.gate_rel) && p.gate_rel >= 0.0,
          "gate_abs_m and gate_rel must be >= 0");
  require(finite(p.min_sample_dd_m) && p.min_sample_dd_m >= 0.0, "min_sample_dd_m must be >= 0");
}

}  // namespace ommgps::odometer
