#pragma once
// The position-domain shortcut of ALGORITHMS.md 2.6 for the virtual-DGPS Cor: at a
// converged solution, adding PRC_s to each pseudorange moves the least-squares estimate by
// (H'WH)^-1 H'W PRC (the height row's entry 0), with H, W and (H'WH)^-1 of that solution.
// It equals re-solving with the corrections to well under a millimetre for corrections of
// metres (the linearisation error is about |dx|^2 / range), at a fraction of the cost.

#include <optional>

#include "ommgps/gnss/spp_solution.hpp"
#include "ommgps/gnss/spp_solver.hpp"

namespace ommgps::gnss {

// The corrected ECEF position, or nullopt when the shortcut does not apply: the solution
// is not ok, or one of its satellites has no correction (re-solve on the common set then).
std::optional<Vec3> correctedPosition(const SppSolution& solution,
                                      const PseudorangeCorrections& corrections);

}  // namespace ommgps::gnss
