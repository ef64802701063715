#!/usr/bin/env bash
# The whole test suite under AddressSanitizer and UndefinedBehaviorSanitizer, in ASAN_BUILD_DIR
# (default build-asan/). The QGIS plugin is left out: QGIS's own libraries are not ASan-clean.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${ASAN_BUILD_DIR:-$root/build-asan}
jobs=${JOBS:-$(nproc)}
# -O1 -g1 without NDEBUG: assertions stay on, reports keep line numbers, and the build takes
# about half the time of the sanitized -O2 -g one.
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DOMMGPS_SANITIZE=ON \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  -DOMMGPS_BUILD_PLUGIN=OFF >/dev/null
cmake --build "$build" -j "$jobs"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# Sanitized code runs 2-3 times slower: ctest's per-test timeout is scaled with it.
ctest --test-dir "$build" --output-on-failure -j "$jobs" --timeout 3000
