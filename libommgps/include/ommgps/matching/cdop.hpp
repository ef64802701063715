#pragma once
// The map-matched position-error vector and its Correction Dilution of Precision (CDOP),
// ALGORITHMS.md 3 (a reconstruction [R]: the derivation of Blewitt & Taylor 2002 was not
// reachable). Each window epoch i gives one scalar observation, its signed cross-track offset
// delta_i = n_i^T (X_i - F_i) from the route, modelled as delta_i = n_i^T b + v_i for a common
// 2D bias b. The normal-matrix LS estimates b; CDOP = sqrt(tr N1^-1) is its geometry-only
// dilution: low when the road direction changes within the window, infinite on a straight.

#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "ommgps/core/geodesy.hpp"
#include "ommgps/core/gps_time.hpp"

namespace ommgps::matching {

enum class CdopWeights {
  uniform,  // w_i = sample weight
  recency,  // w_i = sample weight * recency_gamma^(t - t_i), t = newest sample's time
};

struct CdopParams {
  double window_s = 10.0;  // N: the window holds samples with t_i > t - N, s [P "previous 10"]
  CdopWeights weights = CdopWeights::uniform;  // cdop_weights [R]
  double recency_gamma = 0.8;  // decay per second of the recency weights, 0 < g <= 1 [R]
  double rank_tol = 1e-9;      // rank 1 when lambda_2 <= rank_tol * lambda_1 of N [R]
  // cdop_robust: drop the worst past outlier until none is left; on by default, since one
  // reflected fix otherwise holds criterion 3 shut for the whole window [R]
  bool robust = true;
  double robust_max_norm_resid = 3.0;  // outlier: studentised deleted residual above this [R]
  std::size_t robust_min_samples = 3;  // dropping stops at this many samples [R]
};

// One window epoch, built by the caller from its position X_i and the route.
struct CdopSample {
  GpsTime t;
  Vec2 normal;          // unit normal n_i of the route at the foot point F_i (E, N)
  double offset = 0.0;  // delta_i = n_i^T (X_i - F_i), m
  double weight = 1.0;  // a priori weight, > 0
};

struct CdopResult {
  Vec2 bias = Vec2::Zero();  // b_hat (E, N), m; minimum-norm on rank 1; 0 on rank 0
  int rank = 0;              // of N: 0 no samples, 1 along-track bias unobservable, 2 full
  int dof = 0;               // used samples - rank
  double cdop = std::numeric_limits<double>::infinity();  // sqrt(tr N1^-1); inf below rank 2
  // sqrt(1 + CDOP^2 / 2): an MDOP-like ratio, reconstruction of 3.4, auxiliary output only.
  double mdop_recon = std::numeric_limits<double>::infinity();
  // Mean resultant length of the doubled route azimuths, |sum e^(2 j alpha_i)| / N_w: 1 on a
  // straight road, 0 for directions spread evenly over 180 deg. CDOP = 2 / sqrt(N_w (1 - R2^2)).
  double direction_concentration = 1.0;
  std::optional<double> sigma0;   // sqrt(sum w r^2 / dof), m; absent while dof < 1
  std::vector<double> residuals;  // r_i = delta_i - n_i^T b_hat, window order (oldest first)
  std::vector<bool> used;         // false where the robust option dropped the sample
  double current_residual = 0.0;  // r of the newest sample, m
  // N^-1 (weighted), or the pseudo-inverse v1 v1^T / lambda_1 on rank 1: Cov(b_hat) =
  // sigma^2 cofactor.
  Eigen::Matrix2d cofactor = Eigen::Matrix2d::Zero();
  Vec2 weak_direction = Vec2::Zero();  // eigenvector of the smallest eigenvalue of N
  std::size_t used_count() const;
};

// Solves the window (oldest first; the last sample is the current epoch). Throws InputError
// for a non-unit normal, a non-positive weight, non-finite values or unordered times.
CdopResult solveCdop(const std::vector<CdopSample>& window, const CdopParams& p);

}  // namespace ommgps::matching
