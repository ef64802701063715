#pragma once
// The sliding CDOP window by time (ALGORITHMS.md 2.4 step 7, 3.5): after an outage it
// refills, so the LS sees only the last window_s seconds, never stale epochs.

#include <vector>

#include "ommgps/matching/cdop.hpp"

namespace ommgps::matching {

class CdopWindow {
 public:
  explicit CdopWindow(const CdopParams& p) : p_(p) {}

  // Appends s and drops the samples with t_i <= s.t - window_s. Throws InputError if s is not
  // after the newest sample.
  void push(const CdopSample& s);
  void clear() { samples_.clear(); }
  CdopResult solve() const { return solveCdop(samples_, p_); }
  const std::vector<CdopSample>& samples() const { return samples_; }

 private:
  CdopParams p_;
  std::vector<CdopSample> samples_;  // at most window_s / epoch interval entries
};

}  // namespace ommgps::matching
