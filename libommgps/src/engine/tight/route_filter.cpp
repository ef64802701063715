#include "ommgps/engine/tight/route_filter.hpp"

#include <Eigen/Cholesky>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <utility>
#include <vector>

namespace ommgps::engine {
namespace {

// m (m/s, 1 for the scale): a Gauss-Newton step this small leaves the robust weights as
// they are, so further iterations would not change the update.
constexpr double kConverged = 1e-5;

// Each row's columns of H that may be non-zero, bit c for column c: as the model gave them,
// else found column by column, along H's storage, as one bit each (kept between calls).
const std::vector<std::uint32_t>& rowColumns(const Linearisation& m) {
  const Eigen::Index n = m.H.cols(), rows = m.H.rows();
  if (m.columns.size() == static_cast<std::size_t>(rows)) return m.columns;
  thread_local std::vector<std::uint32_t> found;
  found.assign(static_cast<std::size_t>(rows), 0);
  for (Eigen::Index c = 0; c < n; ++c) {
    for (Eigen::Index j = 0; j < rows; ++j) found[j] |= std::uint32_t{m.H(j, c) != 0.0} << c;
  }
  return found;
}

// Row j's non-zero columns and their values of H, in locals the stores of the callers
// cannot alias: the compiler then keeps them in registers instead of reloading H's through
// its stride. Returns how many.
int rowEntries(const Linearisation& m, Eigen::Index j, std::uint32_t columns,
               std::array<Eigen::Index, kMaxDimension>& nonzero,
               std::array<double, kMaxDimension>& h) {
  int count = 0;
  for (std::uint32_t bits = columns; bits != 0; bits &= bits - 1) {
    nonzero[count] = __builtin_ctz(bits);
    h[count] = m.H(j, nonzero[count]);
    ++count;
  }
  return count;
}

// H' W H and H' W r, row by row over each row's non-zero columns: a row has at most four
// (chainage or speed, a clock or the drift, the clones), so this is a fraction of the dense
// products' work on a state of nine and some seventy rows. A column given that is zero adds
// zeros (the residuals and H are finite where weighted).
void normalEquations(const Linearisation& m, const Eigen::VectorXd& w, StateMatrix& N,
                     StateVector& b) {
  const Eigen::Index n = m.H.cols(), rows = m.H.rows();
  N.setZero(n, n);
  b.setZero(n);
  const std::vector<std::uint32_t>& columns = rowColumns(m);
  std::array<Eigen::Index, kMaxDimension> nonzero;
  std::array<double, kMaxDimension> h;
  for (Eigen::Index j = 0; j < rows; ++j) {
    if (w[j] == 0.0) continue;  // gated
    const int count = rowEntries(m, j, columns[j], nonzero, h);
    const double wj = w[j], rj = m.residual[j];
    for (int i = 0; i < count; ++i) {
      const double wa = wj * h[i];
      double* row = N.data() + nonzero[i];  // N(a, c) = row[c * stride], a = nonzero[i]
      b[nonzero[i]] += wa * rj;
      for (int k = 0; k < count; ++k) row[nonzero[k] * N.outerStride()] += wa * h[k];
    }
  }
}

// Each row's leverage w H P H', over its non-zero columns as the normal equations.
Eigen::VectorXd leverages(const Linearisation& m, const Eigen::VectorXd& w, const StateMatrix& P) {
  const Eigen::Index rows = m.H.rows();
  const std::vector<std::uint32_t>& columns = rowColumns(m);
  std::array<Eigen::Index, kMaxDimension> nonzero;
  std::array<double, kMaxDimension> h;
  Eigen::VectorXd out = Eigen::VectorXd::Zero(rows);
  for (Eigen::Index j = 0; j < rows; ++j) {
    if (w[j] == 0.0) continue;
    const int count = rowEntries(m, j, columns[j], nonzero, h);
    double sum = 0.0;
    for (int a = 0; a < count; ++a) {
      for (int c = 0; c < count; ++c) sum += h[a] * P(nonzero[a], nonzero[c]) * h[c];
    }
    out[j] = w[j] * sum;
  }
  return out;
}

// The relative jitter of a diagonal that rounding has left only semidefinite.
constexpr double kJitter = 1e-9;

// Solves with a covariance or information matrix by Cholesky, the quickest factorisation of
// a positive definite one. Where rounding has left one only semidefinite (an element and its
// clone equal), each diagonal element grown by kJitter of itself makes it definite again:
// the pair then moves together, as its correlation says, where LDLT's pivoting would drop
// the direction it lost.
class SymmetricSolver {
 public:
  explicit SymmetricSolver(const StateMatrix& m) { compute(m); }
  SymmetricSolver& compute(const StateMatrix& m) {
    if (llt_.compute(m).info() != Eigen::Success) {
      StateMatrix jittered = m;
      jittered.diagonal() *= 1.0 + kJitter;
      failed_ = failed_ || llt_.compute(jittered).info() != Eigen::Success;
    }
    return *this;
  }
  template <typename Plain>  // StateMatrix or StateVector
  Plain solve(const Plain& b) const {
    return llt_.solve(b);
  }
  // A matrix was indefinite even jittered: the solutions since are not to be used (a failed
  // Cholesky solves with a partial factor, to finite numbers).
  bool failed() const { return failed_; }

 private:
  Eigen::LLT<StateMatrix> llt_;
  bool failed_ = false;
};

// The robust weight loss'(u) / u of a normalised residual u. Here, not a member: with internal
// linkage the compiler inlines it into the update's loop over rows and iterations.
double robustWeight(double u, const TightParameters& p) {
  const double a = std::fabs(u) / p.robust_c;
  if (p.robust_loss == RobustLoss::huber) return a <= 1.0 ? 1.0 : 1.0 / a;
  return 1.0 / (1.0 + a * a);
}

// e+ = (I - K H) e + K (J offset + v) with the final gain K = P+ H' W, where
// I - K H = P+ info_pred and K R K' = P+ H' W H P+ (R the rows' variance without the
// offset's share, times error_factor). With a = info_pred c and g = H' W J:
//   B+ = P+ (info_pred B info_pred + factor H' W H + a g' + g a' + var g g') P+,
//   c+ = P+ (a + var g),
// var the offset's variance.
void updateBound(const Linearisation& m, const Eigen::VectorXd& w, const StateMatrix& P,
                 const StateMatrix& info, const StateMatrix& info_pred, double error_factor,
                 double var, Gaussian& state) {
  StateMatrix white;  // H' W H over the rows' own share of their variance
  StateVector g = StateVector::Zero(P.rows());
  if (m.offset.size() > 0) {
    const Eigen::VectorXd own =
        (1.0 - m.offset_var.array() / m.sigma.array().square()).max(0.0).matrix();
    StateVector unused;
    normalEquations(m, w.cwiseProduct(own), white, unused);
    g = m.H.transpose() * w.cwiseProduct(m.offset);
  } else {
    white = info - info_pred;  // no row sees the offset: all of it is their own
  }
  const StateVector a = info_pred * state.offset_cov;
  const StateMatrix inner = sandwich(info_pred, state.B, info_pred) + error_factor * white +
                            a * g.transpose() + g * a.transpose() + var * g * g.transpose();
  state.B = sandwich(P, inner, P);
  state.offset_cov = P * (a + var * g);
}

}  // namespace

SparseTransition::SparseTransition(const StateMatrix& F) : F_(F) {
  for (Eigen::Index k = 0; k < F.cols(); ++k) {
    for (Eigen::Index i = 0; i < F.rows(); ++i) {
      if (F(i, k) != 0.0) column_[i][count_[i]++] = k;
    }
  }
}

StateMatrix SparseTransition::times(const StateMatrix& m) const {
  StateMatrix out(F_.rows(), m.cols());
  for (Eigen::Index j = 0; j < m.cols(); ++j) {
    for (Eigen::Index i = 0; i < F_.rows(); ++i) {
      double sum = 0.0;
      for (int c = 0; c < count_[i]; ++c) sum += F_(i, column_[i][c]) * m(column_[i][c], j);
      out(i, j) = sum;
    }
  }
  return out;
}

StateMatrix SparseTransition::sandwich(const StateMatrix& m) const {
  const StateMatrix fm = times(m);
  StateMatrix out(fm.rows(), F_.rows());
  for (Eigen::Index j = 0; j < F_.rows(); ++j) {  // column j of (F m) F' takes F's row j
    for (Eigen::Index i = 0; i < fm.rows(); ++i) {
      double sum = 0.0;
      for (int c = 0; c < count_[j]; ++c) sum += fm(i, column_[j][c]) * F_(j, column_[j][c]);
      out(i, j) = sum;
    }
  }
  return out;
}

void restartElement(Gaussian& g, int i, double variance) {
  for (StateMatrix* m : {&g.P, &g.B}) {
    if (m->size() == 0) continue;
    m->row(i).setZero();
    m->col(i).setZero();
    (*m)(i, i) = variance;
  }
  if (g.offset_cov.size() > 0) g.offset_cov[i] = 0.0;
}

RouteFilter::RouteFilter(int clocks, const TightParameters& params, TurnFn turn)
    : clocks_(clocks), p_(params), turn_(std::move(turn)) {
  if (clocks > kMaxClocks) throw std::invalid_argument("more clocks than systems");
  const int n = clocks > 0 ? clonedClockIndex(clocks) + 1 : kClockDrift;
  state_.x = StateVector::Zero(n);
  state_.P = StateMatrix::Identity(n, n);
  state_.B = state_.P;
  state_.offset_cov = StateVector::Zero(n);
}

// The line's own along error is a Gauss-Markov process too (route_sigma_m over
// route_error_length_m): between two chainages the line's length departs from the distance
// driven by the difference of its values there, of variance 2 var (1 - exp(-|ds| / L)). A
// moved or simplified line is longer or shorter than the path by metres over its bends and
// curves, which the odometer and the carriers would otherwise carry on as exact.
double lineStepVariance(double moved_m, const TightParameters& p) {
  const double var = p.route_sigma_m * p.route_sigma_m;
  return 2.0 * var * -std::expm1(-moved_m / p.route_error_length_m);
}

void RouteFilter::reset(const Gaussian& g) {
  state_ = g;
  if (state_.B.size() == 0) state_.B = g.P;
  if (state_.offset_cov.size() == 0) state_.offset_cov = StateVector::Zero(g.x.size());
}

StateMatrix RouteFilter::predict(double dt, std::optional<double> dd, bool clone) {
  const int n = dimension();
  const double from_s = state_.x[kChainage];
  StateMatrix F = StateMatrix::Identity(n, n);
  StateMatrix Q = StateMatrix::Zero(n, n);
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
  Q(kChainage, kChainage) += lineStepVariance(std::fabs(state_.x[kChainage] - from_s), p_);
  const SparseTransition sparse(F);
  state_.P = sparse.sandwich(state_.P) + Q;
  const double turn = turn_ ? turn_(from_s, state_.x[kChainage]) : 0.0;
  // At a bend the vehicle drives offset x turn more or less than the line. B counts that
  // exactly; the filter lets the chainage slip by a share of it, so that the pseudoranges
  // can take up what the odometer and the carriers cannot know.
  const double slip = p_.bend_slip_share * p_.route_sigma_m * turn;
  state_.P(kChainage, kChainage) += slip * slip;
  predictBound(sparse, Q, turn, std::fabs(state_.x[kChainage] - from_s), dd, dt);
  return F;
}

// With e' = F e + G offset + w and the offset a Gauss-Markov process along the route:
//   B' = F B F' + Q + F c G' + G c' F' + var G G',   c' = phi (F c + var G),
// where c = cov(e, offset), G = -turn on the chainage (a vehicle `offset` left of the line
// drives offset x turn less than it at a left bend) and on the odometer's speed, and
// phi = exp(-|ds| / route_error_length_m).
void RouteFilter::predictBound(const SparseTransition& F, const StateMatrix& Q, double turn,
                               double moved_m, std::optional<double> dd, double dt) {
  const double var = p_.route_sigma_m * p_.route_sigma_m;
  StateVector G = StateVector::Zero(dimension());
  G[kChainage] = -turn;
  if (dd) G[kSpeed] = -turn / dt;
  const StateVector Fc = F.matrix() * state_.offset_cov;
  state_.B =
      F.sandwich(state_.B) + Q + Fc * G.transpose() + G * Fc.transpose() + var * G * G.transpose();
  const double phi = std::exp(-moved_m / p_.route_error_length_m);
  state_.offset_cov = phi * (Fc + var * G);
}

void RouteFilter::releaseClocks(double sigma_m, PredictionLink& link) {
  const bool linked = link.F.size() > 0;
  for (int c = kFirstClock; c < dimension(); ++c) {
    if (c == clonedChainage()) continue;
    restartElement(state_, c, sigma_m * sigma_m);
    if (!linked) continue;
    restartElement(link.predicted, c, sigma_m * sigma_m);
    link.F.row(c).setZero();
  }
}

UpdateResult RouteFilter::update(const MeasurementModelFn& model,
                                 const std::optional<Eigen::VectorXd>& start, double error_factor) {
  const Eigen::Index n = dimension();
  const StateVector x_pred = state_.x;
  const StateMatrix identity = StateMatrix::Identity(n, n);
  SymmetricSolver solver(state_.P);
  const StateMatrix info_pred = solver.solve(identity);
  Eigen::VectorXd x = start ? *start : Eigen::VectorXd(state_.x);
  Linearisation& m = linearisation_;
  UpdateResult r;
  StateMatrix info;
  StateVector b;
  Eigen::VectorXd w;
  bool converged = false;
  for (int it = 0; it <= p_.irls_iterations; ++it) {
    model(x, m);
    const Eigen::Index rows = m.residual.size();
    r.weight.resize(rows);
    r.used.assign(rows, false);
    for (Eigen::Index j = 0; j < rows; ++j) {
      const double u = m.residual[j] / (m.scale.size() > 0 ? m.scale[j] : m.sigma[j]);
      const bool used = std::fabs(u) <= p_.gate_sigmas;
      r.used[j] = used;
      r.weight[j] = used ? robustWeight(u, p_) : 0.0;
    }
    w = r.weight.array() / m.sigma.array().square();
    normalEquations(m, w, info, b);
    info += info_pred;
    // The last pass only refreshes weights and info: after the iterations, or once a step
    // moved no element by more than kConverged.
    if (it == p_.irls_iterations || converged) break;
    const StateVector step = solver.compute(info).solve(StateVector(b - info_pred * (x - x_pred)));
    x += step;
    converged = step.lpNorm<Eigen::Infinity>() < kConverged;
  }
  r.residual = m.residual;
  r.sigma = m.sigma;
  const StateMatrix P = solver.compute(info).solve(identity);
  if (solver.failed() || !x.allFinite() || !P.allFinite()) {  // degenerate: keep the prediction
    r.weight.setZero();
    r.used.assign(r.used.size(), false);
    r.leverage = Eigen::VectorXd::Zero(r.weight.size());  // nothing was taken
    return r;
  }
  updateBound(m, w, P, info, info_pred, error_factor, p_.route_sigma_m * p_.route_sigma_m, state_);
  r.leverage = leverages(m, w, P);
  state_.x = x;
  state_.P = P;
  return r;
}

}  // namespace ommgps::engine
