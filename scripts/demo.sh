#!/usr/bin/env bash
# Quick start, part 1: installs what is missing, builds, and replays a bundled
# recording of a real OpenGL program (glxgears, recorded with apitrace) through
# the simulator. Prints a summary and where the report and the frames are.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
"$root/scripts/build.sh" >/dev/null
out=${1:-$root/out/demo}
trace=$root/traces/recorded/gears.trace
rm -rf "$out"
"$root/build/gfxsim" run "$trace" --out "$out"
echo
echo "report (first lines of $out/report.txt):"
sed -n '1,12p' "$out/report.txt"
echo "..."
echo "frames: $(ls "$out/frames" | wc -l) PNG files in $out/frames/"
