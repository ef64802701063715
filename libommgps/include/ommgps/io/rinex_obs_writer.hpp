#pragma once
// RINEX 3.04 observation files of code, phase or signal-strength observations (the
// simulator's output, readable by our reader and by RTKLIB).

#include <map>
#include <string>
#include <vector>

#include "ommgps/core/geodesy.hpp"
#include "ommgps/gnss/observation.hpp"

namespace ommgps::io {

struct RinexObsHeader {
  std::string program = "ommgps";
  std::string marker = "OMMGPS";
  std::string receiver_type = "L1 RECEIVER";
  std::string antenna_type = "PATCH";
  Vec3 approx_position = Vec3::Zero();  // m, ECEF
  double interval_s = 1.0;
  int leap_seconds = 18;
  // Observation codes of each system, in the order of the columns ("C1C", "S1C", ...).
  std::map<gnss::System, std::vector<std::string>> obs_types;
};

// Satellites of a system the header does not list, and signals it does not list, are left
// out. The first epoch dates the file. Throws std::runtime_error where it cannot be written.
void writeRinexObs(const std::string& path, const RinexObsHeader& header,
                   const std::vector<gnss::ObservationEpoch>& epochs);

}  // namespace ommgps::io
