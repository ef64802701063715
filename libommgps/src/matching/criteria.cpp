#include "ommgps/matching/criteria.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace ommgps::matching {
namespace {

CriterionCheck check(double value, double max) {
  return {true, value, value <= max};
}

// A criterion switched off still reports its value but never rejects.
CriterionCheck checkIf(bool enabled, double value, double max) {
  return enabled ? check(value, max) : CriterionCheck{false, value, true};
}

double bearing(const Vec2& step) {
  return std::atan2(step.x(), step.y());
}  // from grid north

void checkSteps(const MatchingCriteriaParams& p, const MatchedFix& cur, const MatchedFix& prev,
                CriteriaResult& r) {
  const Vec2 raw_step = cur.raw - prev.raw, ref_step = cur.ref - prev.ref;
  r.distance_error = check(std::abs(raw_step.norm() - ref_step.norm()), p.max_distance_error_m);
  if (cur.odometer_step_m) {
    r.odometer_step =
        checkIf(std::isfinite(p.max_odometer_step_error_m),
                std::abs(ref_step.norm() - *cur.odometer_step_m), p.max_odometer_step_error_m);
  } else {
    r.odometer_step.pass = true;  // no odometer reading: nothing to compare with
  }
  if (raw_step.norm() < p.min_disp_for_bearing_m || ref_step.norm() < p.min_disp_for_bearing_m) {
    r.bearing_skipped = true;  // bus (nearly) stopped: the bearing is noise
    r.bearing_error.pass = p.bearing_undefined_policy == UndefinedBearingPolicy::skip;
    return;
  }
  r.bearing_error = check(std::abs(wrapAngle(bearing(raw_step) - bearing(ref_step))),
                          p.max_bearing_error_deg * kDegToRad);
}

void checkCdop(const MatchingCriteriaParams& p, const CdopResult& cdop, CriteriaResult& r) {
  if (!cdop.sigma0) {  // dof < 1: the residuals say nothing yet
    r.cdop_residual.pass = p.cdop_insufficient_policy == InsufficientPolicy::pass;
    return;
  }
  const double value = p.cdop_resid_stat == CdopResidualStat::window_rms
                           ? *cdop.sigma0
                           : std::abs(cdop.current_residual);
  r.cdop_residual = check(value, p.cdop_resid_max_m);
}

void checkSatellites(const MatchingCriteriaParams& p, const MatchedFix& cur, const MatchedFix& prev,
                     CriteriaResult& r) {
  const double count_change =
      std::abs(static_cast<double>(cur.satellites.size()) - double(prev.satellites.size()));
  r.satellite_count = checkIf(p.require_same_nsat, count_change, 0.0);
  auto a = cur.satellites, b = prev.satellites;
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  std::vector<gnss::SatId> differ;
  std::set_symmetric_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(differ));
  r.satellite_set = checkIf(p.require_same_satset, static_cast<double>(differ.size()), 0.0);
}

RejectReason firstFailure(const CriteriaResult& r) {
  if (!r.distance_error.pass) return RejectReason::distance_error;
  if (!r.bearing_error.pass) {
    return r.bearing_skipped ? RejectReason::bearing_undefined : RejectReason::bearing_error;
  }
  if (!r.cdop_residual.pass) {
    return r.cdop_residual.evaluated ? RejectReason::cdop_residual
                                     : RejectReason::cdop_insufficient;
  }
  if (!r.centreline_distance.pass) return RejectReason::centreline_distance;
  if (!r.satellite_count.pass) return RejectReason::satellite_count;
  if (!r.satellite_set.pass) return RejectReason::satellite_set;
  if (!r.odometer_step.pass) return RejectReason::odometer_step;
  return RejectReason::none;
}

}  // namespace

std::string_view reasonName(RejectReason r) {
  switch (r) {
    case RejectReason::none:
      return "none";
    case RejectReason::no_raw:
      return "no_raw";
    case RejectReason::no_previous_raw:
      return "no_previous_raw";
    case RejectReason::distance_error:
      return "distance_error";
    case RejectReason::bearing_error:
      return "bearing_error";
    case RejectReason::bearing_undefined:
      return "bearing_undefined";
    case RejectReason::cdop_insufficient:
      return "cdop_insufficient";
    case RejectReason::cdop_residual:
      return "cdop_residual";
    case RejectReason::centreline_distance:
      return "centreline_distance";
    case RejectReason::satellite_count:
      return "satellite_count";
    case RejectReason::satellite_set:
      return "satellite_set";
    case RejectReason::odometer_step:
      return "odometer_step";
  }
  return "unknown";
}

bool withinGate(const MatchingCriteriaParams& p, double centreline_distance_m) {
  return centreline_distance_m <= p.gate_dist_m;
}

CriteriaResult evaluateCriteria(const MatchingCriteriaParams& p,
                                const std::optional<MatchedFix>& current,
                                const std::optional<MatchedFix>& previous, const CdopResult& cdop) {
  CriteriaResult r;
  if (!current) {
    r.reason = RejectReason::no_raw;
    return r;
  }
  r.centreline_distance = check(current->centreline_distance_m, p.max_dist_centreline_m);
  checkCdop(p, cdop, r);
  if (!previous) {
    r.reason = RejectReason::no_previous_raw;
    return r;
  }
  checkSteps(p, *current, *previous, r);
  checkSatellites(p, *current, *previous, r);
  r.reason = firstFailure(r);
  r.accepted = r.reason == RejectReason::none;
  return r;
}

}  // namespace ommgps::matching
