#pragma once
// Height-aided single point positioning from one epoch of code observations
// (ALGORITHMS.md 7): broadcast orbits and clocks, Klobuchar, Saastamoinen, elevation mask
// fixed at the a priori position, elevation weights, one receiver clock per system,
// iterated least squares, DOPs, optional validation and RAIM-FDE.

#include <cmath>
#include <map>

#include "ommgps/gnss/measurement_model.hpp"
#include "ommgps/gnss/navigation_store.hpp"
#include "ommgps/gnss/observation.hpp"
#include "ommgps/gnss/satellite_position.hpp"
#include "ommgps/gnss/spp_options.hpp"
#include "ommgps/gnss/spp_solution.hpp"

namespace ommgps::gnss {

// What the caller knows before the epoch. The caller forms h_aid = DTM height + geoid
// undulation + antenna height; the gnss module knows no terrain.
struct SppAiding {
  Vec3 apriori_ecef = Vec3::Zero();  // m; mask and models are evaluated here
  double height_m = NAN;             // ellipsoidal antenna height h_aid; NaN: no height row
  double sigma_h_m = 3.0;            // m, sigma of h_aid (ALGORITHMS.md 7.8) [R]
  // Optional: the candidates' models at apriori_ecef (MeasurementModel::evaluateAll), index
  // for index with the candidates solve() is given. A caller that evaluated them already
  // (the tight estimator, whose prediction is the a priori) saves the solver doing it again.
  const std::vector<SppSatellite>* apriori_models = nullptr;
  // m: apriori_models serve every iterate within this distance of apriori_ecef, not only
  // apriori_ecef itself (0). Their atmosphere and weights then lag the iterate by at most
  // this distance: per metre, about 1 mm of slant troposphere at 15 deg elevation.
  double apriori_models_radius_m = 0.0;
};

// Metres added to the model-corrected pseudorange of each satellite (virtual DGPS, 2.6).
// When given, satellites without an entry are not used.
using PseudorangeCorrections = std::map<SatId, double>;

class SppSolver {
 public:
  explicit SppSolver(SppOptions options = {});

  SppSolution solve(const ObservationEpoch& epoch, const NavigationStore& nav,
                    const SppAiding* aiding = nullptr,
                    const PseudorangeCorrections* corrections = nullptr) const;

  // The two steps of solve(), for an epoch solved more than once (Raw, then Cor with the
  // virtual-DGPS corrections): the satellite states are computed once.
  std::vector<SppCandidate> candidates(const ObservationEpoch& epoch,
                                       const NavigationStore& nav) const;
  SppSolution solve(const GpsTime& t, const std::vector<SppCandidate>& candidates,
                    const NavigationStore& nav, const SppAiding* aiding = nullptr,
                    const PseudorangeCorrections* corrections = nullptr) const;

  const SppOptions& options() const { return options_; }

 private:
  SppOptions options_;
};

}  // namespace ommgps::gnss
