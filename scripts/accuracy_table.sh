#!/usr/bin/env bash
# Prints the README's accuracy table: every golden comparison (the traces the
# golden tests check, tests/golden/golden_cases.cpp) rendered by gfxsim's
# functional path and by Mesa llvmpipe in process, as a markdown table per
# group: traces, frames, pixels, differing pixels, largest channel
# difference, lowest PSNR of any frame, and the seconds the group took.
# Each trace that differs is named on stderr with its first differing pixel.
#
# Usage: scripts/accuracy_table.sh [GROUP...]     (default: every group)
# Environment: BUILD_DIR (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}

generator=()
[[ -f "$BUILD_DIR/CMakeCache.txt" ]] || generator=(-G Ninja)
log=$(mktemp /tmp/gfxsim-accuracy-build.XXXXXX)
trap 'rm -f "$log"' EXIT
if ! { cmake -S . -B "$BUILD_DIR" "${generator[@]}" &&
       cmake --build "$BUILD_DIR" -j2 --target gfx_golden_table; } >"$log" 2>&1; then
  tail -40 "$log" >&2
  echo "accuracy_table: the build failed (full log above)" >&2
  exit 1
fi
grep -qw fma /proc/cpuinfo || echo "accuracy_table: warning: this CPU has no FMA, llvmpipe rounds differently (MESA_RULES.md)" >&2
exec "$BUILD_DIR/gfx_golden_table" "$@"
