#!/usr/bin/env bash
# Runs every libFuzzer target of tests/fuzz (or those of FUZZ_TARGETS, space-separated) for
# SECONDS each (default 15), seeded from the committed corpus (tests/fuzz/corpus/<target>/)
# and from the real files of ../shared/data where present. Builds FUZZ_BUILD_DIR (default build-fuzz/) with clang, ASan and UBSan first.
# Exits non-zero if a target crashed, hung, leaked or hit a sanitizer report; the input that
# did it is left in FUZZ_BUILD_DIR/artifacts/<target>/ (replay: <target> <that file>).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-15}
build=${FUZZ_BUILD_DIR:-$root/build-fuzz}
jobs=${JOBS:-$(nproc)}
shared=${OMMGPS_SHARED_DATA:-$root/../shared/data}
targets=(fuzz_rinex_observation fuzz_rinex_navigation fuzz_nmea fuzz_trip_csv fuzz_engine
  fuzz_trip_pipeline)
[ -z "${FUZZ_TARGETS:-}" ] || read -r -a targets <<<"$FUZZ_TARGETS"

# -O1 -g1 without NDEBUG: assertions (Eigen's index checks) stay on, line numbers are kept
# for the reports, and the instrumented build takes about half the time of -O2 -g.
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DOMMGPS_FUZZ=ON -DOMMGPS_SANITIZE=ON \
  -DOMMGPS_BUILD_TESTS=OFF -DOMMGPS_BUILD_PLUGIN=OFF >/dev/null
cmake --build "$build" --target "${targets[@]}" -j "$jobs"

# The real files that seed each target (globs below ../shared/data; absent ones are skipped).
shared_seeds() {
  case "$1" in
    fuzz_rinex_observation)
      echo 'static/*/*.??o static/*/*_MO.rnx* hatanaka-pairs/*.??[dDoO] hatanaka-pairs/*.crx' \
        'hatanaka-pairs/*.rnx smartloc-*/*.obs' ;;
    fuzz_rinex_navigation)
      echo 'static/*/*.??n static/*/*_MN.rnx smartloc-*/*.??[ng] smartloc-*/BRDC*.rnx' ;;
    fuzz_nmea) echo 'nmea-samples/*.nmea nmea-samples/*.log' ;;
    fuzz_trip_csv) echo 'smartloc-*/*.csv wmata-bus-avl-gtfs/*.csv' ;;
    *) ;;
  esac
}

# A folder of links to the shared seeds of one target (libFuzzer takes corpus folders).
seed_dir() {
  local dir="$build/seeds/$1"
  rm -rf "$dir" && mkdir -p "$dir"
  [ -d "$shared" ] || { echo "$dir"; return; }
  local patterns pattern file
  read -r -a patterns <<<"$(shared_seeds "$1")"  # read does not expand the globs here
  for pattern in "${patterns[@]}"; do
    for file in "$shared"/$pattern; do
      [ -f "$file" ] && ln -s "$file" "$dir/$(basename "$file")"
    done
  done
  echo "$dir"
}

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
[ -d "$shared" ] || echo "fuzz: $shared absent: seeding from the committed corpus only"
failed=()
for t in "${targets[@]}"; do
  work="$build/corpus/$t" artifacts="$build/artifacts/$t/"
  mkdir -p "$work" "$artifacts"
  seeds=$(seed_dir "$t")
  echo "fuzz: $t for ${seconds}s ($(find "$seeds" -mindepth 1 | wc -l) shared seeds)"
  # -max_len: big seeds (a 24 h RINEX file) are cut to their first 16 KB, the header and the
  # first epochs, which keeps runs fast; -timeout: one input taking longer is a hang.
  if ! "$build/tests/fuzz/$t" -max_total_time="$seconds" -max_len=16384 -timeout=20 \
      -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$artifacts" \
      "$work" "$root/tests/fuzz/corpus/$t" "$seeds" >"$build/$t.log" 2>&1; then
    failed+=("$t")
    tail -n 60 "$build/$t.log"
  fi
  grep -E '^stat::number_of_executed_units|^stat::peak_rss_mb' "$build/$t.log" | tr '\n' ' '
  echo
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: FAILED: ${failed[*]} (inputs in $build/artifacts/)"
  exit 1
fi
echo "fuzz: ${#targets[@]} targets ran ${seconds}s each without a finding"
