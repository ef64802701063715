#!/usr/bin/env bash
# The README's main command: installs what is missing, builds, and runs the main job on the
# bundled sample data: `ommgps demo` simulates the sample London bus trip, matches it with
# OMMGPS, prints the paper-style tables and writes out/sample-match.gpkg.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/bootstrap.sh"
"$root/tools/build.sh"
"${BUILD_DIR:-$root/build}/tools/ommgps/ommgps" demo --out "$root/out"
