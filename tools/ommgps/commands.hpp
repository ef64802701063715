#pragma once
// The subcommands of the ommgps front end. Each lives in its own cmd_<name>.cpp and
// registers itself with a file-scope CommandRegistrar, so adding a command touches one file.

#include <vector>

namespace ommgps::cli {

struct Command {
  const char* name;
  const char* summary;
  int (*run)(int argc, char** argv);  // the arguments after the subcommand name
};

const std::vector<Command>& commands();

struct CommandRegistrar {
  explicit CommandRegistrar(Command command);
};

}  // namespace ommgps::cli
