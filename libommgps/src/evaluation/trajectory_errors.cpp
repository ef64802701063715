#include "ommgps/evaluation/trajectory_errors.hpp"

#include <cmath>
#include <optional>
#include <string>

#include "ommgps/evaluation/time_series.hpp"
#include "ommgps/evaluation/track_geometry.hpp"

namespace ommgps::evaluation {
namespace {

std::optional<TruthSample> truthAt(const std::vector<TruthSample>& truth, const GpsTime& t,
                                   double max_gap_s) {
  const auto b = bracketAt(truth, t, max_gap_s);
  if (!b) return std::nullopt;
  const TruthSample &a = truth[b->before], &c = truth[b->after];
  TruthSample s;
  s.t = t;
  s.en = lerp(a.en, c.en, b->fraction);
  s.chainage_m = lerp(a.chainage_m, c.chainage_m, b->fraction);
  s.tangent = lerp(a.tangent, c.tangent, b->fraction).normalized();
  return s;
}

std::vector<double> absolute(std::vector<double> v) {
  for (double& x : v) x = std::abs(x);
  return v;
}

}  // namespace

TrajectoryErrors trajectoryErrors(const std::vector<TrackEpoch>& track,
                                  const std::vector<TruthSample>& truth,
                                  const EvaluationParams& p) {
  requireTimeOrdered(track, "output track");
  requireTimeOrdered(truth, "truth trajectory");
  for (std::size_t i = 0; i < truth.size(); ++i) {
    requireUnit(truth[i].tangent, "truth trajectory record " + std::to_string(i));
  }
  TrajectoryErrors r;
  std::vector<double> total, along, cross;
  for (const TrackEpoch& e : track) {
    const auto tr = truthAt(truth, e.t, p.truth_max_gap_s);
    if (!tr) {
      ++r.unmatched;
      continue;
    }
    const Vec2 d = e.en - tr->en;
    r.epochs.push_back({e.t, e.chainage_m - tr->chainage_m, crossTrack(tr->tangent, d), d.norm()});
    total.push_back(r.epochs.back().total_m);
    along.push_back(r.epochs.back().along_m);
    cross.push_back(r.epochs.back().cross_m);
  }
  r.total = errorStatistics(total, p.sd_mode);
  r.along = errorStatistics(along, p.sd_mode);
  r.cross = errorStatistics(cross, p.sd_mode);
  r.p95_total_m = quantileType7(total, 0.95);
  r.p95_abs_along_m = quantileType7(absolute(along), 0.95);
  r.p95_abs_cross_m = quantileType7(absolute(cross), 0.95);
  return r;
}

}  // namespace ommgps::evaluation
