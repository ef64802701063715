#!/usr/bin/env bash
# Generates data/sample-dtm.tif, the bundled DTM for data/sample-route.geojson: an analytic,
# gently rolling surface (no map product involved) in EPSG:27700 with ODN-like heights of
# about 16-44 m and slopes up to about 3.5 %, on 10 m node spacing, covering the route with a margin
# of 1.5-2 km. Reproducible: awk writes an ESRI ASCII grid (node centres, xllcorner), which
# gdal_translate turns into a DEFLATE-compressed Float32 GeoTIFF.
#   tools/make-sample-dtm.sh [output.tif]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$root/data/sample-dtm.tif}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# Grid: lower-left corner and size (the route spans E 527950-529400, N 180990-182700).
xll=526000 yll=179000 cell=10 ncols=500 nrows=550
awk -v xll=$xll -v yll=$yll -v c=$cell -v nc=$ncols -v nr=$nrows 'BEGIN {
  pi = 3.14159265358979
  printf "ncols %d\nnrows %d\nxllcorner %d\nyllcorner %d\ncellsize %d\nNODATA_value -9999\n", nc, nr, xll, yll, c
  for (j = 0; j < nr; j++) {
    n = yll + (nr - j - 0.5) * c   # first row is the northernmost
    line = ""
    for (i = 0; i < nc; i++) {
      e = xll + (i + 0.5) * c
      # A broad rise to the north, one long swell and a shorter ripple across it.
      h = 30 + 0.0012 * (n - 181800) \
          + 8 * sin(2 * pi * (e - 526000) / 4200) * cos(2 * pi * (n - 179000) / 5100) \
          + 4 * sin(2 * pi * (e + 0.6 * n) / 1300)
      line = line sprintf(i ? " %.2f" : "%.2f", h)
    }
    print line
  }
}' > "$tmp/dtm.asc"
gdal_translate -q -of GTiff -ot Float32 -a_srs EPSG:27700 \
  -co COMPRESS=DEFLATE -co PREDICTOR=3 -co ZLEVEL=9 -co TILED=YES \
  "$tmp/dtm.asc" "$out"
echo "wrote $out ($(stat -c %s "$out") bytes)"
