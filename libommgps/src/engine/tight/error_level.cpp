#include "ommgps/engine/tight/error_level.hpp"

#include <algorithm>
#include <cmath>

namespace ommgps::engine {

void ErrorLevel::nextEpoch(const GpsTime& time) {
  if (time_) {
    const double fade = window_s_ > 0.0 ? std::exp(-(time - *time_) / window_s_) : 0.0;
    squares_ *= fade;
    expected_ *= fade;
  }
  time_ = time;
}

// Each earlier value of the satellite within lag_s adds its product twice (both sides of
// the lag) in a Bartlett window, 1 - lag / lag_s, which keeps the long-run sum's expectation
// positive.
void ErrorLevel::add(int source, double residual, double sigma, double weight, double leverage) {
  const double v = weight * residual / sigma;
  std::deque<Earlier>& seen = earlier_[source];
  while (!seen.empty() && *time_ - seen.front().time >= lag_s_) seen.pop_front();
  double sum = v * v;
  for (const Earlier& e : seen) sum += 2.0 * (1.0 - (*time_ - e.time) / lag_s_) * v * e.value;
  squares_ += sum;
  expected_ += weight * weight * std::max(0.0, 1.0 - leverage);
  seen.push_back({*time_, v});
}

double ErrorLevel::level() const {
  return expected_ > 0.0 ? std::max(0.0, squares_ / expected_) : 1.0;
}

}  // namespace ommgps::engine
