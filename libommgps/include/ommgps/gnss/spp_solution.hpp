#pragma once
// The result of one SPP epoch, with what the virtual-DGPS step needs per used satellite.

#include <Eigen/Core>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "ommgps/core/geodesy.hpp"
#include "ommgps/core/gps_time.hpp"
#include "ommgps/gnss/observation.hpp"

namespace ommgps::gnss {

enum class SppStatus {
  Ok,
  NoSatellites,        // nothing usable in the epoch (codes, ephemerides, mask)
  TooFewObservations,  // fewer rows than unknowns
  SingularGeometry,    // normal matrix not positive definite or ill-conditioned
  NotConverged,
  ValidationFailed,  // chi-square or GDOP test failed (SppOptions::validate, on by default)
};
const char* toString(SppStatus status);

struct SppSatellite {
  SatId sat;
  Vec3 position = Vec3::Zero();  // m, ECEF at transmission; ranges use sagnacRange()
  double clock_s = 0.0;          // satellite clock incl. relativity and group delay
  double pseudorange_m = 0.0;    // as observed
  double iono_m = 0.0, tropo_m = 0.0;
  double corrected_pseudorange_m = 0.0;  // P~ = P + c dt_sv - I - T (no correction)
  double correction_m = 0.0;             // pseudorange correction applied (0 without)
  double weight = 0.0;                   // 1/m^2
  AzEl azel;
  double residual_m = 0.0;  // post-fit: P~ + correction - (range + receiver clock)
};

// The receiver clock unknown a system's pseudoranges share: QZSS runs on GPST with GPS.
inline System clockSystem(System s) {
  return s == System::Qzss ? System::Gps : s;
}

struct Dops {
  double gdop = NAN, pdop = NAN, hdop = NAN, vdop = NAN, tdop = NAN;
};

struct SppSolution {
  SppStatus status = SppStatus::NoSatellites;
  std::string reason;  // why there is no (valid) solution; empty when Ok
  GpsTime time;
  Vec3 position = Vec3::Constant(NAN);        // m, ECEF
  std::map<System, double> receiver_clock_m;  // one per system clock (QZSS shares GPS's)
  int nsat = 0;                               // satellites used
  bool height_aided = false;
  Dops dop;             // unit weights, unaided; NaN with < 4 satellites
  Dops aided_dop;       // with the height row scaled by sigma_uere / sigma_h
  double sigma0 = NAN;  // a posteriori unit weight sigma; NaN with dof 0
  int dof = 0;
  Eigen::MatrixXd covariance;  // formal (H'WH)^-1: x, y, z, then clocks in map order
  int iterations = 0;
  std::vector<SppSatellite> satellites;  // used ones
  std::vector<SatId> excluded;           // removed by RAIM-FDE
  // From the Doppler of the used satellites (gnss/spp_velocity.hpp); NaN without.
  Vec3 velocity = Vec3::Constant(NAN);  // m/s, ECEF
  double clock_drift_mps = NAN;         // m/s, receiver clock drift times c

  bool ok() const { return status == SppStatus::Ok; }
};

// The status as output files write it: toString(status), and for a failed validation its
// test and values, e.g. "validation-failed: chi-square 41.2 > 16.3 (dof 3)" (no commas).
std::string statusText(const SppSolution& s);

}  // namespace ommgps::gnss
