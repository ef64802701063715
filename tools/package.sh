#!/usr/bin/env bash
# Builds the Debian package ommgps_<version>_<arch>.deb (CPack's DEB generator) from a build
# in BUILD_DIR (default build/) configured for the /usr prefix, and prints its path. Extra
# arguments go to cmake.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build}
"$root/tools/build.sh" -DCMAKE_INSTALL_PREFIX=/usr -DOMMGPS_BUILD_PLUGIN=ON "$@" >&2
rm -f "$build"/package/ommgps_*.deb
(cd "$build" && cpack -G DEB -B "$build/package" >&2)
ls "$build"/package/ommgps_*.deb
