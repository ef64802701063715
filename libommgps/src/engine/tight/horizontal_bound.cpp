#include "ommgps/engine/tight/horizontal_bound.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace ommgps::engine {
namespace {

constexpr int kRatios = 64;  // table of r95 / sigma_max over sigma_min / sigma_max in [0, 1]

// r95 / sigma_max at sigma_min / sigma_max = i / kRatios: the r with P(|e| <= r) = 0.95 for
// unit sigma along and q across, by 50 bisections on [1.9, 2.5] of the along coordinate
// integrated (Simpson, 400 steps) against the cross-track probability of the chord at it.
// Written out rather than computed at start-up, where its 1.3 million erf calls cost every
// run about 0.1 s; the tests check the bound against an independent polar quadrature.
constexpr std::array<double, kRatios + 1> kRadius95 = {
    1.9599639846245591, 1.9632255683997748, 1.9632255684042084, 1.9632259495163107,
    1.9632482769867006, 1.9633887371299805, 1.9637348701706736, 1.9642993784960361,
    1.9650624868414976, 1.9660041551084271, 1.967111068170629,  1.9683755865397268,
    1.9697938594863895, 1.9713644944883715, 1.9730877565502392, 1.9749651064787705,
    1.9769989403357269, 1.9791924441375837, 1.9815495259473781, 1.9840747935114038,
    1.9867735698818823, 1.9896519412582625, 1.9927168388498779, 1.9959761600096038,
    1.9994389331853875, 2.0031155253784814, 2.0070178743295983, 2.0111597174738063,
    2.0155567668438206, 2.0202267805074303, 2.0251894837496685, 2.030466312084561,
    2.0360799734550676, 2.0420538541615465, 2.0484113161696733, 2.0551749481302632,
    2.0623658366385333, 2.0700029183245303, 2.0781024595990032, 2.0866776926831232,
    2.0957386175206505, 2.1052919623085176, 2.1153412826392501, 2.1258871714146936,
    2.1369275485605428, 2.1484580002797742, 2.1604721409626522, 2.1729619757479757,
    2.1859182471168688, 2.1993307540791345, 2.2131886370442002, 2.227480625142956,
    2.242195245548178,  2.2573209962983003, 2.2728464853888841, 2.2887605396020989,
    2.3050522868401861, 2.3217112157322051, 2.3387272160993802, 2.3560906035665603,
    2.3737921312537491, 2.3918229911107458, 2.4101748070967908, 2.4288396220690434,
    2.4478098799401273,
};

}  // namespace

double horizontalBound95(double sigma_along_m, double sigma_cross_m) {
  const double big = std::max(sigma_along_m, sigma_cross_m);
  if (!(big > 0.0)) return 0.0;
  const double q = std::min(sigma_along_m, sigma_cross_m) / big * kRatios;
  const int i = std::min(static_cast<int>(q), kRatios - 1);
  const auto& t = kRadius95;
  return big * (t[i] + (q - i) * (t[i + 1] - t[i]));
}

}  // namespace ommgps::engine
