// ommgps params: every parameter of a run, with its default, unit and meaning.
#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "ommgps/io/run_parameters.hpp"

namespace ommgps::cli {
namespace {

int runParams(int argc, char**) {
  if (argc > 0) {
    std::cout << "Usage: ommgps params\n\nLists every parameter that --param NAME=VALUE and "
                 "--config FILE set, by group, with its default, unit and meaning.\n";
    return 0;
  }
  const io::ParameterRegistry registry;
  std::string group;
  for (const auto& p : registry.parameters()) {
    if (p.group != group) {
      group = p.group;
      std::cout << "\n[" << group << "]\n";
    }
    char line[256];
    std::snprintf(line, sizeof line, "  %-30s %-14s %-20s %s\n", p.name.c_str(),
                  p.default_value.c_str(), p.unit.c_str(), p.meaning.c_str());
    std::cout << line;
  }
  return 0;
}

const CommandRegistrar kRegistered{
    {"params", "list every parameter with default, unit and meaning", runParams}};

}  // namespace
}  // namespace ommgps::cli
