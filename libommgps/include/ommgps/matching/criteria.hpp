#pragma once
// The map-matching acceptance criteria (paper section 2.1; ALGORITHMS.md 2.5): whether this
// epoch's Ref is trusted for positioning and for calibrating the odometer. A pure function
// of this and the previous epoch's fixes and the CDOP fit; every criterion's value is
// reported, and the first that fails names the rejection.

#include <limits>
#include <optional>
#include <string_view>
#include <vector>

#include "ommgps/core/geodesy.hpp"
#include "ommgps/gnss/observation.hpp"
#include "ommgps/matching/cdop.hpp"

namespace ommgps::matching {

enum class CdopResidualStat {
  window_rms,  // sigma0 of the window fit
  current,     // |r_t| of the current epoch
};
enum class InsufficientPolicy { reject, pass };    // when the CDOP fit has dof < 1
enum class UndefinedBearingPolicy { skip, fail };  // when a displacement is too short

struct MatchingCriteriaParams {
  double max_distance_error_m = 5.0;    // criterion 1, |Raw step - Ref step|, m [R]
  double max_bearing_error_deg = 30.0;  // criterion 2, deg [R]
  double min_disp_for_bearing_m = 2.0;  // shorter displacements have no bearing, m [R]
  UndefinedBearingPolicy bearing_undefined_policy = UndefinedBearingPolicy::skip;  // [R]
  double cdop_resid_max_m = 5.0;                                             // criterion 3, m [R]
  CdopResidualStat cdop_resid_stat = CdopResidualStat::window_rms;           // [R]
  InsufficientPolicy cdop_insufficient_policy = InsufficientPolicy::reject;  // [R]
  double max_dist_centreline_m = 100.0;  // criterion 4, Raw to the centre-line, m [P]
  double gate_dist_m = 100.0;            // step 2 gate: farther Raw is no Raw at all, m [P]
  bool require_same_nsat = true;         // criterion 5, satellite count unchanged [P]
  bool require_same_satset = false;      // criterion 5 option, identical satellites [R]
  // Criterion 6, beyond the paper: |Ref step - C dd|, the snapped GPS step against the
  // calibrated odometer step, m; infinity: off (the paper's five criteria). It sees the
  // along-track errors (reflections along a street canyon) that criteria 1-5 cannot, since
  // Ref follows Raw along the road [R].
  double max_odometer_step_error_m = 2.0;
};

// One epoch's positions in the BNG plane (E, N), m.
struct MatchedFix {
  Vec2 raw = Vec2::Zero();                // step 2 height-aided SPP
  Vec2 ref = Vec2::Zero();                // step 5a snapped position
  double centreline_distance_m = 0.0;     // D_L, Raw to the centre-line L
  std::vector<gnss::SatId> satellites;    // used in Raw (after mask and FDE)
  std::optional<double> odometer_step_m;  // C dd since the previous epoch, m, where known
};

// First failing criterion, in the order the table of 2.5 lists them. Names are stable.
enum class RejectReason {
  none,
  no_raw,
  no_previous_raw,
  distance_error,
  bearing_error,
  bearing_undefined,
  cdop_insufficient,
  cdop_residual,
  centreline_distance,
  satellite_count,
  satellite_set,
  odometer_step,
};
std::string_view reasonName(RejectReason r);  // the enumerator's name

struct CriterionCheck {
  bool evaluated = false;  // false where its inputs do not exist or it is switched off
  double value = std::numeric_limits<double>::quiet_NaN();  // the quantity tested
  bool pass = false;
};

struct CriteriaResult {
  bool accepted = false;
  RejectReason reason = RejectReason::none;
  CriterionCheck distance_error;       // m
  CriterionCheck bearing_error;        // rad (threshold in deg); not evaluated when skipped
  bool bearing_skipped = false;        // a displacement was below min_disp_for_bearing_m
  CriterionCheck cdop_residual;        // m; not evaluated when dof < 1
  CriterionCheck centreline_distance;  // m
  CriterionCheck satellite_count;      // |nsat - previous nsat|
  CriterionCheck satellite_set;        // satellites in one set but not the other
  CriterionCheck odometer_step;        // m; not evaluated without an odometer step
};

// A Raw beyond gate_dist_m from the centre-line is discarded in step 2 (have_raw = false).
bool withinGate(const MatchingCriteriaParams& p, double centreline_distance_m);

// Boundaries: a value equal to its maximum passes (a "set maximum" is allowed); a
// displacement of exactly min_disp_for_bearing_m has a bearing. current or previous absent
// means no Raw at that epoch; the first epoch of a GPS run is therefore always rejected.
CriteriaResult evaluateCriteria(const MatchingCriteriaParams& p,
                                const std::optional<MatchedFix>& current,
                                const std::optional<MatchedFix>& previous, const CdopResult& cdop);

}  // namespace ommgps::matching
