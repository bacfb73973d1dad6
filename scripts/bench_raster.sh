#!/usr/bin/env bash
# Rasterizer-algorithm benchmark (issue 7): for each scene and each
# raster.algorithm, a timed run's simulated cycles per triangle and per
# fragment (frames' render cycles over setup.triangles_out and
# raster.fragments, from report.json), the raster unit's busy cycles (the
# algorithm's own cost) per triangle, the small table's hit rate, and the
# wall and CPU time of the run (median of N). Prints each scene's
# screen-space triangle-size histogram (`gfxsim trace info`), then an
# aligned table; writes OUT/raster_bench.csv, OUT/raster_bench.txt (all
# that is printed) and keeps each pair's last report in OUT/runs.
#
# Usage: scripts/bench_raster.sh [-n N] [-b BUILD_DIR] [-o OUT] [-f FRAMES]
#   -n N       runs per scene and algorithm, the median wall time (default 3)
#   -b DIR     build folder with gfxsim (default: build)
#   -o OUT     output folder (default: BUILD_DIR/bench-raster)
#   -f FRAMES  frames of the generated scenes (default 2)
# Environment: SCENES (subset of "bunny640 bunny1080 sphere fill gears"),
#   ALGORITHMS (subset of "tiled edge_equation edge_walk small_table"),
#   EXTRA (more --set options for every run, e.g. table shape or costs).
# Wall times are of a machine shared with other jobs: compare them within
# one run of this script; the cycles are the model's and deterministic.
set -euo pipefail
cd "$(dirname "$0")/.."
RUNS=3 BUILD_DIR=build OUT="" FRAMES=2
while getopts "n:b:o:f:h" opt; do
  case $opt in
    n) RUNS=$OPTARG ;;
    b) BUILD_DIR=$OPTARG ;;
    o) OUT=$OPTARG ;;
    f) FRAMES=$OPTARG ;;
    h) sed -n '2,21p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "bench_raster: see -h" >&2; exit 2 ;;
  esac
done
[[ $RUNS =~ ^[1-9][0-9]*$ ]] || { echo "bench_raster: -n wants a positive integer, got '$RUNS'" >&2; exit 2; }
[[ $FRAMES =~ ^[1-9][0-9]*$ ]] || { echo "bench_raster: -f wants a positive integer, got '$FRAMES'" >&2; exit 2; }
OUT=${OUT:-$BUILD_DIR/bench-raster}
GFXSIM=$BUILD_DIR/gfxsim
BUNNY=/usr/share/glmark2/models/bunny.obj
SCENES=${SCENES:-bunny640 bunny1080 sphere fill gears}
ALGORITHMS=${ALGORITHMS:-tiled edge_equation edge_walk small_table}
EXTRA=${EXTRA:-}
[[ -x $GFXSIM ]] || { echo "bench_raster: $GFXSIM not built (cmake --build $BUILD_DIR --target gfxsim)" >&2; exit 1; }
[[ -f $BUNNY ]] || { echo "bench_raster: $BUNNY missing (apt-get install glmark2-data)" >&2; exit 1; }

mkdir -p "$OUT/traces" "$OUT/runs"
rm -f "$OUT/times.tsv"
txt=$OUT/raster_bench.txt
: >"$txt"
say() { echo "$@" | tee -a "$txt"; }

trace_of() {  # scene -> trace path (generated once per invocation)
  local s=$1 t=$OUT/traces/$1.gtrb
  case $s in
    bunny640) "$GFXSIM" gen mesh "$BUNNY" --size 640x480 --frames "$FRAMES" -o "$t" -q ;;
    bunny1080) "$GFXSIM" gen mesh "$BUNNY" --size 1920x1080 --frames "$FRAMES" -o "$t" -q ;;
    sphere) "$GFXSIM" gen sphere --count 100000 --frames "$FRAMES" -o "$t" -q ;;
    fill) "$GFXSIM" gen fill --frames "$FRAMES" -o "$t" -q ;;
    gears) t=traces/recorded/gears.trace ;;
    *) echo "bench_raster: unknown scene $s" >&2; exit 2 ;;
  esac
  echo "$t"
}

say "# scripts/bench_raster.sh -n $RUNS -f $FRAMES   ($(date -u +%Y-%m-%dT%H:%MZ), $(git rev-parse --short HEAD 2>/dev/null || echo '?'), EXTRA='$EXTRA')"
for scene in $SCENES; do
  trace=$(trace_of "$scene")
  say ""
  say "## $scene: $trace"
  "$GFXSIM" trace info "$trace" -q | sed -n '/^screen-space/,$p' | tee -a "$txt"
  for alg in $ALGORITHMS; do
    for ((i = 0; i < RUNS; i++)); do
      out=$OUT/runs/${scene}_${alg}
      rm -rf "$out"
      # %e wall, %U + %S CPU seconds of the run.
      # shellcheck disable=SC2086
      /usr/bin/time -f "%e %U %S" -o "$OUT/time.tmp" \
        "$GFXSIM" run "$trace" --out "$out" --no-frames -q --set sim.mode=timed --set raster.algorithm="$alg" $EXTRA
      echo "$scene	$alg	$(cat "$OUT/time.tmp")" >>"$OUT/times.tsv"
    done
  done
done
rm -f "$OUT/time.tmp"

/usr/bin/python3 - "$OUT" "$SCENES" "$ALGORITHMS" <<'EOF' | tee -a "$txt"
import csv, json, statistics, sys
out, scenes, algorithms = sys.argv[1], sys.argv[2].split(), sys.argv[3].split()
times = {}
for line in open(f"{out}/times.tsv"):
    scene, alg, t = line.rstrip("\n").split("\t")
    wall, user, sys_ = (float(x) for x in t.split())
    times.setdefault((scene, alg), []).append((wall, user + sys_))
rows = []
for scene in scenes:
    for alg in algorithms:
        j = json.load(open(f"{out}/runs/{scene}_{alg}/report.json"))
        tot = lambda k: j["total"][k]["value"] if k in j["total"] else 0
        tris, frags = tot("setup.triangles_out"), tot("raster.fragments")
        render = sum(f["render_cycles"] for f in j["frames"])
        busy = j["units"]["raster"]["busy_cycles"]
        hits, falls = tot("raster.table_lookups"), tot("raster.table_fallbacks")
        t = times[(scene, alg)]
        rows.append({
            "scene": scene, "algorithm": alg, "triangles": tris, "fragments": frags,
            "render_cycles": round(render), "cycles_per_triangle": render / tris if tris else 0,
            "cycles_per_fragment": render / frags if frags else 0,
            "raster_busy_cycles": round(busy), "raster_busy_per_triangle": busy / tris if tris else 0,
            "raster_busy_per_fragment": busy / frags if frags else 0,
            "table_hit_rate": hits / (hits + falls) if hits + falls else "",
            "bottleneck": j.get("bottleneck", ""),
            "wall_ms_median": 1000 * statistics.median(w for w, _ in t),
            "cpu_ms_median": 1000 * statistics.median(c for _, c in t), "runs": len(t)})
with open(f"{out}/raster_bench.csv", "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0]))
    w.writeheader()
    w.writerows(rows)
cols = [("scene", "{}"), ("algorithm", "{}"), ("triangles", "{}"), ("fragments", "{}"),
        ("render_cycles", "{}"), ("cycles_per_triangle", "{:.1f}"), ("cycles_per_fragment", "{:.3f}"),
        ("raster_busy_cycles", "{}"), ("raster_busy_per_triangle", "{:.2f}"), ("raster_busy_per_fragment", "{:.4f}"),
        ("table_hit_rate", "{}"), ("bottleneck", "{}"), ("wall_ms_median", "{:.0f}"), ("cpu_ms_median", "{:.0f}")]
heads = {"cycles_per_triangle": "cyc/tri", "cycles_per_fragment": "cyc/frag", "raster_busy_cycles": "raster_busy",
         "raster_busy_per_triangle": "busy/tri", "raster_busy_per_fragment": "busy/frag", "table_hit_rate": "hit",
         "wall_ms_median": "wall_ms", "cpu_ms_median": "cpu_ms", "render_cycles": "render_cyc"}
def cell(r, k, fmt):
    v = r[k]
    if k == "table_hit_rate":
        return "" if v == "" else f"{100 * v:.1f}%"
    return fmt.format(v)
table = [[heads.get(k, k) for k, _ in cols]] + [[cell(r, k, f) for k, f in cols] for r in rows]
width = [max(len(row[i]) for row in table) for i in range(len(cols))]
print()
print(f"## per scene and algorithm: timed mode; render_cyc = sum of the frames' render cycles (the same in "
      f"every run); wall_ms, cpu_ms = median of {rows[0]['runs']} runs")
for n, row in enumerate(table):
    print("  ".join(c.ljust(width[i]) if i < 2 or i == 11 else c.rjust(width[i]) for i, c in enumerate(row)))
    if n == 0:
        print("  ".join("-" * w for w in width))
print(f"\nCSV: {out}/raster_bench.csv")
EOF
