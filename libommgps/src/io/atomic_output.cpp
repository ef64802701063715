#include "ommgps/io/atomic_output.hpp"

#include <unistd.h>

#include <atomic>
#include <system_error>

namespace ommgps::io {
namespace {
std::atomic<unsigned> g_sequence{0};  // distinct temporaries for several outputs of one process
}

AtomicOutput::AtomicOutput(std::filesystem::path final_path) : final_(std::move(final_path)) {
  const auto dir = final_.parent_path();
  if (!dir.empty()) std::filesystem::create_directories(dir);
  temp_ = dir / ("." + final_.filename().string() + "." + std::to_string(::getpid()) + "-" +
                 std::to_string(g_sequence++) + ".tmp" + final_.extension().string());
}

AtomicOutput::~AtomicOutput() {
  if (committed_) return;
  std::error_code ignored;  // best effort: a destructor must not throw
  for (const char* sidecar : {"", "-journal", "-wal", "-shm"}) {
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

}  // namespace ommgps::io
