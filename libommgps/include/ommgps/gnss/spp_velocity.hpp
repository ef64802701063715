#pragma once
// Receiver velocity and clock drift of one epoch from Doppler, at the position of its SPP
// fix, over the satellites that fix used. The observed range rate is -lambda D (RINEX
// Doppler is positive for an approaching satellite); its model, with e the unit vector
// from receiver to satellite, v_s and dt_s' the broadcast record's own rates
// (SatelliteAtTransmission):
//
//   -lambda D = e . (v_s - v_r) + (w_E / c)(v_sx y_r + x_s v_ry - v_sy x_r - y_s v_rx)
//               + d - c dt_s'
//
// (the second term the time derivative of sagnacRange's Earth-rotation term; RTKLIB
// 2.4.3's resdop has it with the opposite sign, a 5 mm/s difference).
// Unknowns v_r (ECEF m/s) and one clock drift d (m/s; one oscillator serves every
// system), linear, solved by weighted least squares with weight sin^2(elevation). The
// transmission time runs at 1 - Pdot/c of the receive time, which scales the satellite
// terms (v^2/c, up to 3 mm/s). While a residual exceeds
// SppOptions::doppler_max_residual_mps, the range rate whose removal fits the others best
// is dropped; with 5 or fewer left the epoch has no velocity (a fault cannot be told).

#include <optional>

#include "ommgps/gnss/navigation_store.hpp"
#include "ommgps/gnss/observation.hpp"
#include "ommgps/gnss/spp_options.hpp"
#include "ommgps/gnss/spp_solution.hpp"

namespace ommgps::gnss {

struct SppVelocity {
  Vec3 velocity = Vec3::Zero();  // m/s, ECEF
  double clock_drift_mps = 0.0;  // m/s
  int nsat = 0;                  // range rates used
};

// nullopt where the fix failed or fewer than 4 of its satellites have a Doppler.
std::optional<SppVelocity> solveVelocity(const ObservationEpoch& epoch, const SppSolution& fix,
                                         const NavigationStore& nav, const SppOptions& options);

}  // namespace ommgps::gnss
