#!/usr/bin/env bash
# Builds gfxsim in Release and runs every benchmark binary of tests/bench,
# printing Google Benchmark's tables: median, mean, stddev and cv of 5
# repetitions each (read the medians). Times are CPU time of the process;
# on a shared machine also compare the wall-clock "Time" column.
#
# Usage: scripts/bench.sh [REGEX]     REGEX filters benchmarks (--benchmark_filter)
# Environment: BUILD_DIR (default: build), REPETITIONS (default: 5)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
REPETITIONS=${REPETITIONS:-5}

scripts/setup.sh
generator=()
[[ -f "$BUILD_DIR/CMakeCache.txt" ]] || generator=(-G Ninja)
log=$(mktemp /tmp/gfxsim-bench-build.XXXXXX)
trap 'rm -f "$log"' EXIT
if ! { cmake -S . -B "$BUILD_DIR" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release -DGFXSIM_BUILD_BENCH=ON &&
       cmake --build "$BUILD_DIR" -j2; } >"$log" 2>&1; then
  tail -40 "$log" >&2
  echo "bench: the Release build failed (full log above)" >&2
  exit 1
fi

filter=()
[[ $# -ge 1 ]] && filter=("--benchmark_filter=$1")
found=0
for bench in "$BUILD_DIR"/tests/bench/*; do
  [[ -f "$bench" && -x "$bench" ]] || continue
  found=1
  echo "== $(basename "$bench")"
  "$bench" --benchmark_repetitions="$REPETITIONS" --benchmark_report_aggregates_only=true "${filter[@]}"
  echo
done
if [[ $found -eq 0 ]]; then
  echo "bench: no benchmark binaries in $BUILD_DIR/tests/bench" >&2
  exit 1
fi
