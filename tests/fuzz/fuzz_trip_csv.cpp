// The trip CSV readers (odometer, beacons, truth, fixes, and the trip list of `ommgps
// batch`) on the same bytes: they share the
// table parser, and each adds its own columns, conversions and time-order checks. Each one
// reads the whole file; InputError is the expected answer to bad bytes.
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.hpp"
#include "ommgps/core/input_error.hpp"
#include "ommgps/io/beacon_csv_reader.hpp"
#include "ommgps/io/fix_csv_reader.hpp"
#include "ommgps/io/odometer_csv_reader.hpp"
#include "ommgps/io/truth_csv_reader.hpp"
#include "ommgps/pipeline/trip_list.hpp"

namespace {

template <class Reader, class Row>
void readAll(const std::string& path) {
  try {
    Reader reader(path);
    Row row;
    while (reader.next(row)) {
    }
  } catch (const ommgps::InputError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace ommgps;
  const std::string path = fuzz::writeInputFile(data, size, ".csv");
  readAll<io::OdometerCsvReader, io::OdometerReading>(path);
  readAll<io::TruthCsvReader, io::TruthSample>(path);
  readAll<io::FixCsvReader, gnss::PositionFix>(path);
  try {
    io::readBeaconCsv(path);
  } catch (const InputError&) {
  }
  try {
    pipeline::readTripList(path);
  } catch (const InputError&) {
  }
  return 0;
}
