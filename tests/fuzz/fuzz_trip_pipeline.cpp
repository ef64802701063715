// The trip pipeline of GPS-derived coordinates mode: a fixes CSV and an odometer CSV (a
// 16-bit pulse counter) merged and cleaned by TripEpochSource, each epoch pushed through
// the engine on a small L-shaped route. The input is the fixes file, a line "####", then
// the odometer file. InputError ends the trip; anything else is a bug.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_input_file.hpp"
#include "fuzz_route_context.hpp"
#include "ommgps/core/input_error.hpp"
#include "ommgps/pipeline/trip_epoch_source.hpp"

namespace {

using namespace ommgps;

constexpr std::string_view kSeparator = "\n####\n";

pipeline::TripStreams streams(const uint8_t* data, size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const size_t cut = std::min(bytes.find(kSeparator), bytes.size());
  const size_t rest = std::min(cut + kSeparator.size(), bytes.size());
  pipeline::TripStreams s;
  s.fixes = fuzz::writeInputFile(data, cut, "-fixes.csv");
  s.odometer = fuzz::writeInputFile(data + rest, size - rest, "-odometer.csv");
  s.pulses_per_metre = 10.0;
  s.counter.modulus_counts = 65536.0;
  return s;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    pipeline::TripEpochSource source(streams(data, size));
    engine::OmmgpsEngine engine(fuzz::routeContext().trip(), engine::EngineParameters{});
    engine::EpochInput epoch;
    while (source.next(epoch)) engine.push(epoch);
  } catch (const InputError&) {
  }
  return 0;
}
