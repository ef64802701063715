#include "ommgps/engine/tight/route_filter.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <utility>
#include <vector>

namespace ommgps::engine {
namespace {

// m (m/s, 1 for the scale): a Gauss-Newton step this small leaves the robust weights as
// they are, so further iterations would not change the update.
constexpr double kConverged = 1e-5;

// H' W H and H' W r, row by row over each row's non-zero columns: a row has at most four
// (chainage or speed, a clock or the drift, the clones), so this is a fraction of the dense
// products' work on a state of nine and some seventy rows.
void normalEquations(const Linearisation& m, const Eigen::VectorXd& w, Eigen::MatrixXd& N,
                     Eigen::VectorXd& b) {
  const Eigen::Index n = m.H.cols();
  N.setZero(n, n);
  b.setZero(n);
  std::vector<Eigen::Index> nonzero;
  nonzero.reserve(static_cast<std::size_t>(n));
  for (Eigen::Index j = 0; j < m.H.rows(); ++j) {
    if (w[j] == 0.0) continue;  // gated
    nonzero.clear();
    for (Eigen::Index c = 0; c < n; ++c) {
      if (m.H(j, c) != 0.0) nonzero.push_back(c);
    }
    for (const Eigen::Index a : nonzero) {
      const double wa = w[j] * m.H(j, a);
      b[a] += wa * m.residual[j];
      for (const Eigen::Index c : nonzero) N(a, c) += wa * m.H(j, c);
    }
  }
}

}  // namespace

void restartElement(Gaussian& g, int i, double variance) {
  for (Eigen::MatrixXd* m : {&g.P, &g.B}) {
    if (m->size() == 0) continue;
    m->row(i).setZero();
    m->col(i).setZero();
    (*m)(i, i) = variance;
  }
  if (g.offset_cov.size() > 0) g.offset_cov[i] = 0.0;
}

RouteFilter::RouteFilter(int clocks, const TightParameters& params, TurnFn turn)
    : clocks_(clocks), p_(params), turn_(std::move(turn)) {
  const int n = clocks > 0 ? clonedClockIndex(clocks) + 1 : kClockDrift;
  state_.x = Eigen::VectorXd::Zero(n);
  state_.P = Eigen::MatrixXd::Identity(n, n);
  state_.B = state_.P;
  state_.offset_cov = Eigen::VectorXd::Zero(n);
}

void RouteFilter::reset(const Gaussian& g) {
  state_ = g;
  if (state_.B.size() == 0) state_.B = g.P;
  if (state_.offset_cov.size() == 0) state_.offset_cov = Eigen::VectorXd::Zero(g.x.size());
}

Eigen::MatrixXd RouteFilter::predict(double dt, std::optional<double> dd, bool clone) {
  const int n = dimension();
  const double from_s = state_.x[kChainage];
  Eigen::MatrixXd F = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(n, n);
  if (dd) {
    // s += scale * dd; the speed is the step's, refined by Doppler.
    F(kChainage, kScale) = *dd;
    F(kSpeed, kSpeed) = 0.0;
    F(kSpeed, kScale) = *dd / dt;
    Q(kChainage, kChainage) = std::pow(p_.odo_sigma_m + p_.odo_sigma_frac * std::fabs(*dd), 2);
    Q(kSpeed, kSpeed) = p_.speed_rw_mps * p_.speed_rw_mps * dt;
  } else {
    F(kChainage, kSpeed) = dt;
    const double q = p_.accel_sigma_mps2 * p_.accel_sigma_mps2;
    Q(kChainage, kChainage) = q * dt * dt * dt / 3.0;
    Q(kChainage, kSpeed) = Q(kSpeed, kChainage) = q * dt * dt / 2.0;
    Q(kSpeed, kSpeed) = q * dt;
  }
  Q(kScale, kScale) = p_.scale_rw * p_.scale_rw * dt;
  if (clocks_ > 0) {
    Q(kClockDrift, kClockDrift) = p_.clock_drift_rw_mps * p_.clock_drift_rw_mps * dt;
    for (int c = kFirstClock; c < clonedChainage(); ++c) {
      F(c, kClockDrift) = dt;
      Q(c, c) = p_.clock_rw_m * p_.clock_rw_m * dt;
    }
    if (clone) {
      F.row(clonedChainage()) = Eigen::RowVectorXd::Unit(n, kChainage);
      F.row(clonedClock()) = Eigen::RowVectorXd::Unit(n, kFirstClock);
    }
  }
  state_.x = F * state_.x;  // the model is linear in the state
  state_.P = F * state_.P * F.transpose() + Q;
  const double turn = turn_ ? turn_(from_s, state_.x[kChainage]) : 0.0;
  // At a bend the vehicle drives offset x turn more or less than the line. B counts that
  // exactly; the filter lets the chainage slip by a share of it, so that the pseudoranges
  // can take up what the odometer and the carriers cannot know.
  const double slip = p_.bend_slip_share * p_.route_sigma_m * turn;
  state_.P(kChainage, kChainage) += slip * slip;
  predictBound(F, Q, turn, std::fabs(state_.x[kChainage] - from_s), dd, dt);
  return F;
}

// With e' = F e + G offset + w and the offset a Gauss-Markov process along the route:
//   B' = F B F' + Q + F c G' + G c' F' + var G G',   c' = phi (F c + var G),
// where c = cov(e, offset), G = -turn on the chainage (a vehicle `offset` left of the line
// drives offset x turn less than it at a left bend) and on the odometer's speed, and
// phi = exp(-|ds| / route_error_length_m).
void RouteFilter::predictBound(const Eigen::MatrixXd& F, const Eigen::MatrixXd& Q, double turn,
                               double moved_m, std::optional<double> dd, double dt) {
  const double var = p_.route_sigma_m * p_.route_sigma_m;
  Eigen::VectorXd G = Eigen::VectorXd::Zero(dimension());
  G[kChainage] = -turn;
  if (dd) G[kSpeed] = -turn / dt;
  const Eigen::VectorXd Fc = F * state_.offset_cov;
  state_.B = F * state_.B * F.transpose() + Q + Fc * G.transpose() + G * Fc.transpose() +
             var * G * G.transpose();
  const double phi = std::exp(-moved_m / p_.route_error_length_m);
  state_.offset_cov = phi * (Fc + var * G);
}

void RouteFilter::releaseClocks(double sigma_m) {
  for (int c = kFirstClock; c < dimension(); ++c) {
    if (c != clonedChainage()) restartElement(state_, c, sigma_m * sigma_m);
  }
}

double RouteFilter::weight(double u) const {
  const double a = std::fabs(u) / p_.robust_c;
  if (p_.robust_loss == RobustLoss::huber) return a <= 1.0 ? 1.0 : 1.0 / a;
  return 1.0 / (1.0 + a * a);
}

UpdateResult RouteFilter::update(const MeasurementModelFn& model,
                                 const std::optional<Eigen::VectorXd>& start, double error_factor) {
  const Eigen::VectorXd& x_pred = state_.x;
  const Eigen::LDLT<Eigen::MatrixXd> prior(state_.P);
  const Eigen::MatrixXd info_pred =
      prior.solve(Eigen::MatrixXd::Identity(dimension(), dimension()));
  Eigen::VectorXd x = start ? *start : x_pred;
  Linearisation m;
  UpdateResult r;
  Eigen::MatrixXd info;
  Eigen::VectorXd b, w;
  bool converged = false;
  for (int it = 0; it <= p_.irls_iterations; ++it) {
    model(x, m);
    const Eigen::Index rows = m.residual.size();
    r.weight.resize(rows);
    r.used.assign(rows, false);
    for (Eigen::Index j = 0; j < rows; ++j) {
      const double u = m.residual[j] / (m.scale.size() > 0 ? m.scale[j] : m.sigma[j]);
      r.used[j] = std::fabs(u) <= p_.gate_sigmas;
      r.weight[j] = r.used[j] ? weight(u) : 0.0;
    }
    w = r.weight.array() / m.sigma.array().square();
    normalEquations(m, w, info, b);
    info += info_pred;
    // The last pass only refreshes weights and info: after the iterations, or once a step
    // moved no element by more than kConverged.
    if (it == p_.irls_iterations || converged) break;
    const Eigen::VectorXd step = info.ldlt().solve(b - info_pred * (x - x_pred));
    x += step;
    converged = step.lpNorm<Eigen::Infinity>() < kConverged;
  }
  r.residual = m.residual;
  const Eigen::MatrixXd P = info.ldlt().solve(Eigen::MatrixXd::Identity(dimension(), dimension()));
  if (!x.allFinite() || !P.allFinite()) {  // a degenerate update: keep the prediction
    r.weight.setZero();
    r.used.assign(r.used.size(), false);
    return r;
  }
  updateBound(m, w, P, info, info_pred, error_factor);
  state_.x = x;
  state_.P = P;
  return r;
}

// e+ = (I - K H) e + K (J offset + v) with the final gain K = P+ H' W, where
// I - K H = P+ info_pred and K R K' = P+ H' W H P+ (R the rows' variance without the
// offset's share, times error_factor). With a = info_pred c and g = H' W J:
//   B+ = P+ (info_pred B info_pred + factor H' W H + a g' + g a' + var g g') P+,
//   c+ = P+ (a + var g).
void RouteFilter::updateBound(const Linearisation& m, const Eigen::VectorXd& w,
                              const Eigen::MatrixXd& P, const Eigen::MatrixXd& info,
                              const Eigen::MatrixXd& info_pred, double error_factor) {
  const double var = p_.route_sigma_m * p_.route_sigma_m;
  Eigen::MatrixXd white = info - info_pred;
  Eigen::VectorXd g = Eigen::VectorXd::Zero(dimension());
  if (m.offset.size() > 0) {
    // Each row's own share of its variance, without the offset's.
    const Eigen::VectorXd own =
        (1.0 - m.offset_var.array() / m.sigma.array().square()).max(0.0).matrix();
    Eigen::VectorXd unused;
    normalEquations(m, w.cwiseProduct(own), white, unused);
    g = m.H.transpose() * w.cwiseProduct(m.offset);
  }
  const Eigen::VectorXd a = info_pred * state_.offset_cov;
  state_.B = P *
             (info_pred * state_.B * info_pred + error_factor * white + a * g.transpose() +
              g * a.transpose() + var * g * g.transpose()) *
             P;
  state_.offset_cov = P * (a + var * g);
}

}  // namespace ommgps::engine
