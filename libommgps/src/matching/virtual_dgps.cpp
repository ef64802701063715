#include "ommgps/matching/virtual_dgps.hpp"

#include <map>

#include "ommgps/gnss/satellite_position.hpp"

namespace ommgps::matching {

gnss::PseudorangeCorrections computeCorrections(const gnss::SppSolution& raw,
                                                const Vec3& reference_ecef) {
  struct Sum {
    double weighted = 0.0, weights = 0.0;
  };
  std::map<gnss::System, Sum> clock;
  std::map<gnss::SatId, double> range_minus_pr;
  for (const auto& s : raw.satellites) {
    const double rho = gnss::sagnacRange(s.position, reference_ecef);
    const double w = s.weight > 0.0 ? s.weight : 1.0;
    clock[s.sat.system].weighted += w * (s.corrected_pseudorange_m - rho);
    clock[s.sat.system].weights += w;
    range_minus_pr[s.sat] = rho - s.corrected_pseudorange_m;
  }
  gnss::PseudorangeCorrections prc;
  for (const auto& [sat, d] : range_minus_pr) {
    const Sum& c = clock[sat.system];
    prc[sat] = d + c.weighted / c.weights;
  }
  return prc;
}

void VirtualDgps::update(const gnss::SppSolution& raw, const Vec3& reference_ecef) {
  if (!params_.enable || !raw.ok()) return;
  corrections_ = computeCorrections(raw, reference_ecef);
  epoch_ = raw.time;
  have_ = !corrections_.empty();
}

const gnss::PseudorangeCorrections* VirtualDgps::usableAt(const GpsTime& t) const {
  if (!params_.enable || !have_ || t - epoch_ > params_.max_age_s || t - epoch_ <= 0.0) {
    return nullptr;
  }
  return &corrections_;
}

int VirtualDgps::commonSatellites(const gnss::SppSolution& raw) const {
  int n = 0;
  for (const auto& s : raw.satellites) n += corrections_.count(s.sat) ? 1 : 0;
  return n;
}

}  // namespace ommgps::matching
