#include "ommgps/matching/cdop.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "ommgps/core/input_error.hpp"

namespace ommgps::matching {
namespace {

constexpr double kUnitTolerance = 1e-6;  // |n_i| may differ from 1 by this much

void validateWindow(const std::vector<CdopSample>& window) {
  for (std::size_t i = 0; i < window.size(); ++i) {
    const CdopSample& s = window[i];
    const auto fail = [&](const std::string& problem) {
      throw InputError("CDOP sample " + std::to_string(i) + " at " + s.t.iso(), problem);
    };
    if (!s.normal.allFinite() || std::abs(s.normal.norm() - 1.0) > kUnitTolerance) {
      fail("the route normal must be a unit vector");
    }
    if (!std::isfinite(s.offset)) fail("the cross-track offset must be finite");
    if (!(std::isfinite(s.weight) && s.weight > 0.0)) fail("the weight must be > 0");
    if (i > 0 && !(s.t > window[i - 1].t)) fail("samples must be in increasing time order");
  }
}

std::vector<double> weightsOf(const std::vector<CdopSample>& window, const CdopParams& p) {
  std::vector<double> w;
  w.reserve(window.size());
  for (const CdopSample& s : window) {
    const double age_s = window.back().t - s.t;
    w.push_back(p.weights == CdopWeights::recency ? s.weight * std::pow(p.recency_gamma, age_s)
                                                  : s.weight);
  }
  return w;
}

constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

// The samples a fit uses: used[i], except `skip` (the one a deleted residual leaves out).
struct Membership {
  const std::vector<bool>& used;
  std::size_t skip = kNone;
  bool operator()(std::size_t i) const { return used[i] && i != skip; }
};

// The 2x2 normal-matrix LS over the member samples (ALGORITHMS.md 3.2, 3.5): what both the
// window's fit and each deleted-residual refit need, in one pass and without allocating.
struct NormalFit {
  Eigen::Matrix2d n_w = Eigen::Matrix2d::Zero(), n_1 = Eigen::Matrix2d::Zero();
  Vec2 u = Vec2::Zero();
  std::size_t count = 0;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig;
  int rank = 0;
  Eigen::Matrix2d cofactor = Eigen::Matrix2d::Zero();
  Vec2 bias = Vec2::Zero();
  double weighted_sq = 0.0;  // sum w r^2 over the members

  NormalFit(const std::vector<CdopSample>& window, const std::vector<double>& w,
            const Membership& member, const CdopParams& p) {
    for (std::size_t i = 0; i < window.size(); ++i) {
      if (!member(i)) continue;
      const Vec2& n = window[i].normal;
      n_w += w[i] * n * n.transpose();
      n_1 += n * n.transpose();
      u += w[i] * window[i].offset * n;
      ++count;
    }
    solve(p);
    for (std::size_t i = 0; i < window.size(); ++i) {
      if (member(i)) weighted_sq += w[i] * residual(window[i]) * residual(window[i]);
    }
  }
  double residual(const CdopSample& s) const { return s.offset - s.normal.dot(bias); }
  int dof() const { return static_cast<int>(count) - rank; }
  std::optional<double> sigma0() const {
    if (dof() < 1) return std::nullopt;
    return std::sqrt(weighted_sq / dof());
  }

 private:
  void solve(const CdopParams& p) {
    eig.computeDirect(n_w);  // closed form for 2x2, accurate to ~1e-16 lambda_1
    const double lambda_min = eig.eigenvalues()(0), lambda_max = eig.eigenvalues()(1);
    if (count == 0 || !(lambda_max > 0.0)) {
      rank = 0;
    } else if (lambda_min <= p.rank_tol * lambda_max) {
      rank = 1;  // minimum-norm solution: the along-track component is left at 0
      const Vec2 v1 = eig.eigenvectors().col(1);
      cofactor = v1 * v1.transpose() / lambda_max;
      bias = cofactor * u;
    } else {
      rank = 2;
      cofactor = n_w.inverse();
      bias = cofactor * u;
    }
  }
};

// The window's fit as the caller sees it, with residuals of every sample (dropped ones too).
CdopResult fit(const std::vector<CdopSample>& window, const std::vector<double>& w,
               const std::vector<bool>& used, const CdopParams& p) {
  const NormalFit f(window, w, Membership{used}, p);
  CdopResult r;
  r.used = used;
  r.rank = f.rank;
  r.bias = f.bias;
  r.cofactor = f.cofactor;
  r.weak_direction = f.eig.eigenvectors().col(0);
  if (f.rank == 2) {
    r.cdop = std::sqrt(f.n_1.inverse().trace());
    r.mdop_recon = std::sqrt(1.0 + r.cdop * r.cdop / 2.0);
  }
  // With n = (-cos a, sin a): N1_EE - N1_NN = sum cos 2a and 2 N1_EN = -sum sin 2a.
  if (f.count > 0) {
    r.direction_concentration =
        std::hypot(f.n_1(0, 0) - f.n_1(1, 1), 2.0 * f.n_1(0, 1)) / static_cast<double>(f.count);
  }
  r.residuals.reserve(window.size());
  for (const CdopSample& s : window) r.residuals.push_back(f.residual(s));
  r.dof = f.dof();
  r.sigma0 = f.sigma0();
  if (!r.residuals.empty()) r.current_residual = r.residuals.back();
  return r;
}

// Outlier statistic of the robust option (documented choice, ALGORITHMS.md 3.5). The
// literal |r_i| / sigma0, with sigma0 from the fit that contains sample i, is bounded (unit
// weights) by sqrt(dof), as r_i^2 <= sum r^2 = dof sigma0^2: below 3 for any window of up to
// 10 epochs, so it could never fire. Instead sample i is predicted from the fit without it, and the
// prediction error is divided by its own standard deviation (the externally studentised
// residual): t_i = |delta_i - n_i^T b_(i)| / (sigma0_(i) sqrt(1/w_i + n_i^T Q_(i) n_i)).
std::optional<double> deletedResidual(const std::vector<CdopSample>& window,
                                      const std::vector<double>& w, const std::vector<bool>& used,
                                      std::size_t i, int rank, const CdopParams& p) {
  const NormalFit without(window, w, Membership{used, i}, p);
  const std::optional<double> sigma0 = without.sigma0();
  if (without.rank != rank || !sigma0 || !(*sigma0 > 0.0)) return std::nullopt;
  const Vec2& n = window[i].normal;
  const double sd = *sigma0 * std::sqrt(1.0 / w[i] + n.dot(without.cofactor * n));
  return std::abs(without.residual(window[i])) / sd;
}

struct Outlier {
  std::size_t index = 0;
  double statistic = 0.0;
};

// The used sample, other than the current (last) one, with the largest deleted residual.
std::optional<Outlier> worstPast(const std::vector<CdopSample>& window,
                                 const std::vector<double>& w, const CdopResult& r,
                                 const CdopParams& p) {
  std::optional<Outlier> worst;
  for (std::size_t i = 0; i + 1 < window.size(); ++i) {
    if (!r.used[i]) continue;
    const auto t = deletedResidual(window, w, r.used, i, r.rank, p);
    if (t && (!worst || *t > worst->statistic)) worst = Outlier{i, *t};
  }
  return worst;
}

}  // namespace

std::size_t CdopResult::used_count() const {
  return static_cast<std::size_t>(std::count(used.begin(), used.end(), true));
}

CdopResult solveCdop(const std::vector<CdopSample>& window, const CdopParams& p) {
  validateWindow(window);
  const std::vector<double> w = weightsOf(window, p);
  std::vector<bool> used(window.size(), true);
  CdopResult r = fit(window, w, used, p);
  while (p.robust && r.sigma0 && r.used_count() > p.robust_min_samples) {
    const auto worst = worstPast(window, w, r, p);
    if (!worst || worst->statistic <= p.robust_max_norm_resid) break;
    used[worst->index] = false;
    r = fit(window, w, used, p);
  }
  return r;
}

}  // namespace ommgps::matching
