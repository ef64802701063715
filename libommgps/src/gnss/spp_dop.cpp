#include "ommgps/gnss/spp_dop.hpp"

#include <Eigen/Cholesky>
#include <cmath>

#include "ldlt_condition.hpp"

namespace ommgps::gnss {

Dops dilutionOfPrecision(const std::vector<AzEl>& directions, double height_weight) {
  Dops d;
  if (directions.size() + (height_weight > 0.0 ? 1 : 0) < 4) return d;
  Eigen::Matrix4d normal = Eigen::Matrix4d::Zero();
  for (const AzEl& ae : directions) {
    const double ce = std::cos(ae.elevation);
    const Eigen::Vector4d g(-ce * std::sin(ae.azimuth), -ce * std::cos(ae.azimuth),
                            -std::sin(ae.elevation), 1.0);
    normal += g * g.transpose();
  }
  normal(2, 2) += height_weight * height_weight;
  const Eigen::LDLT<Eigen::Matrix4d> ldlt(normal);
  if (ldlt.info() != Eigen::Success || !rcondAtLeast(normal, ldlt, 1e-12)) return d;
  const Eigen::Matrix4d q = ldlt.solve(Eigen::Matrix4d::Identity());
  d.gdop = std::sqrt(q.trace());
  d.pdop = std::sqrt(q(0, 0) + q(1, 1) + q(2, 2));
  d.hdop = std::sqrt(q(0, 0) + q(1, 1));
  d.vdop = std::sqrt(q(2, 2));
  d.tdop = std::sqrt(q(3, 3));
  return d;
}

}  // namespace ommgps::gnss
