#include "ommgps/gnss/ephemeris_glonass.hpp"

#include <Eigen/Core>
#include <cmath>

namespace ommgps::gnss {
namespace {

// PZ-90 constants of the GLONASS ICD (2008), A.3.1.2.
constexpr double kGm = 3.9860044e14;  // m^3/s^2
constexpr double kAe = 6378136.0;     // m
constexpr double kJ2 = 1.0826257e-3;
constexpr double kOmegaE = 7.292115e-5;  // rad/s

using State = Eigen::Matrix<double, 6, 1>;  // position (m), velocity (m/s)

State derivative(const State& s, const Vec3& lunisolar) {
  const double r2 = s.head<3>().squaredNorm(), r = std::sqrt(r2);
  const double a = kGm / (r2 * r), b = 1.5 * kJ2 * kGm * kAe * kAe / (r2 * r2 * r);
  const double z2 = 5.0 * s[2] * s[2] / r2, w2 = kOmegaE * kOmegaE;
  State d;
  d.head<3>() = s.tail<3>();
  d[3] = (-a - b * (1.0 - z2) + w2) * s[0] + 2.0 * kOmegaE * s[4] + lunisolar.x();
  d[4] = (-a - b * (1.0 - z2) + w2) * s[1] - 2.0 * kOmegaE * s[3] + lunisolar.y();
  d[5] = (-a - b * (3.0 - z2)) * s[2] + lunisolar.z();
  return d;
}

State rungeKuttaStep(const State& s, double h, const Vec3& acc) {
  const State k1 = derivative(s, acc);
  const State k2 = derivative(s + 0.5 * h * k1, acc);
  const State k3 = derivative(s + 0.5 * h * k2, acc);
  const State k4 = derivative(s + h * k3, acc);
  return s + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

}  // namespace

EphemerisState glonassState(const GlonassEphemeris& eph, const GpsTime& t,
                            const GlonassIntegration& integration) {
  State s;
  s << eph.pos[0], eph.pos[1], eph.pos[2], eph.vel[0], eph.vel[1], eph.vel[2];
  const Vec3 acc(eph.acc[0], eph.acc[1], eph.acc[2]);
  double remaining = t - eph.toe;
  const double step = remaining < 0.0 ? -integration.max_step_s : integration.max_step_s;
  while (std::fabs(remaining) > 1e-9) {
    const double h = std::fabs(remaining) < integration.max_step_s ? remaining : step;
    s = rungeKuttaStep(s, h, acc);
    remaining -= h;
  }
  EphemerisState state;
  state.position = s.head<3>();
  state.velocity = s.tail<3>();
  state.clock_s = glonassClock(eph, t);
  state.clock_drift = eph.gamma_n;
  return state;
}

double glonassClock(const GlonassEphemeris& eph, const GpsTime& t) {
  return eph.tau_n + eph.gamma_n * (t - eph.toe);
}

}  // namespace ommgps::gnss
