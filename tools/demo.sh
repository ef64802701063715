#!/usr/bin/env bash
# The README's main command: installs what is missing, builds, and runs the main job on the
# bundled sample data, writing out/ in the project folder.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/bootstrap.sh"
"$root/tools/build.sh"
mkdir -p "$root/out"
"${BUILD_DIR:-$root/build}/tools/ommgps/ommgps" route \
  --route "$root/data/sample-route.geojson" --dtm "$root/data/sample-dtm.tif" \
  --out "$root/out/sample-route.gpkg"
