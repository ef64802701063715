#include "ommgps/io/atomic_output.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <string_view>
#include <system_error>
#include <vector>

namespace ommgps::io {
namespace {
std::atomic<unsigned> g_sequence{0};  // distinct temporaries for several outputs of one process

constexpr const char* kSidecars[] = {"", "-journal", "-wal", "-shm"};  // SQLite's, for a .gpkg

// Takes `prefix` off the front of `text`; false where text does not start with it.
bool consume(std::string_view& text, std::string_view prefix) {
  if (text.substr(0, prefix.size()) != prefix) return false;
  text.remove_prefix(prefix.size());
  return true;
}

// Takes one or more decimal digits off the front of `text`.
bool consumeDigits(std::string_view& text) {
  std::size_t n = 0;
  while (n < text.size() && std::isdigit(static_cast<unsigned char>(text[n]))) ++n;
  text.remove_prefix(n);
  return n > 0;
}

// Whether `name` is one the constructor gives for `final_path`,
// ".<name>.<pid>-<n>.tmp<ext>", with one of SQLite's sidecar suffixes or none.
bool isTemporaryOf(std::string_view name, const std::filesystem::path& final_path) {
  const std::string head = "." + final_path.filename().string() + ".";
  const std::string tail = ".tmp" + final_path.extension().string();
  if (!consume(name, head) || !consumeDigits(name) || !consume(name, "-") || !consumeDigits(name) ||
      !consume(name, tail)) {
    return false;
  }
  return std::find(std::begin(kSidecars), std::end(kSidecars), name) != std::end(kSidecars);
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
  std::error_code error;
  std::vector<std::filesystem::path> stray;
  for (const auto& entry : std::filesystem::directory_iterator(dir, error)) {
    if (isTemporaryOf(entry.path().filename().string(), final_path)) stray.push_back(entry.path());
  }
  for (const auto& p : stray) std::filesystem::remove(p, error);
  return static_cast<int>(stray.size());
}

}  // namespace ommgps::io
