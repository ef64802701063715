#pragma once
// The simulator's own random numbers: xoshiro256** seeded through splitmix64, with its own
// normal deviate, so that the same seed gives the same bytes on every platform and standard
// library (std:: distributions are implementation-defined).

#include <cstdint>
#include <string_view>

namespace ommgps::sim {

class Rng {
 public:
  explicit Rng(uint64_t seed);

  // An independent stream for one model, so that changing how much one model draws leaves
  // every other model's numbers untouched.
  Rng fork(std::string_view stream_name) const;

  uint64_t next();
  double uniform();                      // [0, 1)
  double uniform(double lo, double hi);  // [lo, hi)
  double normal();                       // N(0, 1), polar Box-Muller
  double normal(double mean, double sd) { return mean + sd * normal(); }
  bool chance(double probability) { return uniform() < probability; }

 private:
  uint64_t s_[4];
  uint64_t seed_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace ommgps::sim
