#pragma once
// The kinds of recoverable defect the RINEX readers skip and count in an
// ommgps::DefectTally (core/defect_tally.hpp), never silently. Structural errors throw
// InputError instead.

namespace ommgps::gnss::rinex_defect {

// a header code that is no RINEX 2 name or RINEX 3 code (its column is ignored)
inline constexpr const char* kUnknownObservationCode = "unknown observation code";
// a RINEX 2 value under a name that means nothing for its satellite's system
inline constexpr const char* kCodeNotForSystem = "observation code not defined for the system";
// an observation field that is not a number (that signal skipped)
inline constexpr const char* kBadObservationValue = "bad observation value";
// a satellite whose system letter or number cannot be read (satellite skipped)
inline constexpr const char* kBadSatellite = "bad satellite identifier";
// a RINEX 3 satellite of a system the header gives no observation types for (skipped)
inline constexpr const char* kSystemWithoutObsTypes = "satellite of a system without obs types";
// the same satellite twice in one epoch (the first kept)
inline constexpr const char* kDuplicateSatellite = "duplicate satellite in an epoch";
// an epoch not later than the one before it (kept, as read)
inline constexpr const char* kEpochOutOfOrder = "epoch out of order";
// SBAS and NavIC broadcast records (skipped: no orbit model for them here)
inline constexpr const char* kUnsupportedNavigationSystem = "navigation record of an unused system";
// a navigation record with a field that is not a number, or a bad epoch (skipped)
inline constexpr const char* kBadNavigationRecord = "bad navigation record";
// a navigation record with fewer lines than its system needs (skipped)
inline constexpr const char* kTruncatedNavigationRecord = "truncated navigation record";

}  // namespace ommgps::gnss::rinex_defect
