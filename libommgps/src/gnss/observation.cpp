#include "ommgps/gnss/observation.hpp"

#include <cstdio>

namespace ommgps::gnss {

std::string SatId::str() const {
  char buf[8];
  std::snprintf(buf, sizeof buf, "%c%02d", static_cast<char>(system), prn);
  return buf;
}

}  // namespace ommgps::gnss
