#include "ommgps/matching/cdop_window.hpp"

#include <algorithm>

#include "ommgps/core/input_error.hpp"

namespace ommgps::matching {

void CdopWindow::push(const CdopSample& s) {
  if (!samples_.empty() && !(s.t > samples_.back().t)) {
    throw InputError("CDOP window", "sample at " + s.t.iso() + " is not after the newest, " +
                                        samples_.back().t.iso());
  }
  samples_.push_back(s);
  const auto stale = [&](const CdopSample& x) { return s.t - x.t >= p_.window_s; };
  samples_.erase(std::remove_if(samples_.begin(), samples_.end(), stale), samples_.end());
}

}  // namespace ommgps::matching
