#pragma once
// Every tunable number of the odometer correction factor C (paper section 2.2, Algorithms
// 3-6m; ALGORITHMS.md 4 and 8). Documented here once; the other odometer headers refer here.

#include <limits>

namespace ommgps::odometer {

// Which overview of events drives the calibration (paper Appendix A/B).
enum class CalibrationAlgorithm {
  alg6m,  // no reset when GPS returns, Out is always the odometer position [P]
  alg6,   // run-in restarts whenever GPS returns; Out = GPS when not in run-in [P]
};

// How the moving window drops old samples (ALGORITHMS.md G7, G8).
enum class FifoMode {
  consistent,     // holds the k+1 newest samples (lags 0..k); the (k+2)-th push pops the oldest
  paper_literal,  // eq. (6) as printed: holds k samples; the (k+1)-th push pops x_{t-k} and
                  // subtracts gamma^(k+1) x_{t-k}, leaving a decaying residue (for comparison)
};

// How sum1 and sum2 are evaluated after each update (ALGORITHMS.md 4.3 "Numerics").
// paper_literal has no closed form, so it is always recursive.
enum class SumEval {
  direct,     // from the FIFO content every update: at most k+1 terms, no drift
  recursive,  // eq. (6), re-synchronised from the FIFO every resync_every updates
};

// What j counts from when C^0 = rho^j C + (1 - rho^j) C_t is formed (Algorithm 5).
enum class BlendOrigin {
  runin_start,  // j = samples since the run-in started (literal) [P]
  after_k,      // j - k: the blend starts from the pure global C [R]
};

struct OdometerCalibrationParams {
  CalibrationAlgorithm algorithm = CalibrationAlgorithm::alg6m;  // [P] 6m tuned best
  int k = 10;           // window lags 0..k ("stack size"), samples [P]
  int l = 10;           // run-in length, calibration samples (l >= k in the paper) [P]
  double gamma = 0.8;   // c: weight of lag m is gamma^m, 0 < gamma <= 1 [P]
  double rho = 0.8;     // q: run-in blend rate, 0 < rho < 1; no effect when k = l [R] G19
  double c_init = 1.0;  // C before the first global update (nominal odometer scale) [R] G20
  FifoMode fifo_mode = FifoMode::consistent;  // [R] G7
  SumEval sum_eval = SumEval::direct;         // [R] 4.3
  long resync_every = 1000;  // recursive sums are recomputed from the FIFO every M updates [R]
  bool global_update_in_early_runin = false;  // also update global C while j < k [P literal: no]
  BlendOrigin blend_j_origin = BlendOrigin::runin_start;  // [P literal]
  // Consecutive epochs without a calibration sample after which the next sample restarts the
  // run-in (FIFO, sums and j cleared). Counted in epochs (1 s each at the paper's rate), not
  // seconds, so the calibration needs no clock. The default never resets: faithful 6m [P]/[R].
  long reset_after_outage_epochs = std::numeric_limits<long>::max();
  double eps_sum2_m2 = 1e-6;  // sum2 (and gsum2) below this keeps the previous factor, m^2 [R]
  // Robustness guards (ALGORITHMS.md 4.6) [R]. The paper states none; the clamp and the
  // stationary-sample rule are on by default because a window of samples taken while the bus
  // creeps (dd of a few quantisation steps against metres of GPS noise) otherwise yields
  // factors far from 1, even negative, that walk the bus backwards.
  bool clamp_factor = true;   // clamp the returned factor f_t into [c_min, c_max]
  double c_min = 0.8;         // lower clamp bound, dimensionless [R]
  double c_max = 1.2;         // upper clamp bound, dimensionless [R]
  bool outlier_gate = false;  // drop a sample with |dD - C_hold dd| > max(gate_abs_m, gate_rel dd)
  double gate_abs_m = 2.0;    // absolute part of the outlier gate, m [R]
  double gate_rel = 0.3;      // relative part of the outlier gate, fraction of dd [R]
  double min_sample_dd_m = 0.2;  // drop samples with dd below this (stationary), m; 0 = off [R]
};

// Throws InputError naming the offending parameter when a value is out of its range.
void validate(const OdometerCalibrationParams& p);

}  // namespace ommgps::odometer
