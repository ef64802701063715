#!/usr/bin/env bash
# The README's test command: installs what is missing, checks the C++ sources are as
# clang-format writes them (tools/check-format.sh), builds, and runs the whole suite;
# then the Python suite (pytest); builds the Debian package and checks it
# (tools/check-package.sh: lintian, then the demo and qgis_process from an unpacked scratch
# root); then the same suite under ASan+UBSan (tools/sanitize.sh) and a bounded fuzz run of
# every reader and the engine (tools/fuzz.sh, FUZZ_SECONDS per target, default 15). Each
# step's wall time is printed at the end.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
timings=()
trap 'printf "test.sh: %s\n" "${timings[@]}"' EXIT  # also when a step fails
step() {
  local name=$1 start=$SECONDS rc=0
  shift
  "$@" || rc=$?
  local status=""
  [ "$rc" -eq 0 ] || status=" (failed, exit $rc)"
  timings+=("$(printf '%-10s %5d s%s' "$name" $((SECONDS - start)) "$status")")
  return "$rc"
}
step bootstrap "$root/tools/bootstrap.sh"
step format "$root/tools/check-format.sh"
step build "$root/tools/build.sh"
step ctest ctest --test-dir "${BUILD_DIR:-$root/build}" --output-on-failure -j "$(nproc)"
# The Python suite (tests/python) against the same build, with Debian's python3 (a pyenv one
# on PATH would miss the Debian modules).
step pytest env OMMGPS_BUILD_DIR="${BUILD_DIR:-$root/build}" /usr/bin/python3 -m pytest -q \
  -p no:cacheprovider "$root/tests/python"
step package "$root/tools/check-package.sh"
step sanitize "$root/tools/sanitize.sh"
step fuzz "$root/tools/fuzz.sh" "${FUZZ_SECONDS:-15}"
