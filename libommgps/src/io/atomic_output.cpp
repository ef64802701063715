#include "ommgps/io/atomic_output.hpp"

#include <unistd.h>

#include <atomic>
#include <regex>
#include <system_error>
#include <vector>

namespace ommgps::io {
namespace {
std::atomic<unsigned> g_sequence{0};  // distinct temporaries for several outputs of one process

constexpr const char* kSidecars[] = {"", "-journal", "-wal", "-shm"};  // SQLite's, for a .gpkg

std::string regexQuoted(const std::string& text) {
  static const std::regex special(R"([.^$|()\[\]{}*+?\\])");
  return std::regex_replace(text, special, R"(\$&)");
}
}  // namespace

AtomicOutput::AtomicOutput(std::filesystem::path final_path) : final_(std::move(final_path)) {
  const auto dir = final_.parent_path();
  if (!dir.empty()) std::filesystem::create_directories(dir);
  temp_ = dir / ("." + final_.filename().string() + "." + std::to_string(::getpid()) + "-" +
                 std::to_string(g_sequence++) + ".tmp" + final_.extension().string());
}

AtomicOutput::~AtomicOutput() {
  if (committed_) return;
  std::error_code ignored;  // best effort: a destructor must not throw
  for (const char* sidecar : kSidecars) {
    std::filesystem::remove(temp_.string() + sidecar, ignored);
  }
}

void AtomicOutput::commit() {
  if (!std::filesystem::exists(temp_)) {
    throw std::filesystem::filesystem_error(
        "nothing was written to the temporary output", temp_, final_,
        std::make_error_code(std::errc::no_such_file_or_directory));
  }
  std::filesystem::rename(temp_, final_);
  committed_ = true;
}

int AtomicOutput::removeStrayTemporaries(const std::filesystem::path& final_path) {
  const auto dir =
      final_path.parent_path().empty() ? std::filesystem::path(".") : final_path.parent_path();
  // The names the constructor gives: ".<name>.<pid>-<n>.tmp<ext>", then a sidecar suffix.
  const std::regex temporary(
      R"(\.)" + regexQuoted(final_path.filename().string()) + R"(\.[0-9]+-[0-9]+\.tmp)" +
      regexQuoted(final_path.extension().string()) + "(-journal|-wal|-shm)?");
  std::error_code error;
  std::vector<std::filesystem::path> stray;
  for (const auto& entry : std::filesystem::directory_iterator(dir, error)) {
    if (std::regex_match(entry.path().filename().string(), temporary))
      stray.push_back(entry.path());
  }
  for (const auto& p : stray) std::filesystem::remove(p, error);
  return static_cast<int>(stray.size());
}

}  // namespace ommgps::io
