#!/usr/bin/env bash
# Builds the Debian package (tools/package.sh) and checks it as a user would meet it:
# lintian reports no error; unpacked into a scratch root with dpkg-deb -x (not installed),
# its `ommgps demo` finds its sample data and runs, and qgis_process.bin, pointed at the
# scratch root's QGIS plugin folder, lists the ommgps provider. Prints the package's size
# and Depends line. Usage: tools/check-package.sh [PACKAGE.deb] (default: build it).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
deb=${1:-$("$root/tools/package.sh")}
echo "package: $deb ($(du -k "$deb" | cut -f1) KiB)"
dpkg-deb -f "$deb" Depends | sed 's/^/Depends: /'

lintian --fail-on error --tag-display-limit 0 "$deb"

scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
dpkg-deb -x "$deb" "$scratch/root"
(cd "$scratch" && "$scratch/root/usr/bin/ommgps" demo --out "$scratch/demo" >"$scratch/demo.log")
grep -q "$scratch/root/usr/share/ommgps/sample-route.geojson" "$scratch/demo.log" ||
  { echo "check-package: the demo did not use the package's sample data" >&2; exit 1; }
test -s "$scratch/demo/sample-match.gpkg"

# A fresh profile, in which qgis_process 3.22 loads the plugin once it is enabled.
mkdir -p "$scratch/home/runtime" && chmod 700 "$scratch/home/runtime"
in_scratch_qgis() {
  HOME="$scratch/home" XDG_RUNTIME_DIR="$scratch/home/runtime" QT_QPA_PLATFORM=offscreen \
    QGIS_PLUGINPATH="$scratch/root/usr/share/qgis/python/plugins" \
    env -u PYTHONPATH -u PYTHONHOME qgis_process.bin "$@"
}
in_scratch_qgis plugins enable ommgps >"$scratch/enable.txt" 2>&1 ||
  { cat "$scratch/enable.txt" >&2; echo "check-package: cannot enable the plugin" >&2; exit 1; }
in_scratch_qgis list >"$scratch/list.txt" 2>&1
grep -q "ommgps:matchtrip" "$scratch/list.txt" ||
  { cat "$scratch/list.txt" >&2; echo "check-package: no ommgps provider" >&2; exit 1; }
echo "check-package: lintian clean of errors, demo ran from $scratch/root, provider listed"
