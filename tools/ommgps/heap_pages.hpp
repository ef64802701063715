#pragma once
// The process heap in transparent huge pages, for a command that allocates tens of MB.

namespace ommgps::cli {

// What glibc's tunable glibc.malloc.hugetlb=1 does, for a process started without it:
// grows the heap in one 64 MiB step and advises huge pages on it, so the route, PROJ and
// GDAL setup and the engine fault their heap in 2 MiB pages instead of 4 KiB ones (a 1 h
// match took ~2000 faults fewer, 10 % of its CPU time on this machine). Advice only: where
// the kernel declines, nothing changes.
void adviseHugePagesForTheHeap();

}  // namespace ommgps::cli
