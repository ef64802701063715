#include "heap_pages.hpp"

#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>

namespace ommgps::cli {
namespace {
constexpr std::size_t kHugePage = std::size_t{2} << 20;
constexpr std::size_t kHeapStep = std::size_t{64} << 20;
}  // namespace

void adviseHugePagesForTheHeap() {
#ifdef MADV_HUGEPAGE
  if (std::getenv("GLIBC_TUNABLES")) return;  // the user tunes malloc already
  auto* start = static_cast<char*>(sbrk(0));
  // Blocks up to 32 MiB come from the heap instead of an mmap each (4 KiB faults again),
  // and the heap grows and shrinks in 64 MiB steps.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TOP_PAD, static_cast<int>(kHeapStep));
  mallopt(M_TRIM_THRESHOLD, static_cast<int>(2 * kHeapStep));
  // More than the heap has free: it grows by this and M_TOP_PAD (volatile: the pair is kept).
  void* volatile probe = std::malloc(kHugePage);
  std::free(probe);
  auto* end = static_cast<char*>(sbrk(0));
  const auto first = (reinterpret_cast<std::uintptr_t>(start) + kHugePage - 1) & ~(kHugePage - 1);
  const auto last = reinterpret_cast<std::uintptr_t>(end) & ~(kHugePage - 1);
  if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#endif
}

}  // namespace ommgps::cli
