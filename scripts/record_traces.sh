#!/usr/bin/env bash
# Records the real OpenGL traces in traces/recorded/ with apitrace under Xvfb
# and Mesa's llvmpipe, trims each to a few frames, and makes their reference
# frames and call counts (scripts/apitrace_reference.sh). Needs
# `scripts/setup.sh --record`. Re-runnable; but recordings differ run to run
# (pointers, and the clock-driven angles of glxgears), so the committed files
# are the ones the tests use: re-record only on purpose.
#
#   scripts/record_traces.sh [gears|demo|bunny|piglit_tri ...]   (default: all)
set -euo pipefail

here=$(cd "$(dirname "$0")/.." && pwd)
out=$here/traces/recorded
piglit_tri=/usr/lib/x86_64-linux-gnu/piglit/bin/triangle-rasterization
for tool in apitrace xvfb-run glxgears glxdemo cc "$piglit_tri"; do
  command -v "$tool" >/dev/null || { echo "record_traces: $tool is missing: run scripts/setup.sh --record" >&2; exit 1; }
done
export GALLIUM_DRIVER=llvmpipe LIBGL_ALWAYS_SOFTWARE=1

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$out"
xvfb=(xvfb-run -a -s '-screen 0 640x480x24')

# Programs that draw only when exposed get Expose events from this helper:
# every viewable top-level window is cleared with exposures, COUNT times,
# PAUSE_MS apart.
cat >"$work/expose.c" <<'EOF'
#include <X11/Xlib.h>
#include <stdlib.h>
#include <unistd.h>
int main(int argc, char **argv) {
  const int count = argc > 1 ? atoi(argv[1]) : 1, pause_ms = argc > 2 ? atoi(argv[2]) : 300;
  Display *d = XOpenDisplay(NULL);
  if (!d) return 1;
  for (int i = 0; i < count; ++i) {
    usleep((useconds_t)pause_ms * 1000);
    Window root = DefaultRootWindow(d), r, p, *kids = NULL;
    unsigned n = 0;
    if (XQueryTree(d, root, &r, &p, &kids, &n)) {
      for (unsigned k = 0; k < n; ++k) {
        XWindowAttributes a;
        if (XGetWindowAttributes(d, kids[k], &a) && a.map_state == IsViewable)
          XClearArea(d, kids[k], 0, 0, 0, 0, True);
      }
      if (kids) XFree(kids);
    }
    XFlush(d);
  }
  XCloseDisplay(d);
  return 0;
}
EOF
cc -O2 -o "$work/expose" "$work/expose.c" -lX11
cc -O2 -o "$work/record_bunny" "$here/scripts/record_bunny.c" -lglut -lGL -lm

# trim NAME FRAMES: keeps frames FRAMES (apitrace call-set syntax) of $work/NAME.trace
trim() {
  apitrace trim --frames="$2" -o "$out/$1.trace" "$work/$1.trace" >/dev/null
}

record_gears() {
  # glxgears runs until killed: timeout inside apitrace, so that the tracer
  # catches SIGINT and flushes the file.
  "${xvfb[@]}" apitrace trace -o "$work/gears.trace" timeout -s INT 2 glxgears >"$work/gears.log" 2>&1 || true
  trim gears 0-4
}

record_demo() {
  # glxdemo draws one frame per Expose and waits for a key.
  "${xvfb[@]}" sh -c "apitrace trace -o '$work/demo.trace' timeout -s INT 3 glxdemo & sleep 1.5; '$work/expose' 2 300; wait" \
    >"$work/demo.log" 2>&1 || true
  trim demo 0-2
}

record_bunny() {
  # Our own program: a simplified bunny (vertex clustering on a 48^3 grid,
  # 7,850 triangles), 4 frames, then exits.
  "${xvfb[@]}" apitrace trace -o "$work/bunny.trace" "$work/record_bunny" -frames 4 -grid 48 -size 320x240 \
    >"$work/bunny.log" 2>&1
  cp "$work/bunny.trace" "$out/bunny.trace"
}

record_piglit_tri() {
  # piglit's interactive mode draws one random triangle per Expose (the
  # software rasteriser's triangle with glDrawPixels, OpenGL's added on top)
  # and swaps; -auto would run all tests but never swap. -seed fixes them
  # (seed 4 gives triangles of 0 to 11,500 pixels in the first 8 frames).
  PIGLIT_PLATFORM=glx "${xvfb[@]}" sh -c "apitrace trace -o '$work/piglit_tri.trace' timeout -s INT 4 \
      '$piglit_tri' -seed 4 -count 1 & sleep 1.5; '$work/expose' 7 250; wait" >"$work/piglit_tri.log" 2>&1 || true
  trim piglit_tri 0-7
}

names=("$@")
if [[ ${#names[@]} -eq 0 ]]; then names=(gears demo bunny piglit_tri); fi
for name in "${names[@]}"; do
  case "$name" in
    gears|demo|bunny|piglit_tri) "record_$name" ;;
    *) echo "record_traces: unknown recording $name (gears, demo, bunny, piglit_tri)" >&2; exit 2 ;;
  esac
  [[ -s "$out/$name.trace" ]] || { echo "record_traces: recording $name failed; log:" >&2; cat "$work/$name.log" >&2; exit 1; }
  "$here/scripts/apitrace_reference.sh" "$out/$name.trace"
done
du -ch "$out"/*.trace | tail -1
