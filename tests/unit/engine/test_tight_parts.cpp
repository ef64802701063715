// The pieces of the tight estimator against hand computations: the 95 % bound of a 2D
// Gaussian, the two-satellite 1D solve, the robust update voting down a reflected signal, the
// chainage search telling apart the two legs of a street passed twice, and the block smoother
// against a full RTS.

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <vector>

#include "ommgps/core/geodesy.hpp"
#include "ommgps/engine/tight/block_smoother.hpp"
#include "ommgps/engine/tight/chainage_search.hpp"
#include "ommgps/engine/tight/horizontal_bound.hpp"
#include "ommgps/engine/tight/route_filter.hpp"

using namespace ommgps;
using namespace ommgps::engine;

namespace {

// Closed forms: one sigma alone, 1.95996 sigma (the normal 97.5 % point); both equal, the
// Rayleigh radius sigma sqrt(-2 ln 0.05) = 2.44775 sigma.
TEST(HorizontalBound95, MatchesTheClosedFormsAtBothEnds) {
  EXPECT_NEAR(horizontalBound95(3.0, 0.0), 3.0 * 1.959964, 3.0 * 1e-4);
  EXPECT_NEAR(horizontalBound95(0.0, 2.0), 2.0 * 1.959964, 2.0 * 1e-4);
  EXPECT_NEAR(horizontalBound95(2.0, 2.0), 2.0 * std::sqrt(-2.0 * std::log(0.05)), 2.0 * 1e-4);
  EXPECT_EQ(horizontalBound95(0.0, 0.0), 0.0);
}

// In between, the radius holds 95 % of a 2D Gaussian: a fine polar quadrature of the
// density over the disk, independent of the bound's own along-track integration.
TEST(HorizontalBound95, HoldsNinetyFivePercentInBetween) {
  for (const double q : {0.1, 0.37, 0.5, 0.81}) {
    const double a = 1.0, c = q, r = horizontalBound95(a, c);
    double p = 0.0;
    const int nr = 800, nt = 720;
    for (int i = 0; i < nr; ++i) {
      const double rho = (i + 0.5) * r / nr;
      for (int j = 0; j < nt; ++j) {
        const double t = (j + 0.5) * 2 * M_PI / nt;
        const double x = rho * std::cos(t), y = rho * std::sin(t);
        p += std::exp(-0.5 * (x * x / (a * a) + y * y / (c * c))) * rho;
      }
    }
    p *= (r / nr) * (2 * M_PI / nt) / (2 * M_PI * a * c);
    EXPECT_NEAR(p, 0.95, 5e-4) << "sigma ratio " << q;
  }
}

// Eight ranges z_j = a_j s + c (a chainage and a clock) with a weak prior; one is 60 m long
// (a reflection). The robust update gives it a weight near 0 and keeps s within 1 m.
TEST(RouteFilter, VotesDownOneReflectedRange) {
  TightParameters p;
  RouteFilter f(1, p);
  Gaussian g;
  g.x = Eigen::VectorXd::Zero(f.dimension());
  g.P = Eigen::MatrixXd::Identity(f.dimension(), f.dimension()) * 1e6;
  g.x[kChainage] = 95.0;  // the truth is 100 m, the clock 37 m
  f.reset(g);
  const std::vector<double> a = {-0.9, -0.6, -0.3, 0.1, 0.4, 0.7, 0.95, -0.2};
  std::vector<double> z;
  for (double aj : a) z.push_back(aj * 100.0 + 37.0);
  z[3] += 60.0;
  // The first iterate's clock is the median residual at the prior, as the estimator profiles
  // it (RangeMeasurements::withProfiledClocks): here 37 + 100 a - 95 a of the middle ranges.
  std::vector<double> at_prior;
  for (std::size_t j = 0; j < a.size(); ++j) at_prior.push_back(z[j] - a[j] * 95.0);
  std::nth_element(at_prior.begin(), at_prior.begin() + 4, at_prior.end());
  Eigen::VectorXd start = g.x;
  start[kFirstClock] = at_prior[4];
  const UpdateResult r = f.update(
      [&](const Eigen::VectorXd& x, Linearisation& m) {
        const int n = static_cast<int>(a.size());
        m.residual.resize(n);
        m.sigma = Eigen::VectorXd::Constant(n, 2.0);
        m.H = Eigen::MatrixXd::Zero(n, x.size());
        for (int j = 0; j < n; ++j) {
          m.residual[j] = z[j] - (a[j] * x[kChainage] + x[kFirstClock]);
          m.H(j, kChainage) = a[j];
          m.H(j, kFirstClock) = 1.0;
        }
      },
      start);
  EXPECT_NEAR(f.state().x[kChainage], 100.0, 1.0);
  EXPECT_NEAR(f.state().x[kFirstClock], 37.0, 1.0);
  EXPECT_LT(r.weight[3], 0.02);
  EXPECT_FALSE(r.used[3]);
  for (int j : {0, 1, 2, 4, 5, 6, 7}) EXPECT_GT(r.weight[j], 0.9) << j;
}

// A state of zeros, of unit variances but the chainage's.
Gaussian unitPrior(const RouteFilter& f, double chainage_var) {
  Gaussian g;
  const int n = f.dimension();
  g.x = Eigen::VectorXd::Zero(n);
  g.P = Eigen::MatrixXd::Identity(n, n);
  g.P(kChainage, kChainage) = chainage_var;
  return g;
}

// One range z = s of sigma 1 m on the chainage.
MeasurementModelFn rangeOnTheChainage(double z) {
  return [z](const Eigen::VectorXd& x, Linearisation& m) {
    m.residual = Eigen::VectorXd::Constant(1, z - x[kChainage]);
    m.sigma = Eigen::VectorXd::Ones(1);
    m.H = Eigen::MatrixXd::Zero(1, x.size());
    m.H(0, kChainage) = 1.0;
  };
}

// The covariance and information matrices are positive definite by construction, and the
// update factorises them by Cholesky. Where rounding leaves one only semidefinite (here the
// chainage and its clone exactly equal, prior sigma 1000 m) it still updates, and the pair
// moves together as their correlation of 1 says: one range of sigma 1 m on the chainage
// gives both the Kalman value 1e6 / (1e6 + 1), and both its variance 1e6 / (1e6 + 1).
TEST(RouteFilter, UpdatesFromASemidefiniteCovariance) {
  TightParameters p;
  RouteFilter f(1, p);
  Gaussian g;
  const int n = f.dimension(), s = kChainage, clone = f.clonedChainage();
  g.x = Eigen::VectorXd::Zero(n);
  g.P = Eigen::MatrixXd::Identity(n, n) * 1e6;
  g.P(s, clone) = g.P(clone, s) = 1e6;
  f.reset(g);
  const UpdateResult r = f.update(rangeOnTheChainage(1.0));
  EXPECT_TRUE(r.used[0]);
  const double kalman = 1e6 / (1e6 + 1.0);
  const Gaussian& post = f.state();
  EXPECT_NEAR(post.x[s], kalman, 1e-9);
  EXPECT_NEAR(post.x[clone], kalman, 1e-6);
  EXPECT_NEAR(post.P(s, s), kalman, 1e-6);
  // The jitter of 1e-9 adds 1e6 x 1e-9 to the clone's own variance.
  EXPECT_NEAR(post.P(clone, clone), kalman, 3e-3);
  EXPECT_NEAR(post.P(s, clone), kalman, 1e-6);
  EXPECT_TRUE(post.P.allFinite());
}

// A row's leverage, the share of its own residual the state took: with one range of sigma
// 1 m on a chainage of prior variance 4 m^2, P+ = 4 / 5 and the leverage P+ / sigma^2 = 0.8,
// times its robust weight (a residual of 0.5 m after the update: Cauchy at scale 2, 0.94).
TEST(RouteFilter, ReportsEachRowsLeverage) {
  TightParameters p;
  RouteFilter f(0, p);
  f.reset(unitPrior(f, 4.0));
  const UpdateResult r = f.update(rangeOnTheChainage(2.5));
  ASSERT_TRUE(r.used[0]);
  const double w = r.weight[0];
  EXPECT_NEAR(r.residual[0], 2.5 / (1.0 + 4.0 * w), 1e-4);  // the weighted Kalman residual
  EXPECT_NEAR(w, 1.0 / (1.0 + std::pow(r.residual[0] / 2.0, 2)), 1e-6);
  EXPECT_NEAR(r.leverage[0], w * 4.0 / (1.0 + 4.0 * w), 1e-9);
  EXPECT_NEAR(r.sigma[0], 1.0, 0.0);
}

// A covariance no jitter makes definite (a negative variance: a broken state, not rounding)
// gives no update at all: the prediction stays, and no measurement is used.
TEST(RouteFilter, KeepsThePredictionWhereTheCovarianceIsIndefinite) {
  TightParameters p;
  RouteFilter f(1, p);
  Gaussian g;
  const int n = f.dimension();
  g.x = Eigen::VectorXd::Constant(n, 3.0);
  g.P = Eigen::MatrixXd::Identity(n, n);
  g.P(kChainage, kChainage) = -1.0;
  f.reset(g);
  const UpdateResult r = f.update(rangeOnTheChainage(10.0));
  EXPECT_FALSE(r.used[0]);
  EXPECT_EQ(r.weight[0], 0.0);
  ASSERT_EQ(r.leverage.size(), 1);  // every row has one, as the error level reads them
  EXPECT_EQ(r.leverage[0], 0.0);
  EXPECT_EQ(f.state().x, g.x);
  EXPECT_EQ(f.state().P, g.P);
}

// Street reflections come weak: three of the eight ranges are 30 m long at a C/N0 whose
// factor puts their sigma at 20 m, ten times the code's 2 m. With the loss's scale that
// sigma, each is within 1.5 sigmas and keeps a Cauchy weight near 1/(1 + (1.5/2)^2) = 0.64:
// together they pull s by a metre. With the code's own 2 m as the scale they are 15 scales
// off, weight 1/(1 + 7.5^2) < 0.02, and s stays within 0.3 m.
TEST(RouteFilter, JudgesAWeakSignalByTheCodesOwnSigma) {
  TightParameters p;
  const std::vector<double> a = {-0.9, -0.6, -0.3, 0.1, 0.4, 0.7, 0.95, -0.2};
  const std::vector<int> weak = {4, 5, 6};  // all on one side: their pull does not cancel
  std::vector<double> z, sigma(a.size(), 2.0);
  for (double aj : a) z.push_back(aj * 100.0 + 37.0);
  for (int j : weak) z[j] += 30.0, sigma[j] = 20.0;
  for (const bool code_scale : {false, true}) {
    RouteFilter f(1, p);
    Gaussian g;
    g.x = Eigen::VectorXd::Zero(f.dimension());
    g.P = Eigen::MatrixXd::Identity(f.dimension(), f.dimension()) * 1e6;
    g.x[kChainage] = 100.0;
    g.x[kFirstClock] = 37.0;  // started at the truth: only the weights move it
    f.reset(g);
    const UpdateResult r = f.update([&](const Eigen::VectorXd& x, Linearisation& m) {
      const int n = static_cast<int>(a.size());
      m.residual.resize(n);
      m.sigma = Eigen::Map<const Eigen::VectorXd>(sigma.data(), n);
      m.scale = code_scale ? Eigen::VectorXd::Constant(n, 2.0) : m.sigma;
      m.H = Eigen::MatrixXd::Zero(n, x.size());
      for (int j = 0; j < n; ++j) {
        m.residual[j] = z[j] - (a[j] * x[kChainage] + x[kFirstClock]);
        m.H(j, kChainage) = a[j];
        m.H(j, kFirstClock) = 1.0;
      }
    });
    const double error = std::fabs(f.state().x[kChainage] - 100.0);
    if (code_scale) {
      EXPECT_LT(error, 0.3);
      for (int j : weak) EXPECT_LT(r.weight[j], 0.02) << j;
    } else {
      EXPECT_GT(error, 0.8);
      for (int j : weak) EXPECT_GT(r.weight[j], 0.5) << j;
    }
  }
}

// The 1D solve of Yamamoto, Takasu and Kubo (2018): on a route the position has one unknown,
// so two satellites give chainage and clock. Pseudoranges from a vehicle at chainage 120 m
// with a clock of 37 m, the solve started 8 m off: it lands on the truth, with the
// chainage sigma of the hand formula: differencing the two ranges removes the clock, so
// sigma_s = sigma sqrt(2) / |a1 - a2|, a_j = -e_j't the 1D geometry of each satellite.
struct RouteGeometry {
  std::function<Vec3(double)> at;       // position at chainage s
  std::function<Vec3(double)> tangent;  // unit tangent at s
};

void twoSatelliteSolve(const RouteGeometry& route) {
  constexpr double kTrueS = 120.0, kClock = 37.0, kSigma = 3.0;
  const Vec3 origin = route.at(kTrueS);
  const Vec3 up = origin.normalized(), t = route.tangent(kTrueS), side = up.cross(t);
  // One satellite ahead and low, one behind and high, 20 000 km away.
  const std::vector<Vec3> sats = {
      origin + 2e7 * (std::cos(0.7) * (0.9 * t + 0.436 * side).normalized() + std::sin(0.7) * up),
      origin + 2e7 * (std::cos(1.1) * (-0.6 * t + 0.8 * side) + std::sin(1.1) * up)};
  std::vector<double> z;
  for (const Vec3& x : sats) z.push_back((x - origin).norm() + kClock);

  TightParameters p;
  RouteFilter f(1, p);
  Gaussian g;
  g.x = Eigen::VectorXd::Zero(f.dimension());
  g.P = Eigen::MatrixXd::Identity(f.dimension(), f.dimension()) * 1e8;
  // Started 8 m off, the clock profiled there (the mean residual), as the estimator starts.
  g.x[kChainage] = kTrueS + 8.0;
  for (int j = 0; j < 2; ++j)
    g.x[kFirstClock] += 0.5 * (z[j] - (sats[j] - route.at(g.x[kChainage])).norm());
  f.reset(g);
  f.update([&](const Eigen::VectorXd& x, Linearisation& m) {
    m.residual.resize(2);
    m.sigma = Eigen::VectorXd::Constant(2, kSigma);
    m.H = Eigen::MatrixXd::Zero(2, x.size());
    for (int j = 0; j < 2; ++j) {
      const Vec3 d = sats[j] - route.at(x[kChainage]);
      m.residual[j] = z[j] - (d.norm() + x[kFirstClock]);
      m.H(j, kChainage) = -d.normalized().dot(route.tangent(x[kChainage]));
      m.H(j, kFirstClock) = 1.0;
    }
  });
  const double a1 = -(sats[0] - origin).normalized().dot(t);
  const double a2 = -(sats[1] - origin).normalized().dot(t);
  EXPECT_NEAR(f.state().x[kChainage], kTrueS, 1e-3);
  EXPECT_NEAR(f.state().x[kFirstClock], kClock, 1e-3);
  const double hand = kSigma * std::sqrt(2.0) / std::fabs(a1 - a2);
  EXPECT_NEAR(std::sqrt(f.state().P(kChainage, kChainage)), hand, 1e-3 * hand);
}

TEST(RouteFilter, SolvesChainageAndClockFromTwoSatellitesOnAStraightRoute) {
  const Vec3 start(3977505.0, -10935.0, 4969354.0);
  const Vec3 east = Vec3(-start.y(), start.x(), 0.0).normalized();
  twoSatelliteSolve(
      {[=](double s) { return Vec3(start + s * east); }, [=](double) { return east; }});
}

TEST(RouteFilter, SolvesChainageAndClockFromTwoSatellitesOnACurvedRoute) {
  // A horizontal circle of 60 m radius: 120 m of it turn the street by 115 degrees.
  const Vec3 centre(3977505.0, -10935.0, 4969354.0);
  const Vec3 up = centre.normalized();
  const Vec3 e1 = Vec3(-centre.y(), centre.x(), 0.0).normalized(), e2 = up.cross(e1);
  constexpr double r = 60.0;
  twoSatelliteSolve(
      {[=](double s) { return Vec3(centre + r * (std::cos(s / r) * e1 + std::sin(s / r) * e2)); },
       [=](double s) { return Vec3(-std::sin(s / r) * e1 + std::cos(s / r) * e2); }});
}

// Stochastic cloning: after a GNSS epoch the prediction copies the chainage and the first
// clock into the clones, so a carrier step row (s - s' and c0 - c0') pins the step the
// odometer only roughly knew. Hand computation: the step's prior is the odometer's 10 m with
// the scale's 3 % and the step noise; one row of 2 cm sigma saying 10.3 m and a row saying
// the clock moved by 0.7 m leave the step within a millimetre of that, with about the row's
// sigma, while the chainage's own sigma stays near its prior (the step says nothing of it).
TEST(RouteFilter, ClonesLetACarrierStepPinTheChainageStep) {
  TightParameters p;
  RouteFilter f(1, p);
  Gaussian g = unitPrior(f, 4.0);
  g.x[kChainage] = 100.0;
  g.x[kScale] = 1.0;
  g.P(kScale, kScale) = p.scale_init_sigma * p.scale_init_sigma;
  g.x[kFirstClock] = 50.0;
  f.reset(g);
  f.predict(1.0, 10.0, /*clone=*/true);
  EXPECT_DOUBLE_EQ(f.state().x[f.clonedChainage()], 100.0);
  EXPECT_DOUBLE_EQ(f.state().x[f.clonedClock()], 50.0);
  EXPECT_NEAR(f.state().x[kChainage], 110.0, 1e-9);
  constexpr double kStep = 10.3, kClockStep = 0.7, kSigma = 0.02;
  // Started where the steps agree, as RangeMeasurements::withProfiledClocks starts it: from
  // the prediction the rows are 1 m, 50 sigmas, off and the gate would drop them.
  Eigen::VectorXd start = f.state().x;
  start[kChainage] += kStep - 10.0;
  start[kFirstClock] += kClockStep;
  f.update(
      [&](const Eigen::VectorXd& x, Linearisation& m) {
        m.residual.resize(2);
        m.sigma = Eigen::VectorXd::Constant(2, kSigma);
        m.H = Eigen::MatrixXd::Zero(2, x.size());
        // Two satellites' steps along and against the route: e't = -1 and +1.
        m.residual[0] = (kStep + kClockStep) - (x[kChainage] - x[f.clonedChainage()] +
                                                x[kFirstClock] - x[f.clonedClock()]);
        m.residual[1] = (-kStep + kClockStep) - (-(x[kChainage] - x[f.clonedChainage()]) +
                                                 x[kFirstClock] - x[f.clonedClock()]);
        for (int j = 0; j < 2; ++j) {
          const double a = j == 0 ? 1.0 : -1.0;
          m.H(j, kChainage) = a;
          m.H(j, f.clonedChainage()) = -a;
          m.H(j, kFirstClock) = 1.0;
          m.H(j, f.clonedClock()) = -1.0;
        }
      },
      start);
  const Eigen::VectorXd& x = f.state().x;
  const Eigen::MatrixXd& P = f.state().P;
  const int s = kChainage, c = f.clonedChainage();
  EXPECT_NEAR(x[s] - x[c], kStep, 1e-3);
  EXPECT_NEAR(x[kFirstClock] - x[f.clonedClock()], kClockStep, 1e-3);
  const double step_var = P(s, s) + P(c, c) - 2.0 * P(s, c);
  EXPECT_NEAR(std::sqrt(step_var), kSigma / std::sqrt(2.0), 1e-3);
  EXPECT_NEAR(std::sqrt(P(s, s)), 2.0, 0.05);
}

// The filter restarted at chainage 0 with the variance given, every other element at 1.
void startAtChainageVariance(RouteFilter& f, double variance) {
  Gaussian g;
  g.x = Eigen::VectorXd::Zero(f.dimension());
  g.P = Eigen::MatrixXd::Identity(f.dimension(), f.dimension());
  g.P(kChainage, kChainage) = variance;
  f.reset(g);
}

// The bound's covariance against the actual error of a weighted mean. A chainage of prior
// variance 4 m^2 is observed twice, with no motion between, by fixes the filter takes as
// 1 m^2 but whose errors are 9 m^2 (error factor 9, as a reflection that stays): the
// estimate is (s0/4 + z1 + z2) / (1/4 + 2), whose error variance by hand is
// (4/16 + 9 + 9) / (1/4 + 2)^2 = 3.6049 m^2, while P says 1 / (1/4 + 2) = 0.4444 m^2. The
// factor changes neither the estimate nor P.
TEST(RouteFilter, BoundCovarianceIsTheActualErrorOfItsGains) {
  TightParameters p;
  p.robust_loss = RobustLoss::huber;
  p.robust_c = 100.0;  // every weight 1: the plain weighted mean
  for (const double factor : {1.0, 9.0}) {
    RouteFilter f(0, p);
    startAtChainageVariance(f, 4.0);
    for (const double z : {0.5, -0.3}) {
      f.update(
          [&](const Eigen::VectorXd& x, Linearisation& m) {
            m.residual = Eigen::VectorXd::Constant(1, z - x[kChainage]);
            m.H = Eigen::MatrixXd::Zero(1, x.size());
            m.H(0, kChainage) = 1.0;
            m.sigma = Eigen::VectorXd::Constant(1, 1.0);
          },
          std::nullopt, factor);
    }
    const double info = 1.0 / 4.0 + 2.0;
    EXPECT_NEAR(f.state().x[kChainage], (0.5 - 0.3) / info, 1e-9);
    EXPECT_NEAR(f.state().P(kChainage, kChainage), 1.0 / info, 1e-9);
    EXPECT_NEAR(f.state().B(kChainage, kChainage), (4.0 / 16.0 + 2.0 * factor) / (info * info),
                1e-9)
        << "factor " << factor;
  }
}

// Steps of 10 m by an odometer of scale 1 from chainage 0, without an update.
Gaussian driveOdometerSteps(RouteFilter& f, int steps) {
  Gaussian g;
  g.x = Eigen::VectorXd::Zero(f.dimension());
  g.x[kScale] = 1.0;
  g.P = Eigen::MatrixXd::Identity(f.dimension(), f.dimension()) * 0.01;
  f.reset(g);
  for (int step = 0; step < steps; ++step) f.predict(1.0, 10.0);
  EXPECT_NEAR(f.state().x[kChainage], 10.0 * steps, 1e-9);  // the estimate is the odometer's
  return f.state();
}

// The route line's lateral offset as a consider parameter. Odometer steps of 10 m along a
// line that turns 90 degrees left at 100 m and back right at 150 m: a vehicle `offset` left
// of the line drives offset x pi/2 less than the line at the first bend and as much more at
// the second. No update runs, so without the filter's own slip (bend_slip_share 0) B - P is
// the offset's share alone: route_sigma^2 (pi/2)^2 after the first bend and, the offset
// having decorrelated over the 50 m between them, 2 route_sigma^2 (pi/2)^2
// (1 - exp(-50 / route_error_length_m)) after the second. With a share, P grows by
// (share route_sigma pi/2)^2 at each bend and B stays as it was.
TEST(RouteFilter, ABendCarriesTheLinesOffsetAlongAndTheBendBackUndoesIt) {
  const double theta = M_PI / 2.0;
  const auto crosses = [](double a, double b, double at) { return a < at && b >= at; };
  const auto drive = [&](double share, int steps) {
    TightParameters p;
    p.bend_slip_share = share;
    RouteFilter f(0, p, [&](double a, double b) {
      return (crosses(a, b, 100.0) ? theta : 0.0) - (crosses(a, b, 150.0) ? theta : 0.0);
    });
    return driveOdometerSteps(f, steps);
  };
  const double var = TightParameters{}.route_sigma_m * TightParameters{}.route_sigma_m;
  const double slip = 0.5 * 0.5 * var * theta * theta;
  struct Case {
    int steps, bends;
    double offset_share;  // of B
  };
  for (const Case& c : {Case{10, 1, var * theta * theta},
                        Case{15, 2, 2.0 * var * theta * theta * (1.0 - std::exp(-50.0 / 200.0))}}) {
    const Gaussian plain = drive(0.0, c.steps), slipping = drive(0.5, c.steps);
    EXPECT_NEAR(plain.B(kChainage, kChainage) - plain.P(kChainage, kChainage), c.offset_share,
                1e-9);
    EXPECT_NEAR(slipping.P(kChainage, kChainage) - plain.P(kChainage, kChainage), slip * c.bends,
                1e-9);
    EXPECT_NEAR(slipping.B(kChainage, kChainage), plain.B(kChainage, kChainage), 1e-9);
  }
}

// The line's along error in the motion model. Ten odometer steps of 10 m along a straight
// line: against a line taken as exact (route_sigma_m 0), P and B of the chainage have grown
// by the Gauss-Markov increments' variance alone, 2 x 2^2 x (1 - exp(-10 / 200)) = 0.39016
// m^2 a step at route_sigma_m 2 m and route_error_length_m 200 m.
TEST(RouteFilter, TheLinesAlongErrorLoosensEachOdometerStep) {
  const auto drive = [](double route_sigma_m) {
    TightParameters p;
    p.route_sigma_m = route_sigma_m;
    RouteFilter f(0, p);
    return driveOdometerSteps(f, 10);
  };
  const Gaussian exact = drive(0.0), off = drive(2.0);
  const double grown = 10 * 0.390164;
  EXPECT_NEAR(off.P(kChainage, kChainage) - exact.P(kChainage, kChainage), grown, 1e-5);
  EXPECT_NEAR(off.B(kChainage, kChainage) - exact.B(kChainage, kChainage), grown, 1e-5);
  EXPECT_NEAR(lineStepVariance(10.0, TightParameters{}), 0.390164, 1e-6);
}

// A measurement that sees the line's offset (J = 0.5 m per m of offset) counts it as the
// same at every epoch, not as new noise. Two updates of the chainage alone (prior 4 m^2),
// each with 1 m^2 of its own noise plus the offset's var J^2 = 1 m^2: by hand,
// e1 = e0/3 + (2/3)(J d + v1), e2 = (3/5) e1 + (2/5)(J d + v2), so var(e2) = 0.48 + 0.32 +
// 0.16 + 0.16 = 1.12 m^2 and cov(e2, d) = 1.6 m^2, where P says 1 / (1/4 + 1/2 + 1/2) = 0.8.
TEST(RouteFilter, TheLinesOffsetInAMeasurementStaysFromEpochToEpoch) {
  TightParameters p;
  p.robust_loss = RobustLoss::huber;
  p.robust_c = 100.0;  // every weight 1
  RouteFilter f(0, p);
  startAtChainageVariance(f, 4.0);
  const double J = 0.5, offset_var = p.route_sigma_m * p.route_sigma_m * J * J;
  for (const double z : {0.5, -0.3}) {
    f.update([&](const Eigen::VectorXd& x, Linearisation& m) {
      m.residual = Eigen::VectorXd::Constant(1, z - x[kChainage]);
      m.H = Eigen::MatrixXd::Zero(1, x.size());
      m.H(0, kChainage) = 1.0;
      m.sigma = Eigen::VectorXd::Constant(1, std::sqrt(1.0 + offset_var));
      m.offset = Eigen::VectorXd::Constant(1, J);
      m.offset_var = Eigen::VectorXd::Constant(1, offset_var);
    });
  }
  EXPECT_NEAR(f.state().P(kChainage, kChainage), 0.8, 1e-9);
  EXPECT_NEAR(f.state().B(kChainage, kChainage), 1.12, 1e-9);
  EXPECT_NEAR(f.state().offset_cov[kChainage], 1.6, 1e-9);
}

// A street 500 m long passed out (chainage 0-500) and back (500-1000): position s and
// 1000 - s are the same place. Each epoch's cost cannot tell them apart, but the motion
// can: the vehicle moves on by 10 m an epoch, which on the wrong leg means going back.
TEST(ChainageSearch, TellsTheTwoLegsOfAStreetPassedTwiceApartByTheMotion) {
  ChainageSearch search(0.0, 1000.0, 1.0);
  const auto place = [](double s) { return s <= 500.0 ? s : 1000.0 - s; };
  double truth = 120.0;
  for (int epoch = 0; epoch < 8; ++epoch) {
    if (epoch > 0) {
      truth += 10.0;
      search.move(10.0, 0.5);
    }
    search.observe([&](double s) {
      const double d = place(s) - place(truth);
      return 0.5 * d * d / (3.0 * 3.0);  // a 3 m sigma fix of the place
    });
  }
  const auto peak = search.peak(search.mode(), 10.0);
  EXPECT_NEAR(peak.mean, truth, 1.5);
  EXPECT_GT(peak.mass, 0.99);
  // One epoch alone leaves both legs equally likely.
  ChainageSearch once(0.0, 1000.0, 1.0);
  once.observe([&](double s) { return 0.5 * std::pow((place(s) - place(120.0)) / 3.0, 2); });
  EXPECT_NEAR(once.peak(120.0, 10.0).mass, 0.5, 0.01);
}

// A 20 km route at 1 m cells with a robust cost that grows slowly away from the truth, as
// the pseudoranges' Cauchy cost does. The search takes most blocks' cost once, yet its peak
// is the one of the posterior computed here cell by cell.
TEST(ChainageSearch, TakesTheCostCellByCellOnlyNearTheMode) {
  const double truth = 12345.6;
  int calls = 0;
  const auto cost = [&](double s) {
    ++calls;
    return 20.0 * std::log1p(std::pow((s - truth) / 3.0, 2));
  };
  ChainageSearch search(0.0, 20000.0, 1.0);
  search.observe(cost);
  EXPECT_LT(calls, 20000 / 6);
  double mass = 0.0, mean = 0.0, m2 = 0.0, total = 0.0;
  const double best = cost(truth - 0.1);  // the cell nearest the truth, centre 12345.5
  for (int i = 0; i < 20000; ++i) {
    const double s = i + 0.5, p = std::exp(best - cost(s));
    total += p;
    if (std::fabs(s - 12345.5) > 10.0) continue;
    mass += p;
    mean += p * s;
    m2 += p * s * s;
  }
  mean /= mass;
  const auto peak = search.peak(search.mode(), 10.0);
  EXPECT_DOUBLE_EQ(search.mode(), 12345.5);
  EXPECT_NEAR(peak.mass, mass / total, 1e-12);
  EXPECT_NEAR(peak.mean, mean, 1e-9);
  EXPECT_NEAR(peak.sigma, std::sqrt(m2 / mass - mean * mean + 1.0 / 12.0), 1e-6);
}

// The sparse transition products against the dense ones, coefficient for coefficient and
// to the last bit: the prediction's F with two clocks, by odometer and cloning, and at
// constant speed without, on a dense covariance.
TEST(RouteFilter, TransitionProductsEqualTheDenseProductsExactly) {
  TightParameters p;
  for (const bool odometer : {true, false}) {
    RouteFilter f(2, p);
    const StateMatrix F =
        f.predict(0.5, odometer ? std::optional<double>(6.25) : std::nullopt, odometer);
    const Eigen::Index n = F.rows();
    EXPECT_EQ(n, 8);
    const Eigen::MatrixXd a = Eigen::MatrixXd::Random(n, n);
    const StateMatrix m = a * a.transpose() + Eigen::MatrixXd::Identity(n, n);
    const SparseTransition sparse(F);
    const StateMatrix fm = sparse.times(m), fmf = sparse.sandwich(m);
    const StateMatrix dense_fm = F.lazyProduct(m), dense_fmf = sandwich(F, m, F);
    EXPECT_TRUE(fm.cwiseEqual(dense_fm).all()) << "odometer " << odometer;
    EXPECT_TRUE(fmf.cwiseEqual(dense_fmf).all()) << "odometer " << odometer;
    EXPECT_NEAR((fmf - F * m * F.transpose()).cwiseAbs().maxCoeff(), 0.0, 1e-12);
  }
}

// A random walk observed directly: with a lag longer than the trip the block smoother is
// the full RTS smoother, computed here by its textbook recursion over the whole series.
TEST(BlockSmoother, EqualsTheFullRtsSmootherWhenTheLagCoversTheTrip) {
  const int n = 40;
  const double q = 0.3, r = 2.0;
  std::vector<double> z(n);
  for (int k = 0; k < n; ++k) z[k] = std::sin(0.3 * k) * 5.0 + (k % 3) * 0.7;
  std::vector<double> xf(n), pf(n), xp(n), pp(n);
  double x = z[0], p = r;
  xf[0] = x;
  pf[0] = p;
  for (int k = 1; k < n; ++k) {
    xp[k] = x;
    pp[k] = p + q;
    const double gain = pp[k] / (pp[k] + r);
    x = xp[k] + gain * (z[k] - xp[k]);
    p = (1 - gain) * pp[k];
    xf[k] = x;
    pf[k] = p;
  }
  std::vector<double> xs(n), ps(n);
  xs[n - 1] = xf[n - 1];
  ps[n - 1] = pf[n - 1];
  for (int k = n - 2; k >= 0; --k) {
    const double g = pf[k] / pp[k + 1];
    xs[k] = xf[k] + g * (xs[k + 1] - xp[k + 1]);
    ps[k] = pf[k] + g * g * (ps[k + 1] - pp[k + 1]);
  }
  // The bound's covariance, kept at three times P by the filter: its lasting two thirds stay
  // as filtered beside the smoothed P.
  std::vector<double> got_x, got_p, got_b;
  BlockSmoother<int> smoother(1e6, [&](const int&, const Gaussian& s) {
    got_x.push_back(s.x[0]);
    got_p.push_back(s.P(0, 0));
    got_b.push_back(s.B(0, 0));
  });
  const auto gaussian = [](double mean, double var) {
    return Gaussian{Eigen::VectorXd::Constant(1, mean),
                    Eigen::MatrixXd::Constant(1, 1, var),
                    Eigen::MatrixXd::Constant(1, 1, 3.0 * var),
                    {}};
  };
  const GpsTime t0 = GpsTime::fromCalendar({2024, 3, 12, 9, 0, 0.0});
  smoother.start(t0, gaussian(xf[0], pf[0]), 0);
  for (int k = 1; k < n; ++k) {
    smoother.add(t0 + double(k), gaussian(xf[k], pf[k]), gaussian(xp[k], pp[k]),
                 Eigen::MatrixXd::Identity(1, 1), k);
  }
  smoother.flush();
  ASSERT_EQ(got_x.size(), static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) {
    EXPECT_NEAR(got_x[k], xs[k], 1e-12) << k;
    EXPECT_NEAR(got_p[k], ps[k], 1e-12) << k;
    EXPECT_NEAR(got_b[k], ps[k] + 2.0 * pf[k], 1e-11) << k;
  }
}

// A receiver clock jump of 1 ms (299792.458 m) at epoch 10 of 20: the filter releases its
// clock there, and the smoother joins the epochs through the released prediction. Each
// epoch a direct chainage reading and a range (chainage + clock), both of sigma 1 m. The
// smoothed clock before the jump stays within a metre of the truth instead of being drawn
// after the jump, and no smoothed chainage variance exceeds its filtered one.
TEST(BlockSmoother, DoesNotCarryAClockJumpBack) {
  TightParameters p;
  p.robust_loss = RobustLoss::huber;
  p.robust_c = 100.0;  // every weight 1
  RouteFilter f(1, p);
  const auto clockAt = [](int k) { return 100.0 + 0.5 * k - (k >= 10 ? 299792.458 : 0.0); };
  struct Out {
    double s, clock, p_smoothed;
  };
  std::vector<Out> got;
  std::vector<double> p_filtered;
  BlockSmoother<int> smoother(1e6, [&](const int&, const Gaussian& g) {
    got.push_back({g.x[kChainage], g.x[kFirstClock], g.P(kChainage, kChainage)});
  });
  const GpsTime t0 = GpsTime::fromCalendar({2024, 3, 12, 9, 0, 0.0});
  for (int k = 0; k < 20; ++k) {
    const double noise = (k % 3 - 1) * 0.3;
    const double z_s = 10.0 * k + noise, z_range = 10.0 * k + clockAt(k) - noise;
    PredictionLink link;
    if (k == 0) {
      Gaussian g;
      g.x = Eigen::VectorXd::Zero(f.dimension());
      g.x[kScale] = 1.0;
      g.P = Eigen::MatrixXd::Identity(f.dimension(), f.dimension()) * 1e4;
      f.reset(g);
    } else {
      link.F = f.predict(1.0, 10.0, false);
      link.predicted = f.state();
    }
    if (k == 10) f.releaseClocks(1e5, link);
    Eigen::VectorXd start = f.state().x;
    start[kFirstClock] = z_range - z_s;  // the clock the range gives, as the estimator profiles it
    f.update(
        [&](const Eigen::VectorXd& x, Linearisation& m) {
          m.residual = Eigen::Vector2d(z_s - x[kChainage], z_range - x[kChainage] - x[kFirstClock]);
          m.H = Eigen::MatrixXd::Zero(2, x.size());
          m.H(0, kChainage) = m.H(1, kChainage) = m.H(1, kFirstClock) = 1.0;
          m.sigma = Eigen::VectorXd::Ones(2);
        },
        start, 1.0);
    p_filtered.push_back(f.state().P(kChainage, kChainage));
    if (k == 0) {
      smoother.start(t0, f.state(), k);
    } else {
      smoother.add(t0 + double(k), f.state(), link.predicted, link.F, k);
    }
  }
  smoother.flush();
  ASSERT_EQ(got.size(), 20u);
  for (int k = 0; k < 20; ++k) {
    EXPECT_NEAR(got[k].s, 10.0 * k, 1.0) << k;
    EXPECT_NEAR(got[k].clock, clockAt(k), 1.0) << k;
    EXPECT_LE(got[k].p_smoothed, p_filtered[k] + 1e-9) << k;
  }
}

// With a short lag every epoch is delivered once, in time order, and only once at least the
// lag of later epochs has been seen: memory is bounded by the lag, not the trip.
TEST(BlockSmoother, AShortLagDeliversEveryEpochInOrder) {
  std::vector<int> order;
  BlockSmoother<int> smoother(5.0, [&](const int& k, const Gaussian&) { order.push_back(k); });
  const GpsTime t0 = GpsTime::fromCalendar({2024, 3, 12, 9, 0, 0.0});
  const Gaussian g{Eigen::VectorXd::Zero(1), Eigen::MatrixXd::Identity(1, 1), {}, {}};
  smoother.start(t0, g, 0);
  for (int k = 1; k < 100; ++k) {
    smoother.add(t0 + double(k), g, g, Eigen::MatrixXd::Identity(1, 1), k);
    if (!order.empty()) {
      EXPECT_LE(order.back(), k - 5);  // at least the lag behind
    }
  }
  smoother.flush();
  ASSERT_EQ(order.size(), 100u);
  for (int k = 0; k < 100; ++k) EXPECT_EQ(order[k], k);
}

}  // namespace
