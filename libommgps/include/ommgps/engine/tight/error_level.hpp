#pragma once
// The pseudoranges' actual error level against their sigma model, measured from the
// post-fit residuals u = residual / sigma, their robust weights w and leverages h: the
// long-run sum of each satellite's w u (its own earlier epochs within lag_s, in a Bartlett
// window), pooled over the satellites, over what the model expects of it, sum w^2 (1 - h).
// It is the robust estimate's sandwich covariance over the model's, with errors that stay
// for seconds counted: multipath and reflections in a street change slowly, which a level of
// one epoch would not see. A model that is right gives 1. Exponentially weighted over
// window_s, so that it follows a street into the open and back. Memory: lag_s of each
// source tracked.

#include <deque>
#include <map>
#include <optional>

#include "ommgps/core/gps_time.hpp"

namespace ommgps::engine {

class ErrorLevel {
 public:
  ErrorLevel(double window_s, double lag_s) : window_s_(window_s), lag_s_(lag_s) {}

  // Starts an epoch (later than the last): the sums so far fade by exp(-dt / window_s).
  void nextEpoch(const GpsTime& time);
  // One row of the epoch from source (a satellite, or the fixes), whose earlier rows its
  // residual is summed with; weight 0: gated. leverage: the share of its residual the state
  // took.
  void add(int source, double residual, double sigma, double weight, double leverage);
  // 1 until a weighted row has been added; never below 0.
  double level() const;

 private:
  struct Earlier {
    GpsTime time;
    double value;  // w u
  };
  double window_s_, lag_s_;
  std::optional<GpsTime> time_;
  double squares_ = 0.0;                        // the long-run sum of (w u)^2, faded
  double expected_ = 0.0;                       // sum w^2 (1 - h), faded
  std::map<int, std::deque<Earlier>> earlier_;  // by source
};

}  // namespace ommgps::engine
