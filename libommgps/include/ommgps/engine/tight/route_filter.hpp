#pragma once
// The state and its Gaussian of the route-constrained estimator (ALGORITHMS.md 12), and the
// two steps of a filter on it: the motion model's prediction, and a robust update by
// iteratively reweighted Gauss-Newton on the posterior cost
//
//   J(x) = (x - x_pred)' P_pred^-1 (x - x_pred) + sum_j w_j (r_j(x) / sigma_j)^2,
//
// where r_j = z_j - h_j(x) and each weight w_j = loss'(u_j) / u_j of the normalised residual
// u_j = r_j / scale_j is refreshed at every iterate (Cauchy or Huber); the scale is the
// row's sigma, or a smaller one where sigma also stands for what the residual should judge
// (a pseudorange's C/N0 factor). A measurement a reflection has moved by many sigmas is voted
// down by the others instead of pulling the state; P_post = (P_pred^-1 + H' W H)^-1 with
// the final weights.
//
// State: chainage s (m, 3D, along the route), speed ds/dt (m/s), odometer scale factor;
// with GNSS also the receiver clock drift (m/s), one clock bias per system (m), and clones
// of the chainage and of the first clock at the last GNSS epoch (stochastic cloning), which
// time-differenced carrier phases relate to the present ones.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "ommgps/engine/tight/tight_parameters.hpp"

namespace ommgps::engine {

enum StateIndex { kChainage = 0, kSpeed = 1, kScale = 2, kClockDrift = 3, kFirstClock = 4 };
// After the `clocks` clock biases: the clones of the chainage and of the first clock.
constexpr int clonedChainageIndex(int clocks) {
  return kFirstClock + clocks;
}
constexpr int clonedClockIndex(int clocks) {
  return kFirstClock + clocks + 1;
}

// One clock per system at most (G, R, E, C, J, S, I). Within this bound the filter's and the
// smoother's matrices live on the stack, where the heap's allocations would cost as much as
// their small products (a state of nine).
constexpr int kMaxClocks = 7;
constexpr int kMaxDimension = clonedClockIndex(kMaxClocks) + 1;
using StateMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxDimension, kMaxDimension>;
using StateVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxDimension, 1>;

// a m b', coefficient by coefficient: at a state of nine that is quicker than the blocked
// product Eigen would choose (from 20 rows + columns + depth on), whose packing dominates.
inline StateMatrix sandwich(const StateMatrix& a, const StateMatrix& m, const StateMatrix& b) {
  const StateMatrix am = a.lazyProduct(m);
  return am.lazyProduct(b.transpose());
}

// A transition F that is mostly zeros (the identity, rates, clone rows), by its non-zero
// coefficients: F m and F m F' sum only those terms, in the order of the dense products
// above, so the results are theirs (but the sign of a zero sum). Some 15 terms a row of 81.
// It refers to F, which must outlive it (one prediction, or one smoother step).
class SparseTransition {
 public:
  explicit SparseTransition(const StateMatrix& F);
  const StateMatrix& matrix() const { return F_; }
  StateMatrix times(const StateMatrix& m) const;     // F m
  StateMatrix sandwich(const StateMatrix& m) const;  // F m F'

 private:
  const StateMatrix& F_;
  std::array<std::array<Eigen::Index, kMaxDimension>, kMaxDimension> column_;  // by row
  std::array<int, kMaxDimension> count_{};
};

struct Gaussian {
  StateVector x;
  StateMatrix P;
  // The covariance of x's actual error (consider analysis): the filter's own gains applied to
  // GNSS errors that stay for seconds, which P counts as new at every epoch. bound95_m and
  // sigma_along_m read it; empty where it is P. B also holds the route line's lateral offset
  // from the vehicle's path (a consider parameter, sigma route_sigma_m): a vehicle beside the
  // line drives offset x turn more or less than the line at each bend, and the pseudoranges
  // see the offset across their lines of sight.
  StateMatrix B;
  // The covariance of x's actual error with the line's offset here (m^2); empty: zero.
  StateVector offset_cov;
};

// Element i of g starts again, uncorrelated, with the variance given (in P and B).
void restartElement(Gaussian& g, int i, double variance);

// A prediction as the smoother joins an epoch to the one before: its transition and the
// Gaussian it gave (both empty at a chain's first epoch).
struct PredictionLink {
  StateMatrix F;
  Gaussian predicted;
};

// m^2: how far the route line's length over moved_m may depart from the distance driven
// there, from its along error (route_sigma_m, Gauss-Markov over route_error_length_m).
double lineStepVariance(double moved_m, const TightParameters& p);

// The measurements of one update at one iterate of the state.
struct Linearisation {
  Eigen::VectorXd residual;  // z - h(x)
  Eigen::MatrixXd H;         // dh/dx
  Eigen::VectorXd sigma;     // > 0
  Eigen::VectorXd scale;     // > 0, the robust loss's scale of each row; empty: sigma
  // dz/d(offset): how each row's measurement moves when the vehicle drives 1 m left of the
  // route line, and the part of sigma^2 that stands for that offset (which B counts through
  // offset instead of as new at every epoch); empty: no row sees the line's offset.
  Eigen::VectorXd offset;
  Eigen::VectorXd offset_var;
  // Each row's columns of H that may be non-zero, bit c for column c: the update's normal
  // equations visit only these. Empty: found from H.
  std::vector<std::uint32_t> columns;
};
using MeasurementModelFn = std::function<void(const Eigen::VectorXd& x, Linearisation& out)>;

struct UpdateResult {
  Eigen::VectorXd residual;  // post-fit, at the final state
  Eigen::VectorXd weight;    // final robust weights; 0 where gated
  std::vector<bool> used;    // within the gate
  Eigen::VectorXd sigma;     // the rows' sigma at the final state
  // Each row's share of its own residual that the state took, w H P H' / sigma^2 (its
  // leverage): its post-fit residual's variance is 1 - this of its error's.
  Eigen::VectorXd leverage;
};

class RouteFilter {
 public:
  // The route line's heading change (rad, left positive) from one chainage to another.
  using TurnFn = std::function<double(double from_s, double to_s)>;

  // clocks: system clock biases in the state (0: no GNSS ranges, no drift either). turn:
  // the line's bends, for the offset's share of B (none: a straight line).
  RouteFilter(int clocks, const TightParameters& params, TurnFn turn = {});

  int dimension() const { return static_cast<int>(state_.x.size()); }
  bool hasClocks() const { return clocks_ > 0; }
  int clocks() const { return clocks_; }
  // Indices of the clones (with clocks only).
  int clonedChainage() const { return clonedChainageIndex(clocks_); }
  int clonedClock() const { return clonedClockIndex(clocks_); }
  const Gaussian& state() const { return state_; }
  // Restarts from g; the bound's covariance from g.B, or P where g has none.
  void reset(const Gaussian& g);

  // Advances by dt (s, > 0) with an odometer step dd (m), or at constant speed without one;
  // clone: the epoch left was a GNSS epoch, whose chainage and clock the clones take (else
  // they keep theirs). Returns the transition matrix F it applied.
  StateMatrix predict(double dt, std::optional<double> dd, bool clone = false);

  // Forgets the clock biases (and the cloned clock): each becomes sigma_m about its value,
  // uncorrelated. After a receiver clock jump the prediction says nothing of them. So does
  // `link`, this epoch's prediction, where F then carries no clock over: a smoother joining
  // the epochs through it neither carries the jump back nor mixes sigma_m^2 into the rest.
  void releaseClocks(double sigma_m, PredictionLink& link);

  // Robust update from the model; start: the first iterate (nullopt: the prediction).
  // error_factor: the variance of the measurements' actual error over the model's, as the
  // bound's covariance B takes them (>= 1 where their errors stay longer than the model
  // assumes).
  UpdateResult update(const MeasurementModelFn& model,
                      const std::optional<Eigen::VectorXd>& start = std::nullopt,
                      double error_factor = 1.0);

 private:
  void predictBound(const SparseTransition& F, const StateMatrix& Q, double turn, double moved_m,
                    std::optional<double> dd, double dt);

  int clocks_;
  const TightParameters& p_;
  TurnFn turn_;
  Gaussian state_;
  Linearisation linearisation_;  // update()'s, kept: its storage outlives the epoch
};

}  // namespace ommgps::engine
