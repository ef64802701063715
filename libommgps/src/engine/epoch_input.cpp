#include "ommgps/engine/epoch_input.hpp"

#include <cmath>

#include "ommgps/core/geodesy.hpp"
#include "ommgps/core/input_error.hpp"

namespace ommgps::engine {

void checkEpochInput(const EpochInput& in) {
  const std::string where = "epoch " + in.time.iso();
  if (in.odometer_m && !std::isfinite(*in.odometer_m)) {
    throw InputError(where, "the odometer distance is not a finite number");
  }
  if (in.fix &&
      (!std::isfinite(in.fix->lat) || !std::isfinite(in.fix->lon) ||
       std::fabs(in.fix->lat) > kPi / 2 || (in.fix->height && !std::isfinite(*in.fix->height)))) {
    throw InputError(where, "the fix has no finite latitude, longitude and height");
  }
}

}  // namespace ommgps::engine
