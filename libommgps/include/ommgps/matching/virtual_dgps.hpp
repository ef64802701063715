#pragma once
// Virtual DGPS (ALGORITHMS.md 2.6, steps 9 and 4): per-satellite pseudorange corrections
// computed at the vehicle's own map-matched position, as if a reference station stood
// there, and applied to the next epoch's pseudoranges to give the Cor position.

#include "ommgps/core/gps_time.hpp"
#include "ommgps/gnss/spp_solution.hpp"
#include "ommgps/gnss/spp_solver.hpp"

namespace ommgps::matching {

enum class VdgpsUpdatePolicy {
  accepted_only,  // corrections only from accepted epochs: no self-confirmation [R] §2.6
  always,         // every epoch with a Raw, as the paper's step 9 literally reads [P]
};

struct VirtualDgpsParams {
  bool enable = true;                                           // [P] steps 4 and 9
  VdgpsUpdatePolicy policy = VdgpsUpdatePolicy::accepted_only;  // [R] §2.6
  double max_age_s = 10.0;  // s, older corrections are discarded [R] §2.6
  int min_satellites = 3;   // fewer corrected satellites in common: Cor = Raw [R] §2.4
};

// PRC_s = rho_s(r_ref) + c dt_ref - P~_s for each satellite used in `raw`, where c dt_ref
// is the weighted mean of P~_s - rho_s(r_ref) over the satellites of the same system, so
// the corrections carry no receiver clock (immune to 1 ms clock steps) [R] §2.6.
gnss::PseudorangeCorrections computeCorrections(const gnss::SppSolution& raw,
                                                const Vec3& reference_ecef);

// The corrections of the last update and their epoch, with the age rule.
class VirtualDgps {
 public:
  explicit VirtualDgps(const VirtualDgpsParams& params) : params_(params) {}

  void update(const gnss::SppSolution& raw, const Vec3& reference_ecef);
  // Corrections usable at t, or nullptr when disabled, absent or too old.
  const gnss::PseudorangeCorrections* usableAt(const GpsTime& t) const;
  // How many of the satellites of `raw` have a correction.
  int commonSatellites(const gnss::SppSolution& raw) const;
  const VirtualDgpsParams& params() const { return params_; }

 private:
  VirtualDgpsParams params_;
  gnss::PseudorangeCorrections corrections_;
  GpsTime epoch_;
  bool have_ = false;
};

}  // namespace ommgps::matching
