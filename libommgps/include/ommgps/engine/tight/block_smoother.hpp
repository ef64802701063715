#pragma once
// The Rauch-Tung-Striebel smoother of the route filter, in bounded memory (ALGORITHMS.md 12):
//
//   x_k|N = x_k|k + G_k (x_k+1|N - x_k+1|k),   P_k|N = P_k|k + G_k (P_k+1|N - P_k+1|k) G_k',
//   G_k = P_k|k F_k+1' P_k+1|k^-1,
//
// The bound's covariance B (where the filter keeps one) is P's share smoothed and the rest
// as filtered, B_k|N = P_k|N + (B_k|k - P_k|k): smoothing averages the errors P counts as new
// at each epoch, not those that last longer than the data it averages over (GNSS errors of
// seconds, the route line's offset), which the forward and backward data share.
//
// Filtered epochs are held until they span twice the lag; then one backward pass runs from
// the newest and the older half is delivered, each epoch smoothed by at least `lag` seconds
// of later data. The newer half stays to be smoothed again by what follows, so each epoch
// costs about two backward steps and memory is bounded by the lag, not the trip.

#include <Eigen/Cholesky>
#include <deque>
#include <functional>

#include "ommgps/core/gps_time.hpp"
#include "ommgps/engine/tight/route_filter.hpp"

namespace ommgps::engine {

template <class Payload>
class BlockSmoother {
 public:
  using Sink = std::function<void(const Payload&, const Gaussian& smoothed)>;
  BlockSmoother(double lag_s, Sink sink) : lag_s_(lag_s), sink_(std::move(sink)) {}

  // The first epoch of a chain (after the filter's (re)start): nothing links it to the one
  // before, which flush() must have delivered.
  void start(const GpsTime& t, const Gaussian& filtered, Payload payload) {
    held_.push_back({t, filtered, {}, {}, {}, std::move(payload)});
  }
  // The next epoch: F the transition from the previous one, predicted its prediction.
  void add(const GpsTime& t, const Gaussian& filtered, const Gaussian& predicted,
           const StateMatrix& F, Payload payload) {
    held_.push_back({t, filtered, predicted, F, {}, std::move(payload)});
    if (held_.back().t - held_.front().t >= 2 * lag_s_) deliver(held_.back().t - lag_s_);
  }
  // Delivers every epoch held (the chain ends: a restart or the end of the trip).
  void flush() {
    if (!held_.empty()) deliver(held_.back().t);
    held_.clear();
  }

 private:
  struct Epoch {
    GpsTime t;
    Gaussian filtered, predicted;  // predicted: from the previous epoch (none for the first)
    StateMatrix F;
    StateMatrix G;  // gain towards the next epoch, computed once
    Payload payload;
  };

  // One backward pass; delivers and drops the epochs at or before `until`.
  void deliver(const GpsTime& until) {
    // Each epoch is smoothed in place, from the next one's smoothed state: a Gaussian's
    // matrices live in it, so every copy saved is a few kilobytes.
    std::vector<Gaussian> smoothed(held_.size());
    smoothed.back() = held_.back().filtered;
    for (std::size_t k = held_.size() - 1; k-- > 0;) {
      Epoch& e = held_[k];
      const Epoch& next = held_[k + 1];
      if (e.G.size() == 0) {
        const StateMatrix FP = SparseTransition(next.F).times(e.filtered.P);
        e.G = next.predicted.P.ldlt().solve(FP).transpose();
      }
      const Gaussian& s = smoothed[k + 1];
      Gaussian& prev = smoothed[k];
      prev.x = e.filtered.x + e.G * (s.x - next.predicted.x);
      prev.P = e.filtered.P + sandwich(e.G, s.P - next.predicted.P, e.G);
      if (e.filtered.B.size() > 0) prev.B = prev.P + (e.filtered.B - e.filtered.P);
    }
    std::size_t n = 0;
    while (n < held_.size() && held_[n].t <= until) {
      sink_(held_[n].payload, smoothed[n]);
      ++n;
    }
    held_.erase(held_.begin(), held_.begin() + static_cast<long>(n));
  }

  double lag_s_;
  Sink sink_;
  std::deque<Epoch> held_;
};

}  // namespace ommgps::engine
