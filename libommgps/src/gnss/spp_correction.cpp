#include "ommgps/gnss/spp_correction.hpp"

#include "ommgps/gnss/satellite_position.hpp"

namespace ommgps::gnss {

std::optional<Vec3> correctedPosition(const SppSolution& solution,
                                      const PseudorangeCorrections& corrections) {
  const Eigen::Index unknowns = 3 + static_cast<Eigen::Index>(solution.receiver_clock_m.size());
  if (!solution.ok() || solution.covariance.rows() != unknowns) return std::nullopt;
  Eigen::VectorXd htw_prc = Eigen::VectorXd::Zero(unknowns);  // H'W PRC
  for (const SppSatellite& u : solution.satellites) {
    const auto prc = corrections.find(u.sat);
    if (prc == corrections.end()) return std::nullopt;
    // The clock unknowns follow the position in the order of receiver_clock_m.
    const auto col = solution.receiver_clock_m.find(clockSystem(u.sat.system));
    if (col == solution.receiver_clock_m.end()) return std::nullopt;
    Vec3 los;
    sagnacRange(u.position, solution.position, &los);
    const double wp = u.weight * prc->second;
    htw_prc.head<3>() -= los * wp;
    htw_prc[3 + std::distance(solution.receiver_clock_m.begin(), col)] += wp;
  }
  return Vec3(solution.position + (solution.covariance * htw_prc).head<3>());
}

}  // namespace ommgps::gnss
