#include "child_process.hpp"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>

namespace ommgps::bench {

Process runChild(const std::vector<std::string>& argv, const std::filesystem::path& log) {
  std::fflush(stdout);  // the child must not inherit (and print again) our buffered rows
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    if (!freopen(log.c_str(), "w", stdout) || !freopen(log.c_str(), "a", stderr)) _exit(126);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execvp(args[0], args.data());
    _exit(127);
  }
  Process p;
  if (pid < 0) return p;
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto seconds = [](const timeval& t) { return t.tv_sec + 1e-6 * t.tv_usec; };
  p.cpu_seconds = seconds(usage.ru_utime) + seconds(usage.ru_stime);
  p.peak_mb = usage.ru_maxrss / 1024.0;
  p.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return p;
}

}  // namespace ommgps::bench
