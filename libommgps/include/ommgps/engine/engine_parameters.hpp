#pragma once
// Every tunable number of the OMMGPS epoch loop, gathered from the modules that own them
// (each documented once where it is declared) plus the engine's own choices below.

#include "ommgps/engine/tight/tight_parameters.hpp"
#include "ommgps/geo/route.hpp"
#include "ommgps/gnss/spp_options.hpp"
#include "ommgps/matching/cdop.hpp"
#include "ommgps/matching/criteria.hpp"
#include "ommgps/matching/long_track.hpp"
#include "ommgps/matching/virtual_dgps.hpp"
#include "ommgps/odometer/calibration_params.hpp"

namespace ommgps::engine {

// Where the height aid of step 1 is taken (ALGORITHMS.md 2.4 step 1).
enum class HeightAidPoint {
  prev_ref,   // previous Ref' if accepted, else previous Out [P]
  predicted,  // that point walked on by C * dd [R]
};

struct HeightAidingParams {
  bool enable = true;                                   // height_aiding [P]
  HeightAidPoint aid_point = HeightAidPoint::prev_ref;  // height_aid_point [P]
  double sigma_h_m = 3.0;         // m, sigma of the DTM height equation [R] §7.8
  double antenna_height_m = 4.0;  // m, antenna above the road (double-deck bus roof) [R] §7.8
};

// What an epoch outputs (ALGORITHMS.md 4.5, §9 item 12).
enum class OutputPolicy {
  odometer_always,        // Algorithm 6m: Out = the odometer position, always [P]
  gps_ref_when_accepted,  // Out = Ref' on accepted epochs, else the odometer position [P alt]
};

// From where the odometer walks (ALGORITHMS.md 4.7).
enum class OdoAnchor {
  prev_ref_if_accepted,  // previous Ref' if that epoch was accepted, else previous Out [P]/[R]
  prev_output,           // always the previous Out: pure dead reckoning along the route [R]
};

// How the GPS distance dD of a calibration sample is formed (ALGORITHMS.md 4.6).
enum class CalibDistanceSource {
  ref_chainage_3d,  // s3(Ref_t) - s3(Ref_t-1), consistent with Algorithm 1 [R]
  ref_chainage_2d,  // the same in 2D [R]
  raw_3d,           // |Raw_t - Raw_t-1| with DTM heights [R]
};

// Which estimator positions the trip (engine/estimator.hpp).
enum class EstimatorKind {
  paper,  // the OMMGPS loop of Taylor et al. (2006) [P]
  tight,  // every satellite and epoch, route-constrained, smoothed (ALGORITHMS.md 12) [D]
};

struct EngineParameters {
  // The more accurate on both smartLoc Berlin and the simulated london-canyon trips (README
  // "The tight estimator"); the paper's loop stays exactly as it was with estimator=paper.
  EstimatorKind estimator = EstimatorKind::tight;
  TightParameters tight;       // the tight estimator's own numbers; it shares spp, height, route
  gnss::SppOptions spp;        // single point positioning, §7
  HeightAidingParams height;   // §7.8
  geo::RouteParameters route;  // offset line and snap window, §1.3
  matching::MatchingCriteriaParams criteria;                                  // §2.5
  matching::CdopParams cdop;                                                  // §3
  matching::LongTrackParams longtrack;                                        // §2.7
  matching::VirtualDgpsParams vdgps;                                          // §2.6
  odometer::OdometerCalibrationParams calibration;                            // §4
  OutputPolicy output = OutputPolicy::odometer_always;                        // [P] 6m
  OdoAnchor odo_anchor = OdoAnchor::prev_ref_if_accepted;                     // [P]/[R]
  CalibDistanceSource calib_distance = CalibDistanceSource::ref_chainage_3d;  // [R]
  // s, a calibration sample runs from the last accepted epoch when at most one epoch plus
  // this much earlier; 0: consecutive epochs only, as the paper. Long samples (between
  // acceptances minutes apart) calibrate C far better than 1 s ones in a canyon [R] §4.6
  double calib_allow_gap_s = 600.0;
  double epoch_interval_s = 1.0;  // s, nominal epoch spacing [P] "1 s epochs"
  // 3D chainage of the route position at the first epoch when the start is known; negative:
  // unknown, the first accepted epoch seeds the position [R] §7.8 init_chainage_m.
  double init_chainage_m = -1.0;
  // After this many consecutive Raws within the gate whose snap inside the chainage window is
  // still farther than the gate, the window is dropped for the next snap: the predicted
  // position is taken to be lost and the criteria re-acquire it on the whole route [R].
  int reacquire_after_epochs = 10;
  // m of odometer distance after an accepted epoch during which criterion 6 measures the Ref
  // step from the odometer position instead of the previous Ref; 0: always the previous Ref.
  // Longer, and the odometer's own drift would shut out good fixes after an outage [R].
  double odometer_step_memory_m = 100.0;
  // systems=auto: spp.systems (GPS, as the paper and rnx2rtkp) for the paper's loop, every
  // system the files carry for tight, whose robust update gains from each satellite more.
  bool systems_auto = true;
};

// The single point positioning options the estimator of `p` measures with: spp, with the
// systems of systems=auto resolved.
gnss::SppOptions measurementOptions(const EngineParameters& p);

}  // namespace ommgps::engine
