#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include <Eigen/LU>

#include "ommgps/core/input_error.hpp"
#include "ommgps/matching/cdop_window.hpp"

using namespace ommgps;
using namespace ommgps::matching;

namespace {

const GpsTime kT0(1400000000, 0.0);

// Unit normal of a road with azimuth a (clockwise from north): n = (-cos a, sin a).
Vec2 normalAt(double azimuth_deg) {
  const double a = azimuth_deg * kDegToRad;
  return Vec2(-std::cos(a), std::sin(a));
}

// One sample a second along roads of the given azimuths, offsets n_i^T b (+ noise).
std::vector<CdopSample> track(const std::vector<double>& azimuths_deg, const Vec2& bias,
                              const std::vector<double>& noise = {}) {
  std::vector<CdopSample> w;
  for (std::size_t i = 0; i < azimuths_deg.size(); ++i) {
    const Vec2 n = normalAt(azimuths_deg[i]);
    w.push_back({kT0 + double(i), n, n.dot(bias) + (noise.empty() ? 0.0 : noise[i]), 1.0});
  }
  return w;
}

// Closed form of ALGORITHMS.md 3.2, from the azimuths alone: 2 / sqrt(N (1 - R2^2)).
double closedFormCdop(const std::vector<double>& azimuths_deg, double* r2_out = nullptr) {
  std::complex<double> sum = 0.0;
  for (double a : azimuths_deg) sum += std::polar(1.0, 2.0 * a * kDegToRad);
  const double n = double(azimuths_deg.size());
  const double r2 = std::abs(sum) / n;
  if (r2_out) *r2_out = r2;
  return 2.0 / std::sqrt(n * (1.0 - r2 * r2));
}

}  // namespace

TEST(Cdop, RightAngleFivePlusFive) {
  const std::vector<double> az{90, 90, 90, 90, 90, 0, 0, 0, 0, 0};
  const CdopResult r = solveCdop(track(az, Vec2::Zero()), {});
  EXPECT_EQ(r.rank, 2);
  EXPECT_EQ(r.dof, 8);
  EXPECT_NEAR(r.cdop, 0.6325, 5e-5);
  EXPECT_NEAR(r.cdop, std::sqrt(0.4), 1e-12);  // N1 = diag(5, 5)
  EXPECT_NEAR(r.direction_concentration, 0.0, 1e-12);
  EXPECT_NEAR(r.mdop_recon, std::sqrt(1.2), 1e-12);
}

TEST(Cdop, TenAzimuthsThreeDegreesApart) {
  std::vector<double> az;
  for (int i = 0; i < 10; ++i) az.push_back(3.0 * i);
  double r2 = 0.0;
  const double closed = closedFormCdop(az, &r2);
  const CdopResult r = solveCdop(track(az, Vec2::Zero()), {});
  EXPECT_NEAR(r.cdop, 2.1408, 5e-5);
  EXPECT_NEAR(r.cdop, closed, 1e-10);
  EXPECT_NEAR(r.direction_concentration, r2, 1e-12);
}

TEST(Cdop, StraightRoadIsRankOneWithInfiniteCdop) {
  const std::vector<double> az(10, 37.0);
  const Vec2 n = normalAt(37.0);
  std::vector<CdopSample> w = track(az, 3.0 * n);
  const CdopResult r = solveCdop(w, {});
  EXPECT_EQ(r.rank, 1);
  EXPECT_EQ(r.dof, 9);
  EXPECT_TRUE(std::isinf(r.cdop));
  EXPECT_TRUE(std::isinf(r.mdop_recon));
  EXPECT_NEAR(r.direction_concentration, 1.0, 1e-12);
  // Minimum norm: only the cross-track part of the bias, 3 n, is observable.
  EXPECT_NEAR((r.bias - 3.0 * n).norm(), 0.0, 1e-12);
  EXPECT_NEAR(*r.sigma0, 0.0, 1e-12);
  // The weak direction is the along-track one.
  EXPECT_NEAR(std::abs(r.weak_direction.dot(n)), 0.0, 1e-12);
}

TEST(Cdop, NoiselessOffsetsOnACurveGiveTheBiasExactly) {
  const Vec2 bias(2.5, -1.3);
  std::vector<double> az;
  for (int i = 0; i < 10; ++i) az.push_back(80.0 + 4.5 * i);  // a 40 deg left-hand bend
  const CdopResult r = solveCdop(track(az, bias), {});
  EXPECT_EQ(r.rank, 2);
  EXPECT_NEAR((r.bias - bias).norm(), 0.0, 1e-10);
  for (double res : r.residuals) EXPECT_NEAR(res, 0.0, 1e-10);
  EXPECT_NEAR(*r.sigma0, 0.0, 1e-10);
}

// Normals (1,0), (0,1), (1,0), (0,1) with offsets 1, 2, 3, 6: N = diag(2, 2), u = (4, 8),
// b = (2, 4); residuals -1, -2, 1, 2; sigma0 = sqrt(10 / (4 - 2)) = sqrt(5); CDOP = 1.
std::vector<CdopSample> handWindow() {
  return {{kT0, {1, 0}, 1.0, 1.0},
          {kT0 + 1, {0, 1}, 2.0, 1.0},
          {kT0 + 2, {1, 0}, 3.0, 1.0},
          {kT0 + 3, {0, 1}, 6.0, 1.0}};
}

TEST(Cdop, ResidualsAndSigmaZeroByHand) {
  const CdopResult r = solveCdop(handWindow(), {});
  EXPECT_NEAR(r.bias.x(), 2.0, 1e-12);
  EXPECT_NEAR(r.bias.y(), 4.0, 1e-12);
  const double want[] = {-1.0, -2.0, 1.0, 2.0};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(r.residuals[i], want[i], 1e-12);
  EXPECT_EQ(r.dof, 2);
  EXPECT_NEAR(*r.sigma0, std::sqrt(5.0), 1e-12);
  EXPECT_NEAR(r.current_residual, 2.0, 1e-12);
  EXPECT_NEAR(r.cdop, 1.0, 1e-12);
  EXPECT_NEAR(r.cofactor(0, 0), 0.5, 1e-12);
}

// Recency weights 0.5^(3 - t_i) = 0.125, 0.25, 0.5, 1: N = diag(0.625, 1.25),
// u = (0.125 + 1.5, 0.5 + 6) = (1.625, 6.5), b = (2.6, 5.2); residuals -1.6, -3.2, 0.4, 0.8;
// sum w r^2 = 0.32 + 2.56 + 0.08 + 0.64 = 3.6, sigma0 = sqrt(1.8). CDOP is geometry only: 1.
TEST(Cdop, RecencyWeightsByHand) {
  CdopParams p;
  p.weights = CdopWeights::recency;
  p.recency_gamma = 0.5;
  const CdopResult r = solveCdop(handWindow(), p);
  EXPECT_NEAR(r.bias.x(), 2.6, 1e-12);
  EXPECT_NEAR(r.bias.y(), 5.2, 1e-12);
  EXPECT_NEAR(r.residuals[1], -3.2, 1e-12);
  EXPECT_NEAR(*r.sigma0, std::sqrt(1.8), 1e-12);
  EXPECT_NEAR(r.cdop, 1.0, 1e-12);
}

TEST(Cdop, TooFewSamplesHaveNoSigmaZero) {
  std::vector<CdopSample> w = handWindow();
  w.resize(2);
  const CdopResult r = solveCdop(w, {});
  EXPECT_EQ(r.rank, 2);
  EXPECT_EQ(r.dof, 0);
  EXPECT_FALSE(r.sigma0.has_value());
  const CdopResult empty = solveCdop({}, {});
  EXPECT_EQ(empty.rank, 0);
  EXPECT_TRUE(std::isinf(empty.cdop));
}

namespace {

// A 45 deg bend, bias (1, 2), small deterministic noise and an 8 m jump at one epoch.
std::vector<CdopSample> bendWithJump(std::size_t jump_at) {
  std::vector<double> az, noise;
  for (int i = 0; i < 10; ++i) {
    az.push_back(5.0 * i);
    noise.push_back(0.05 * ((i * 7) % 5 - 2));
  }
  noise[jump_at] += 8.0;
  return track(az, Vec2(1.0, 2.0), noise);
}

CdopParams withRobust(bool robust) {
  CdopParams p;
  p.robust = robust;
  return p;
}

}  // namespace

// Why the robust test is not |r_i| / sigma0: with sigma0 from the same fit that ratio is at
// most sqrt(dof) = sqrt(8) < 3 in a 10-sample window, whatever the outlier.
TEST(Cdop, LiteralNormalisedResidualCannotReachThreeInTenSamples) {
  const CdopResult r = solveCdop(bendWithJump(4), withRobust(false));
  for (double res : r.residuals) EXPECT_LE(std::abs(res) / *r.sigma0, std::sqrt(8.0) + 1e-12);
}

TEST(Cdop, RobustOptionDropsAPastJumpButNeverTheCurrentEpoch) {
  const CdopParams p = withRobust(true);
  const CdopResult plain = solveCdop(bendWithJump(4), withRobust(false));
  const CdopResult r = solveCdop(bendWithJump(4), p);
  EXPECT_EQ(r.used_count(), 9u);
  EXPECT_FALSE(r.used[4]);
  EXPECT_LT((r.bias - Vec2(1.0, 2.0)).norm(), 0.1);
  EXPECT_GT((plain.bias - Vec2(1.0, 2.0)).norm(), 0.5);
  EXPECT_LT(*r.sigma0, 0.15);
  EXPECT_GT(std::abs(r.residuals[4]), 7.0);  // still reported against the final fit

  const CdopResult current = solveCdop(bendWithJump(9), p);
  EXPECT_TRUE(current.used[9]);
  EXPECT_EQ(current.used_count(), 10u);
}

namespace {

// The externally studentised residuals of a unit-weight window by the hat-matrix identities,
// without any refit: t_i = |e_i| / (s_(i) sqrt(1 - h_i)), h_i = n_i^T N^-1 n_i and
// s_(i)^2 = (sum e^2 - e_i^2 / (1 - h_i)) / (dof - 1), e the full fit's residuals.
std::vector<double> studentisedByHatMatrix(const std::vector<CdopSample>& w) {
  Eigen::Matrix2d n = Eigen::Matrix2d::Zero();
  Vec2 u = Vec2::Zero();
  for (const CdopSample& s : w) {
    n += s.normal * s.normal.transpose();
    u += s.offset * s.normal;
  }
  const Eigen::Matrix2d q = n.inverse();
  const Vec2 b = q * u;
  double ssr = 0.0;
  for (const CdopSample& s : w) ssr += std::pow(s.offset - s.normal.dot(b), 2);
  const double dof = double(w.size()) - 2.0;
  std::vector<double> t;
  for (const CdopSample& s : w) {
    const double e = s.offset - s.normal.dot(b), h = s.normal.dot(q * s.normal);
    const double s_del = std::sqrt((ssr - e * e / (1.0 - h)) / (dof - 1.0));
    t.push_back(std::abs(e) / (s_del * std::sqrt(1.0 - h)));
  }
  return t;
}

}  // namespace

// The robust test statistic equals the closed form to 1e-9: a threshold just below the
// jump's statistic drops it, one just above keeps every sample.
TEST(Cdop, RobustStatisticIsTheExternallyStudentisedResidual) {
  const std::vector<CdopSample> w = bendWithJump(4);
  const std::vector<double> t = studentisedByHatMatrix(w);
  ASSERT_EQ(std::max_element(t.begin(), t.end() - 1) - t.begin(), 4);
  ASSERT_GT(t[4], 10.0);
  CdopParams p = withRobust(true);
  p.robust_max_norm_resid = t[4] * (1.0 - 1e-9);
  const CdopResult dropped = solveCdop(w, p);
  EXPECT_FALSE(dropped.used[4]);
  EXPECT_EQ(dropped.used_count(), 9u);
  p.robust_max_norm_resid = t[4] * (1.0 + 1e-9);
  EXPECT_EQ(solveCdop(w, p).used_count(), 10u);
}

TEST(Cdop, BadSamplesAreRejected) {
  std::vector<CdopSample> w = handWindow();
  w[1].normal = Vec2(0.0, 2.0);
  EXPECT_THROW(solveCdop(w, {}), InputError);
  w = handWindow();
  w[2].t = w[1].t;
  EXPECT_THROW(solveCdop(w, {}), InputError);
  w = handWindow();
  w[0].weight = 0.0;
  EXPECT_THROW(solveCdop(w, {}), InputError);
}

TEST(CdopWindow, HoldsTheLastTenSecondsAndRefillsAfterAnOutage) {
  CdopWindow window{CdopParams{}};
  for (int i = 0; i < 15; ++i) window.push({kT0 + double(i), normalAt(6.0 * i), 0.0, 1.0});
  ASSERT_EQ(window.samples().size(), 10u);  // t_i > 14 - 10: seconds 5..14
  EXPECT_EQ(window.samples().front().t, kT0 + 5.0);
  EXPECT_EQ(window.solve().rank, 2);
  window.push({kT0 + 30.0, normalAt(0.0), 0.0, 1.0});
  EXPECT_EQ(window.samples().size(), 1u);
  EXPECT_EQ(window.solve().rank, 1);
  EXPECT_THROW(window.push({kT0 + 30.0, normalAt(0.0), 0.0, 1.0}), InputError);
}
