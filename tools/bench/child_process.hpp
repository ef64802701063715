#pragma once
// Child processes of the benchmarks: wall time and peak resident memory of one run, read
// from the kernel's rusage of the child (the parent's own memory does not count).

#include <filesystem>
#include <string>
#include <vector>

namespace ommgps::bench {

struct Process {
  double seconds = 0.0;      // wall clock, fork to exit
  double cpu_seconds = 0.0;  // user + system time of the child
  double peak_mb = 0.0;      // peak resident set of the child, MiB
  int exit_code = -1;        // -1 where the child did not exit normally
};

// Runs argv (argv[0] looked up on PATH) with stdout and stderr to `log`.
Process runChild(const std::vector<std::string>& argv, const std::filesystem::path& log);

}  // namespace ommgps::bench
