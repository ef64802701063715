// adviseHugePagesForTheHeap against the kernel's own account of the process: /proc/self/smaps
// must show the heap advised for huge pages ("hg" in VmFlags), at least its 64 MiB step, and a
// block of several MiB must come from that heap rather than from an mmap of its own.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "../../../tools/ommgps/heap_pages.hpp"

namespace {

struct Mapping {
  std::uintptr_t begin = 0, end = 0;
  bool huge_advised = false;
};

// The mappings of this process, from /proc/self/smaps.
std::vector<Mapping> mappings() {
  std::vector<Mapping> out;
  std::ifstream smaps("/proc/self/smaps");
  for (std::string line; std::getline(smaps, line);) {
    std::uintptr_t b = 0, e = 0;
    char dash = 0;
    std::istringstream head(line);
    if (head >> std::hex >> b >> dash >> e && dash == '-') {
      out.push_back({b, e, false});
    } else if (line.rfind("VmFlags:", 0) == 0 && !out.empty()) {
      out.back().huge_advised = (line + " ").find(" hg ") != std::string::npos;
    }
  }
  return out;
}

bool sanitized() {
#if defined(__SANITIZE_ADDRESS__)
  return true;  // ASan's allocator neither uses brk nor honours mallopt
#else
  return false;
#endif
}

TEST(HeapPages, TheHeapIsAdvisedForHugePagesAndServesLargeBlocks) {
  std::ifstream thp("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string mode((std::istreambuf_iterator<char>(thp)), {});
  if (mode.empty() || mode.find("[never]") != std::string::npos) {
    GTEST_SKIP() << "transparent huge pages are off on this kernel";
  }
  if (sanitized()) GTEST_SKIP() << "a sanitizer's allocator replaces glibc's heap";
  if (std::getenv("GLIBC_TUNABLES")) GTEST_SKIP() << "GLIBC_TUNABLES set: the advice stands down";

  ommgps::cli::adviseHugePagesForTheHeap();
  std::uintptr_t advised = 0;
  for (const auto& m : mappings()) advised += m.huge_advised ? m.end - m.begin : 0;
  EXPECT_GE(advised, std::uintptr_t{60} << 20);

  const std::size_t size = std::size_t{8} << 20;
  void* volatile block = std::malloc(size);
  // Its start may sit in the heap's head below the first 2 MiB boundary: look at its end.
  const auto at = reinterpret_cast<std::uintptr_t>(block) + size - 1;
  bool inside = false;
  for (const auto& m : mappings()) inside |= m.huge_advised && at >= m.begin && at < m.end;
  EXPECT_TRUE(inside) << "an 8 MiB block was not served from the advised heap";
  std::free(block);
}

}  // namespace
