#!/usr/bin/env bash
# Writes the reference frames of a gfxsim trace: the trace replayed on Mesa
# (OSMesa, llvmpipe) by gfx_osmesa_replay, one OUTDIR/frame_NNNN.png per
# presented frame (0-based, top scanline first). Builds the replayer into
# build/ first if it is missing or stale.
#
#   scripts/reference_frames.sh TRACE OUTDIR [gfx_osmesa_replay options, e.g. --frames 0-9]
#
# Environment: GFXSIM_BUILD (build folder, default build/), GALLIUM_DRIVER
# (default llvmpipe), LP_NUM_THREADS (llvmpipe's rasterizer threads).
# Exit status: that of gfx_osmesa_replay (2: bad trace or options).
set -euo pipefail

if [[ $# -lt 2 ]]; then
  echo "usage: scripts/reference_frames.sh TRACE OUTDIR [--frames A-B] [--quiet]" >&2
  exit 2
fi
trace=$1 out=$2
shift 2

here=$(cd "$(dirname "$0")/.." && pwd)
build=${GFXSIM_BUILD:-$here/build}
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
# Quiet when up to date; the build's own errors otherwise.
if ! log=$(cmake --build "$build" -j2 --target gfx_osmesa_replay 2>&1); then
  echo "$log" >&2
  echo "reference_frames: build failed" >&2
  exit 1
fi

export GALLIUM_DRIVER=${GALLIUM_DRIVER:-llvmpipe}
exec "$build/gfx_osmesa_replay" "$trace" --out "$out" "$@"
