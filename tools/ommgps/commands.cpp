#include "commands.hpp"

#include <algorithm>
#include <cstring>

namespace ommgps::cli {
namespace {
std::vector<Command>& registry() {
  static std::vector<Command> table;
  return table;
}
}  // namespace

const std::vector<Command>& commands() {
  return registry();
}

CommandRegistrar::CommandRegistrar(Command command) {
  auto& table = registry();
  table.insert(std::upper_bound(table.begin(), table.end(), command,
                                [](const Command& a, const Command& b) {
                                  return std::strcmp(a.name, b.name) < 0;
                                }),
               command);
}

}  // namespace ommgps::cli
