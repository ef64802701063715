// Streams an observation file (by default the 24 h ESBC RINEX 3.05 gzip of ../shared/data)
// and prints epochs, signals, wall time and epochs per second. Peak memory: run it under
// /usr/bin/time -v. Prints figures only; asserts nothing.

#include <chrono>
#include <iostream>

#include "ommgps/gnss/rinex_observation_reader.hpp"

int main(int argc, char** argv) {
  const std::string path =
      argc > 1 ? argv[1]
               : std::string(OMMGPS_SHARED_DATA) +
                     "/static/esbc-2020-177/ESBC00DNK_R_20201770000_01D_30S_MO.rnx.gz";
  try {
    const auto start = std::chrono::steady_clock::now();
    ommgps::gnss::RinexObservationReader reader(path);
    ommgps::gnss::ObservationEpoch epoch;
    long epochs = 0, signals = 0;
    while (reader.next(epoch)) {
      ++epochs;
      for (const auto& sat : epoch.sats) signals += static_cast<long>(sat.signals.size());
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << path << "\n  " << epochs << " epochs, " << signals << " signals in " << seconds
              << " s: " << epochs / seconds << " epochs/s, " << signals / seconds / 1e6
              << " M signals/s\n";
    if (!reader.defects().empty()) std::cout << "  defects: " << reader.defects().summary() << "\n";
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  return 0;
}
