#pragma once
// The per-satellite measurement model that every GNSS estimator shares (ALGORITHMS.md 7 and
// 12): which satellites of an epoch are usable, their broadcast state at transmission, and,
// at a receiver position, the elevation, ionosphere, troposphere, model-corrected
// pseudorange and its variance. The SPP solver and the route-constrained estimator both use
// it, so a model change reaches both.

#include <optional>
#include <string>
#include <vector>

#include "ommgps/core/geodesy.hpp"
#include "ommgps/gnss/navigation_store.hpp"
#include "ommgps/gnss/observation.hpp"
#include "ommgps/gnss/orbit_cache.hpp"
#include "ommgps/gnss/satellite_position.hpp"
#include "ommgps/gnss/spp_options.hpp"
#include "ommgps/gnss/spp_solution.hpp"

namespace ommgps::gnss {

// A usable satellite of an epoch: its selected pseudorange and broadcast state at
// transmission, which do not depend on the receiver position.
struct SppCandidate {
  SatelliteAtTransmission sat;
  double pseudorange_m = 0.0;
  double snr_dbhz = 0.0;  // C/N0 of the selected signal's band, 0 where the file has none
  std::string code;       // the selected pseudorange's RINEX code, e.g. "C1C"
};

// Carrier frequency of the band-1 signal the pseudorange selection picks, Hz.
double carrierHz(const SatelliteAtTransmission& sat);

class MeasurementModel {
 public:
  // orbits: where given, the candidates' broadcast states come from it (which must outlive
  // the model) instead of each record's exact evaluation.
  MeasurementModel(const SppOptions& options, const NavigationStore& nav,
                   OrbitCache* orbits = nullptr)
      : o_(options), nav_(nav), orbits_(orbits) {}

  // The epoch's satellites of the selected systems with a plausible pseudorange (the
  // signal_selection.hpp choice) and a usable broadcast record; duplicates keep the first.
  std::vector<SppCandidate> candidates(const ObservationEpoch& epoch) const;

  // Fills u with the models of satellite c seen from rx (geodetic geo) at receive time t:
  // azimuth and elevation, ionosphere and troposphere delays (zero when `atmosphere` is
  // false or rx is not yet a position), the model-corrected pseudorange
  // P + c dt_sv - I - T and its weight 1/variance (the SppOptions weighting).
  void evaluate(const SppCandidate& c, const GpsTime& t, const Vec3& rx, const Geodetic& geo,
                bool atmosphere, SppSatellite& u) const;
  // What every satellite's models from one receiver position share: its ENU rotation and
  // zenith troposphere. Who evaluates many satellites from one position computes it once.
  struct Receiver {
    Vec3 ecef;
    Geodetic geo;
    Eigen::Matrix3d enu;
    std::optional<double> tropo_zenith_m;
  };
  Receiver receiver(const Vec3& rx, const Geodetic& geo) const;
  // The same as evaluate() above, from a receiver().
  void evaluate(const SppCandidate& c, const GpsTime& t, const Receiver& rx, bool atmosphere,
                SppSatellite& u) const;
  // evaluate() with the atmosphere for every candidate, in their order.
  std::vector<SppSatellite> evaluateAll(const std::vector<SppCandidate>& sats, const GpsTime& t,
                                        const Vec3& rx) const;

  // Slant ionospheric delay (m) on the satellite's band-1 carrier: BeiDou's own Klobuchar
  // set where the navigation header gives one, else the GPS set scaled by (f_L1 / f)^2.
  // nullopt without any parameters.
  std::optional<double> ionosphere(const SatelliteAtTransmission& sat, const Geodetic& geo,
                                   const AzEl& azel, const GpsTime& t) const;

  const SppOptions& options() const { return o_; }
  const NavigationStore& navigation() const { return nav_; }

 private:
  // The code-noise variance multiplier of a C/N0 (SppOptions::cn0_ref_dbhz).
  double cn0Factor(double snr_dbhz) const;

  const SppOptions& o_;
  const NavigationStore& nav_;
  OrbitCache* orbits_;
};

}  // namespace ommgps::gnss
