#include "ommgps/evaluation/trajectory_errors.hpp"

#include <cmath>
#include <string>

#include "ommgps/evaluation/time_series.hpp"
#include "ommgps/evaluation/track_geometry.hpp"

namespace ommgps::evaluation {
namespace {

// The truth at t from the samples around it (either may be null).
std::optional<TruthSample> truthAt(const TruthSample* before, const TruthSample* after,
                                   const GpsTime& t, double max_gap_s) {
  const auto f =
      fractionBetween(before ? &before->t : nullptr, after ? &after->t : nullptr, t, max_gap_s);
  if (!f) return std::nullopt;
  const bool at_sample = *f == 0.0 || *f == 1.0;
  const TruthSample& a = *f == 1.0 ? *after : *before;
  const TruthSample& c = at_sample ? a : *after;
  const double w = at_sample ? 0.0 : *f;
  TruthSample s;
  s.t = t;
  s.en = lerp(a.en, c.en, w);
  s.chainage_m = lerp(a.chainage_m, c.chainage_m, w);
  s.tangent = lerp(a.tangent, c.tangent, w).normalized();
  return s;
}

}  // namespace

TrajectoryEvaluator::TrajectoryEvaluator(const EvaluationParams& p)
    : p_(p),
      total_q_(p.quantile_relative_accuracy, p.quantile_exact_epochs),
      abs_along_q_(p.quantile_relative_accuracy, p.quantile_exact_epochs),
      abs_cross_q_(p.quantile_relative_accuracy, p.quantile_exact_epochs) {}

void TrajectoryEvaluator::addTruth(const TruthSample& s) {
  if (!truth_.empty()) requireAfter(truth_.back().t, s.t, "truth trajectory", truth_count_);
  requireUnit(s.tangent, "truth trajectory record " + std::to_string(truth_count_));
  truth_.push_back(s);
  ++truth_count_;
}

bool TrajectoryEvaluator::needsTruthAfter(const GpsTime& t) const {
  return truth_.empty() || truth_.back().t <= t;
}

std::optional<EpochError> TrajectoryEvaluator::addTrack(const TrackEpoch& e) {
  if (last_epoch_) requireAfter(*last_epoch_, e.t, "output track", track_count_);
  last_epoch_ = e.t;
  ++track_count_;
  while (truth_.size() >= 2 && truth_[1].t <= e.t) truth_.pop_front();
  const bool first_before = !truth_.empty() && truth_[0].t <= e.t;
  const TruthSample* before = first_before ? &truth_[0] : nullptr;
  const std::size_t next = first_before ? 1 : 0;
  const TruthSample* after = next < truth_.size() ? &truth_[next] : nullptr;
  const auto tr = truthAt(before, after, e.t, p_.truth_max_gap_s);
  if (!tr) {
    ++unmatched_;
    return std::nullopt;
  }
  const Vec2 d = e.en - tr->en;
  const EpochError err{e.t, e.chainage_m - tr->chainage_m, crossTrack(tr->tangent, d), d.norm()};
  total_.add(err.total_m);
  along_.add(err.along_m);
  cross_.add(err.cross_m);
  total_q_.add(err.total_m);
  abs_along_q_.add(std::abs(err.along_m));
  abs_cross_q_.add(std::abs(err.cross_m));
  if (std::isfinite(e.bound95_m)) {
    ++bounded_;
    within_bound_ += err.total_m <= e.bound95_m;
  }
  return err;
}

TrajectoryErrors TrajectoryEvaluator::result() const {
  TrajectoryErrors r;
  r.matched = total_q_.size();
  r.unmatched = unmatched_;
  r.total = total_.statistics(p_.sd_mode);
  r.along = along_.statistics(p_.sd_mode);
  r.cross = cross_.statistics(p_.sd_mode);
  r.p95_total_m = total_q_.quantile(0.95);
  r.p95_abs_along_m = abs_along_q_.quantile(0.95);
  r.p95_abs_cross_m = abs_cross_q_.quantile(0.95);
  r.bounded = bounded_;
  r.within_bound95 =
      bounded_ ? static_cast<double>(within_bound_) / bounded_ : ErrorStatistics::kNaN;
  return r;
}

TrajectoryErrors trajectoryErrors(const std::vector<TrackEpoch>& track,
                                  const std::vector<TruthSample>& truth,
                                  const EvaluationParams& p) {
  TrajectoryEvaluator evaluator(p);
  std::size_t next = 0;
  for (const TrackEpoch& e : track) {
    while (next < truth.size() && evaluator.needsTruthAfter(e.t)) evaluator.addTruth(truth[next++]);
    evaluator.addTrack(e);
  }
  while (next < truth.size()) evaluator.addTruth(truth[next++]);  // checked to the end
  return evaluator.result();
}

}  // namespace ommgps::evaluation
