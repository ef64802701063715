// NMEA 0183 reader (GGA, RMC, any talker, prefixed lines): every fix is read.
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.hpp"
#include "ommgps/core/input_error.hpp"
#include "ommgps/io/nmea_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = ommgps::fuzz::writeInputFile(data, size, ".nmea");
  try {
    ommgps::io::NmeaReader reader(path, ommgps::CalendarTime{2024, 3, 12, 0, 0, 0.0});
    ommgps::gnss::PositionFix fix;
    while (reader.next(fix)) {
    }
  } catch (const ommgps::InputError&) {
  }
  return 0;
}
