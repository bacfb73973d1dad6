#!/usr/bin/env bash
# Speed of gfxsim's functional path next to Mesa llvmpipe on one thread
# (LP_NUM_THREADS=1), on the bunny mesh and the fill scene at 1280x720, in
# one process run (tests/bench/functional_bench.cpp says what is timed).
# Prints one markdown table: median CPU and wall ms/frame each, the ratios, and gfxsim's
# triangles/s and shaded fragments/s.
#
# Usage: scripts/bench_functional.sh [--replays R] [--frames F] [--mesh FILE]
# Environment: BUILD_DIR (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}

generator=()
[[ -f "$BUILD_DIR/CMakeCache.txt" ]] || generator=(-G Ninja)
log=$(mktemp /tmp/gfxsim-bench-build.XXXXXX)
trap 'rm -f "$log"' EXIT
if ! { cmake -S . -B "$BUILD_DIR" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release -DGFXSIM_BUILD_BENCH=ON &&
       cmake --build "$BUILD_DIR" -j2 --target functional_bench; } >"$log" 2>&1; then
  tail -40 "$log" >&2
  echo "bench_functional: the Release build failed (full log above)" >&2
  exit 1
fi
exec "$BUILD_DIR/tests/bench/functional_bench" "$@"
