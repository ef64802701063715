#include "ommgps/engine/engine_parameters.hpp"

namespace ommgps::engine {

gnss::SppOptions measurementOptions(const EngineParameters& p) {
  gnss::SppOptions o = p.spp;
  if (p.systems_auto && p.estimator == EstimatorKind::tight) {
    o.systems = {gnss::System::Gps, gnss::System::Glonass, gnss::System::Galileo,
                 gnss::System::Beidou, gnss::System::Qzss};
  }
  return o;
}

}  // namespace ommgps::engine
