#include "ommgps/gnss/saastamoinen.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace ommgps::gnss {

std::optional<double> saastamoinenZenith(double latitude_rad, double height_m,
                                         const StandardAtmosphere& atmosphere) {
  if (height_m < -100.0 || height_m > 1e4) return std::nullopt;
  const double h = std::max(height_m, 0.0);  // the standard atmosphere starts at sea level
  const double pressure = 1013.25 * std::pow(1.0 - 2.2557e-5 * h, 5.2568);  // hPa
  const double temperature = 15.0 - 6.5e-3 * h + 273.16;                    // K
  const double vapour = 6.108 * atmosphere.relative_humidity *
                        std::exp((17.15 * temperature - 4684.0) / (temperature - 38.45));
  const double hydrostatic =
      0.0022768 * pressure / (1.0 - 0.00266 * std::cos(2.0 * latitude_rad) - 0.00028 * h / 1e3);
  const double wet = 0.002277 * (1255.0 / temperature + 0.05) * vapour;
  return hydrostatic + wet;
}

double saastamoinenSlant(const std::optional<double>& zenith_m, double elevation_rad) {
  if (!zenith_m || elevation_rad <= 0.0) return 0.0;
  return *zenith_m / std::cos(kPi / 2.0 - elevation_rad);
}

double saastamoinenDelay(double latitude_rad, double height_m, double elevation_rad,
                         const StandardAtmosphere& atmosphere) {
  if (elevation_rad <= 0.0) return 0.0;
  return saastamoinenSlant(saastamoinenZenith(latitude_rad, height_m, atmosphere), elevation_rad);
}

}  // namespace ommgps::gnss
