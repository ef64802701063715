#pragma once
// Dilution of precision from the used geometry (ALGORITHMS.md 7.9): unit weights, local
// east/north/up plus one clock column.

#include <vector>

#include "ommgps/core/geodesy.hpp"
#include "ommgps/gnss/spp_solution.hpp"

namespace ommgps::gnss {

// NaN everywhere with fewer than 4 rows or a singular geometry. height_weight > 0
// appends the row [0, 0, height_weight, 0] (the aided DOP with kappa = sigma_UERE/sigma_h).
Dops dilutionOfPrecision(const std::vector<AzEl>& directions, double height_weight = 0.0);

}  // namespace ommgps::gnss
