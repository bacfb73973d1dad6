#!/usr/bin/env bash
# Makes the reference data of recorded apitrace traces, with apitrace and Mesa's
# llvmpipe under Xvfb (needs `scripts/setup.sh --record`):
#   traces/recorded/NAME/frame_NNNN.png  one PNG per frame (0-based frame index),
#                                        as `apitrace dump-images --calls=frame`
#                                        draws it: glretrace's replay on llvmpipe
#                                        (replayed twice: a frame whose two replays
#                                        differ is marked "stable": false)
#   traces/recorded/NAME.json            per-name call counts from `apitrace dump -v`,
#                                        the frame-end call numbers, the window size
#                                        (the PNGs' size)
#
#   scripts/apitrace_reference.sh [traces/recorded/NAME.trace ...]   (default: all)
set -euo pipefail

here=$(cd "$(dirname "$0")/.." && pwd)
for tool in apitrace xvfb-run; do
  command -v "$tool" >/dev/null || { echo "apitrace_reference: $tool is missing: run scripts/setup.sh --record" >&2; exit 1; }
done
# Pin the reference renderer: llvmpipe and softpipe differ on edge pixels.
export GALLIUM_DRIVER=llvmpipe LIBGL_ALWAYS_SOFTWARE=1

traces=("$@")
if [[ ${#traces[@]} -eq 0 ]]; then traces=("$here"/traces/recorded/*.trace); fi

for trace in "${traces[@]}"; do
  name=$(basename "$trace" .trace)
  dir=$(dirname "$trace")/$name
  tmp=$(mktemp -d)
  rm -rf "$dir"
  mkdir -p "$dir"
  for replay in f g; do
    xvfb-run -a -s '-screen 0 1024x768x24' apitrace dump-images --calls=frame -o "$tmp/$replay" "$trace" >"$tmp/log" 2>&1 ||
      { cat "$tmp/log" >&2; echo "apitrace_reference: dump-images failed on $trace" >&2; exit 1; }
  done
  apitrace dump -v --multiline=false --arg-names=false "$trace" >"$tmp/dump"
  /usr/bin/python3 - "$trace" "$tmp" "$dir" <<'EOF'
import glob, json, os, re, shutil, struct, sys

trace, tmp, out_dir = sys.argv[1:4]
name = os.path.basename(trace)[:-len(".trace")]
counts, total = {}, 0
call_line = re.compile(r"^(\d+) ([A-Za-z_][A-Za-z0-9_:]*)\(")
with open(os.path.join(tmp, "dump"), encoding="utf-8", errors="replace") as f:
    for line in f:
        m = call_line.match(line)
        if m:
            counts[m.group(2)] = counts.get(m.group(2), 0) + 1
            total += 1
frames, size = [], None
for k, png in enumerate(sorted(glob.glob(os.path.join(tmp, "f*.png")))):
    call_no = int(os.path.basename(png)[1:-4])
    with open(png, "rb") as f:
        head = f.read(24)
    w, h = struct.unpack(">II", head[16:24])
    if size is None:
        size = [w, h]
    elif size != [w, h]:
        sys.exit(f"apitrace_reference: {trace}: frames of different sizes")
    rel = f"{name}/frame_{k:04d}.png"
    shutil.copyfile(png, os.path.join(out_dir, f"frame_{k:04d}.png"))
    with open(png, "rb") as a, open(os.path.join(tmp, "g" + os.path.basename(png)[1:]), "rb") as b:
        stable = a.read() == b.read()
    entry = {"frame": k, "call": call_no, "png": rel, "stable": stable}
    if k == 0:
        # glretrace makes each drawable 32x32 and resizes it at the first
        # glViewport; the first frame is drawn before the resize takes effect.
        entry["note"] = ("glretrace artifact: only the bottom-left 32x32 pixels are drawn, "
                         "the rest is undefined")
    frames.append(entry)
meta = {
    "trace": os.path.basename(trace),
    "made_by": "scripts/apitrace_reference.sh (apitrace dump -v; apitrace dump-images --calls=frame, llvmpipe)",
    "apitrace_calls": total,
    "calls": dict(sorted(counts.items())),
    "frames": len(frames),
    "window": size,
    "reference_frames": frames,
}
with open(os.path.join(os.path.dirname(trace), name + ".json"), "w") as f:
    json.dump(meta, f, indent=1)
    f.write("\n")
print(f"{name}: {total} calls, {len(frames)} frames of {size[0]}x{size[1]}" if size else f"{name}: {total} calls, no frames")
EOF
  rm -rf "$tmp"
done
