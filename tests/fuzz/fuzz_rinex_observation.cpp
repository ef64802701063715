// RINEX observation reader (2.x/3.x, plain, gzip or Compact RINEX, detected from the
// content): every epoch is read. InputError is the expected answer to bad bytes; any other
// exception, a crash or a sanitizer report is a bug.
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.hpp"
#include "ommgps/core/input_error.hpp"
#include "ommgps/gnss/rinex_observation_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = ommgps::fuzz::writeInputFile(data, size, ".obs");
  try {
    ommgps::gnss::RinexObservationReader reader(path);
    ommgps::gnss::ObservationEpoch epoch;
    while (reader.next(epoch)) {
    }
  } catch (const ommgps::InputError&) {
  }
  return 0;
}
