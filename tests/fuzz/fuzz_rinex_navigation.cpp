// RINEX navigation reader (2 GPS/GLONASS, 3 mixed; plain or gzip), then each record it kept
// is evaluated once at its reference time, so that the values the reader let through (huge,
// tiny, zero) reach the orbit and clock models too.
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.hpp"
#include "ommgps/core/input_error.hpp"
#include "ommgps/gnss/rinex_navigation_reader.hpp"
#include "ommgps/gnss/satellite_position.hpp"

namespace {

constexpr double kTypicalRange_m = 2.2e7;  // a MEO pseudorange, for the transmission time

void evaluate(const ommgps::gnss::NavigationData& data) {
  using namespace ommgps::gnss;
  const NavigationStore store(data);
  for (const auto& k : data.kepler) satelliteAtTransmission(store, k.sat, k.toe, kTypicalRange_m);
  for (const auto& g : data.glonass) satelliteAtTransmission(store, g.sat, g.toe, kTypicalRange_m);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = ommgps::fuzz::writeInputFile(data, size, ".nav");
  try {
    evaluate(ommgps::gnss::readRinexNavigation(path));
  } catch (const ommgps::InputError&) {
  }
  return 0;
}
