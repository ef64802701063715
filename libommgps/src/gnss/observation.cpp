#include "ommgps/gnss/observation.hpp"

#include <charconv>

namespace ommgps::gnss {

std::string SatId::str() const {
  // "%c%02d" by hand: the satellites table names every satellite of every epoch, and
  // snprintf's format parsing was most of that.
  std::string out(1, static_cast<char>(system));
  if (prn >= 0 && prn < 10) out += '0';
  char digits[12];
  out.append(digits, std::to_chars(digits, digits + sizeof digits, prn).ptr);
  return out;
}

}  // namespace ommgps::gnss
