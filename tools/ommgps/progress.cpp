#include "progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace ommgps::cli {
namespace {
constexpr int kBarWidth = 30;
}

Progress::Progress(bool quiet) : enabled_(!quiet && isatty(STDERR_FILENO)) {}

Progress::~Progress() {
  if (enabled_ && width_ > 0) std::fprintf(stderr, "\r%*s\r", static_cast<int>(width_), "");
}

void Progress::draw(const std::string& line) {
  const std::size_t pad = width_ > line.size() ? width_ - line.size() : 0;
  std::fprintf(stderr, "\r%s%*s", line.c_str(), static_cast<int>(pad), "");
  std::fflush(stderr);
  width_ = std::max(width_, line.size());
}

void Progress::bar(long done, long total, const std::string& label) {
  if (!enabled_ || total <= 0) return;
  const int filled = static_cast<int>(kBarWidth * std::min(done, total) / total);
  draw("[" + std::string(filled, '#') + std::string(kBarWidth - filled, '.') + "] " +
       std::to_string(done) + "/" + std::to_string(total) + " " + label);
}

void Progress::count(long n, const std::string& label) {
  if (!enabled_ || n % kCountStep != 0) return;
  draw("  epoch " + std::to_string(n) + "  " + label);
}

}  // namespace ommgps::cli
