// ommgps: the command-line front end of libommgps (see README.md).
#include <cstring>
#include <exception>
#include <iostream>

#include "cli_args.hpp"
#include "commands.hpp"
#include "heap_pages.hpp"
#include "ommgps/core/input_error.hpp"

namespace ommgps::cli {
namespace {

void printUsage(std::ostream& out) {
  out << "Usage: ommgps <command> [options]   (ommgps <command> --help for its options)\n\n"
         "Commands:\n";
  for (const auto& c : commands()) {
    std::string name = c.name;
    name.resize(12, ' ');
    out << "  " << name << c.summary << "\n";
  }
}

// `ommgps --version` and `ommgps <command> ... --version`: every command answers it alike.
bool versionRequested(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--version")) return true;
  }
  return false;
}

}  // namespace
}  // namespace ommgps::cli

int main(int argc, char** argv) {
  using namespace ommgps::cli;
  adviseHugePagesForTheHeap();
  if (versionRequested(argc, argv)) {
    std::cout << "ommgps " << OMMGPS_VERSION << "\n";
    return 0;
  }
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "help")) {
    printUsage(argc < 2 ? std::cerr : std::cout);
    return argc < 2 ? 2 : 0;
  }
  for (const auto& c : commands()) {
    if (std::strcmp(argv[1], c.name) != 0) continue;
    try {
      return c.run(argc - 2, argv + 2);
    } catch (const UsageError& e) {
      std::cerr << "ommgps " << c.name << ": " << e.what() << " (see 'ommgps " << c.name
                << " --help')\n";
      return 2;
    } catch (const ommgps::InputError& e) {
      std::cerr << "ommgps " << c.name << ": " << e.what() << "\n";
      return 1;
    } catch (const std::exception& e) {
      std::cerr << "ommgps " << c.name << ": error: " << e.what() << "\n";
      return 1;
    }
  }
  std::cerr << "ommgps: unknown command '" << argv[1] << "'\n";
  printUsage(std::cerr);
  return 2;
}
