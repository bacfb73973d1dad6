#!/usr/bin/env bash
# Read speed of gfxsim's apitrace importer next to `apitrace dump` on the same
# files: the committed recordings and the benchmark's synthetic 2M-call trace.
# Prints one table: file size, gfxsim's MB/s of .trace file and calls/s
# (Google Benchmark, median of REPETITIONS), and apitrace dump's MB/s (median
# of REPETITIONS runs, output to /dev/null). Both are CPU time (user+system),
# so that the figures hold on a shared, loaded machine; apitrace dump's
# include its process start (about 10 ms), which dominates the small files. apitrace dump also
# formats every call as text, so it does more work than the importer: the
# comparison says how a replay's input stage compares with the usual tool,
# not that the parsers are equal.
#
# Usage: scripts/bench_apitrace.sh        Environment: BUILD_DIR (default: build), REPETITIONS (default: 5)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
REPETITIONS=${REPETITIONS:-5}
command -v apitrace >/dev/null || { echo "bench_apitrace: apitrace is missing: scripts/setup.sh --record" >&2; exit 1; }

generator=()
[[ -f "$BUILD_DIR/CMakeCache.txt" ]] || generator=(-G Ninja)
log=$(mktemp /tmp/gfxsim-bench-build.XXXXXX)
json=$(mktemp /tmp/gfxsim-bench-json.XXXXXX)
trap 'rm -f "$log" "$json"' EXIT
if ! { cmake -S . -B "$BUILD_DIR" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release -DGFXSIM_BUILD_BENCH=ON &&
       cmake --build "$BUILD_DIR" -j2 --target apitrace_bench; } >"$log" 2>&1; then
  tail -40 "$log" >&2
  echo "bench_apitrace: the Release build failed (full log above)" >&2
  exit 1
fi
"$BUILD_DIR/tests/bench/apitrace_bench" --benchmark_repetitions="$REPETITIONS" --benchmark_report_aggregates_only=true \
  --benchmark_format=json >"$json" 2>/dev/null

/usr/bin/python3 - "$json" "$REPETITIONS" <<'EOF'
import json, os, resource, statistics, subprocess, sys, tempfile

report = json.load(open(sys.argv[1]))
reps = int(sys.argv[2])
files = {
    "gears": "traces/recorded/gears.trace",
    "demo": "traces/recorded/demo.trace",
    "bunny": "traces/recorded/bunny.trace",
    "piglit_tri": "traces/recorded/piglit_tri.trace",
    "Synthetic2M": os.path.join(tempfile.gettempdir(), "gfxsim-apitrace-bench.trace"),
}
medians = {}
for b in report["benchmarks"]:
    if b.get("aggregate_name") != "median":
        continue
    key = b["run_name"].split("/")[-1].replace("BM_", "")
    medians[key] = b

def cpu_of_children():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime

def dump_seconds(path):
    times = []
    for _ in range(reps):
        t0 = cpu_of_children()
        subprocess.run(["apitrace", "dump", path], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
        times.append(cpu_of_children() - t0)
    return statistics.median(times)

print(f"{'trace':<12} {'file KB':>9} {'apitrace calls':>15} {'gfxsim MB/s':>12} {'gfxsim Mcalls/s':>16} "
      f"{'apitrace dump MB/s':>19} {'speed-up':>9}")
for key, path in files.items():
    if key not in medians or not os.path.exists(path):
        continue
    b = medians[key]
    size = os.path.getsize(path)
    ours = b["bytes_per_second"] / 1e6
    theirs = size / dump_seconds(path) / 1e6
    print(f"{key:<12} {size / 1024:>9.1f} {int(b['apitrace_calls']):>15} {ours:>12.1f} {b['calls/s'] / 1e6:>16.2f} "
          f"{theirs:>19.1f} {ours / theirs:>8.1f}x")
print(f"(CPU time: gfxsim the median of {reps} Google Benchmark repetitions, apitrace dump the median of {reps} runs "
      "including its process start; gfxsim calls/s counts the calls it yields)")
EOF
