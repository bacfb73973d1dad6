#!/usr/bin/env bash
# Configures and builds gfxsim (Release) into build/, or into $GFXSIM_BUILD_DIR.
# Extra arguments go to cmake's configure step (e.g. -DGFXSIM_SANITIZE=ON).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${GFXSIM_BUILD_DIR:-$root/build}
jobs=${GFXSIM_JOBS:-$(nproc)}
generator=()
if command -v ninja >/dev/null 2>&1; then generator=(-G Ninja); fi
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  cmake -S "$root" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
elif [[ $# -gt 0 ]]; then
  cmake -S "$root" -B "$build" "$@" >/dev/null
fi
cmake --build "$build" -j "$jobs"
