#!/usr/bin/env bash
# Antialiasing benchmark (issue 6): for each scene and each mode / sample
# count, the wall time of a functional run (median of RUNS), the simulated
# GPU cycles and bus bytes of one timed run, and the RMSE and PSNR of the
# functional frames against `analytic` (exact box coverage, or 1024x
# supersampling where exact visibility is out of reach: depth-tested
# scenes). Writes OUT/aa_bench.csv and OUT/aa_bench.txt (aligned table) and
# prints the table.
#
# Usage: scripts/bench_aa.sh            (default: 320x240 2D scenes, 3 runs)
# Environment: BUILD_DIR (default: build), OUT (default: BUILD_DIR/bench-aa),
#   RUNS (3), SIZE (320x240; radial, comb, random, bunny), SCENES
#   ("radial comb bunny gears random"), MODES (a subset of the list below,
#   by label), WHATIF (extra "unit.key=value ..." for every run, e.g.
#   "memory.cas_cycles=0 memory.row_miss_cycles=0").
# Wall times are of a machine shared with other jobs: compare them within
# one run of this script, and read cycles for the hardware cost.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
OUT=${OUT:-$BUILD_DIR/bench-aa}
RUNS=${RUNS:-3}
SIZE=${SIZE:-320x240}
SCENES=${SCENES:-radial comb bunny gears random}
GFXSIM=$BUILD_DIR/gfxsim
BUNNY=/usr/share/glmark2/models/bunny.obj
[[ -x $GFXSIM ]] || { echo "bench_aa: $GFXSIM not built (cmake --build $BUILD_DIR --target gfxsim)" >&2; exit 1; }

# label | raster.* settings (space separated key=value)
ALL_MODES=(
  "none|aa=none"
  "ssaa4|aa=ssaa samples=4"
  "ssaa16|aa=ssaa samples=16"
  "ssaa64|aa=ssaa samples=64"
  "ssaa256|aa=ssaa samples=256"
  "ssaa4_rot|aa=ssaa samples=4 aa_pattern=rotated"
  "ssaa16_rot|aa=ssaa samples=16 aa_pattern=rotated"
  "ssaa64_rot|aa=ssaa samples=64 aa_pattern=rotated"
  "ssaa256_rot|aa=ssaa samples=256 aa_pattern=rotated"
  "ssaa16_tent|aa=ssaa samples=16 aa_filter=tent"
  "ssaa16_mitchell|aa=ssaa samples=16 aa_filter=mitchell"
  "msaa2|aa=msaa samples=2"
  "msaa4|aa=msaa samples=4"
  "msaa8|aa=msaa samples=8"
  "msaa16|aa=msaa samples=16"
  "line|aa=line"
  "line_step|aa=line line_blend=step"
  "line_nocolor|aa=line line_color_weight=false"
  "line_tent|aa=line aa_filter=tent"
  "analytic|aa=analytic"
)
MODES=${MODES:-}
WHATIF=${WHATIF:-}
whatif_args=()
for kv in $WHATIF; do whatif_args+=(--set "$kv"); done

mkdir -p "$OUT/traces"
csv=$OUT/aa_bench.csv
echo "scene,mode,raster_settings,wall_ms_median,wall_ms_timed,gpu_cycles,bus_bytes,aa_bus_bytes,rmse,psnr_db" >"$csv"

sets_of() {  # "k=v k=v" -> --set raster.k=v ...
  local s=()
  for kv in $1; do s+=(--set "raster.$kv"); done
  echo "${s[@]}"
}

now_ms() { echo $(( $(date +%s%N) / 1000000 )); }

make_trace() {  # scene -> trace path
  local scene=$1 t
  case $scene in
    radial|comb|random) t=$OUT/traces/$scene.gtrb
      [[ -f $t ]] || "$GFXSIM" gen "$scene" --size "$SIZE" -o "$t" -q ;;
    bunny) t=$OUT/traces/bunny.gtrb
      [[ -f $t ]] || "$GFXSIM" gen mesh "$BUNNY" --size "$SIZE" -o "$t" -q ;;
    gears) t=traces/recorded/gears.trace ;;
    *) echo "bench_aa: unknown scene $scene" >&2; exit 2 ;;
  esac
  echo "$t"
}

# RMSE over R, G, B of all frames (as model/image.h defines it) and PSNR.
metrics() {  # dir_a dir_ref -> "rmse,psnr"
  /usr/bin/python3 - "$1" "$2" <<'EOF'
import glob, math, os, sys
import numpy as np
from PIL import Image
a, ref = sys.argv[1], sys.argv[2]
se, n = 0.0, 0
for f in sorted(glob.glob(os.path.join(ref, "frames", "frame_*.png"))):
    x = np.asarray(Image.open(os.path.join(a, "frames", os.path.basename(f))).convert("RGBA"), dtype=np.float64)[..., :3]
    y = np.asarray(Image.open(f).convert("RGBA"), dtype=np.float64)[..., :3]
    se += float(((x - y) ** 2).sum()); n += x.size
rmse = math.sqrt(se / n)
print(f"{rmse:.4f},{(20 * math.log10(255 / rmse)) if rmse > 0 else float('inf'):.2f}")
EOF
}

for scene in $SCENES; do
  trace=$(make_trace "$scene")
  ref=$OUT/$scene/analytic
  for entry in "${ALL_MODES[@]}"; do
    label=${entry%%|*}
    settings=${entry#*|}
    if [[ -n $MODES && " $MODES " != *" $label "* && $label != analytic ]]; then continue; fi
    read -r -a set_args <<<"$(sets_of "$settings")"
    set_args+=("${whatif_args[@]}")
    dir=$OUT/$scene/$label
    times=()
    for ((i = 0; i < RUNS; i++)); do
      rm -rf "$dir"
      t0=$(now_ms)
      "$GFXSIM" run "$trace" --out "$dir" -q --set sim.mode=functional "${set_args[@]}"
      times+=($(($(now_ms) - t0)))
    done
    median=$(printf '%s\n' "${times[@]}" | sort -n | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }')
    cycles="" bus="" aabus="" wall_t=""
    if [[ $label != analytic ]]; then
      t0=$(now_ms)
      "$GFXSIM" run "$trace" --out "$dir.timed" -q --no-frames --set sim.mode=timed "${set_args[@]}"
      wall_t=$(($(now_ms) - t0))
      IFS=, read -r cycles bus aabus < <(/usr/bin/python3 scripts/plot_aa.py --timed-figures "$dir.timed/report.json")
      rm -rf "$dir.timed"
    fi
    echo "$scene,$label,$settings,$median,$wall_t,$cycles,$bus,$aabus,REF" >>"$csv.tmp.$scene"
    echo "  $scene $label: ${median} ms, cycles ${cycles:-n/a}" >&2
  done
  # Errors once the reference exists (analytic is last in the list).
  while IFS=, read -r s label settings median wall_t cycles bus aabus _; do
    m=$(metrics "$OUT/$s/$label" "$ref")
    echo "$s,$label,$settings,$median,$wall_t,$cycles,$bus,$aabus,$m" >>"$csv"
  done <"$csv.tmp.$scene"
  rm -f "$csv.tmp.$scene"
  # Keep only the frames the plots and docs may show.
  find "$OUT/$scene" -name 'frame_*.png' ! -name 'frame_0000.png' -delete
done

/usr/bin/python3 scripts/plot_aa.py --table "$csv" | tee "$OUT/aa_bench.txt"
echo "bench_aa: $csv, $OUT/aa_bench.txt (plots: /usr/bin/python3 scripts/plot_aa.py $csv DIR)" >&2
