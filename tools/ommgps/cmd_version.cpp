#include <iostream>

#include "commands.hpp"

namespace ommgps::cli {
namespace {
int runVersion(int, char**) {
  std::cout << "ommgps " << OMMGPS_VERSION << "\n";
  return 0;
}
const CommandRegistrar kRegistered{{"version", "print the version", runVersion}};
}  // namespace
}  // namespace ommgps::cli
