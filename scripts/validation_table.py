#!/usr/bin/python3
"""Validation of the timed model against its configured peaks (issue 4).

Each scene is built to hit one limit; the script runs it through `gfxsim run`
(timed, default configuration unless said) and prints the measured rate next
to the peak the configuration implies, with the ratio. A rate more than 5%
below its peak is flagged, and the table says why.

  triangle rate   a strip of 100k tiny triangles from a client array: one new
                  vertex per triangle, so the vertex unit's cycles_per_vertex
                  bounds it (setup, clip and raster cost less per triangle)
  fill rate       1000 overlapping 56x56 flat rectangles, no depth, no blend:
                  they stay in the colour tile cache, so the fragment unit's
                  fragments_per_cycle bounds it
  depth bandwidth 16 full-screen quads, depth test GL_NEVER (early-z: every
                  4x4 block's depth tile is read, nothing is written); with
                  the default 8x8 tiles, and with 256x1 tiles (contiguous
                  bytes) to separate the surface layout's row misses
  scan-out        clears only, 1920x1080 at 60 Hz: the video controller's
                  reads against pixel clock x 4 bytes over the active area

Rates are measured over frame 1 (frame 0 includes the CPU's first copy of
the vertex data and the pipeline filling), from its render_cycles.

Usage: scripts/validation_table.py [--build DIR] [--fidelity approx|detailed]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

HEADER = "gfxtrace 1\n"


def ortho(w, h):
    return (f"window {w} {h}\nglViewport 0 0 {w} {h}\nglMatrixMode GL_PROJECTION\nglLoadIdentity\n"
            f"glOrtho 0 {w} 0 {h} -1 1\nglMatrixMode GL_MODELVIEW\nglLoadIdentity\n")


def strip_trace(vertices):
    # Rows of a zig-zag strip: triangles of 0.15 px^2, most covering no
    # sample; a row wraps after 1000 vertices.
    coords = []
    for i in range(vertices):
        col, row = (i // 2) % 1000, i // 2000
        coords += [f"{1 + col * 0.6:.2f}", f"{2 + row * 4 + (i % 2) * 0.5:.2f}", "0"]
    t = HEADER + ortho(640, 480) + "glDisable GL_DEPTH_TEST\n"
    t += f"data 1 f32 {len(coords)}\n"
    for k in range(0, len(coords), 30):
        t += "  " + " ".join(coords[k:k + 30]) + "\n"
    t += "glEnableClientState GL_VERTEX_ARRAY\nglVertexPointer 3 GL_FLOAT 0 @1\n"
    for _ in range(2):  # no clear: its bytes would compete with the vertex fetch
        t += f"glDrawArrays GL_TRIANGLE_STRIP 0 {vertices}\npresent\n"
    return t


def fill_trace(rects):
    t = HEADER + ortho(640, 480) + "glDisable GL_DEPTH_TEST\nglDisable GL_BLEND\n"
    for f in range(2):  # no clear: its bytes would be counted against the fill rate
        for r in range(rects):
            # 7 x 7 tiles of 8 x 8, aligned: inside the 64-tile colour cache.
            t += f"glColor3ub {r % 256} {f * 100} 50\nglRectf 96 96 152 152\n"
        t += "present\n"
    return t


def depth_trace(quads):
    t = HEADER + ortho(640, 480) + "glEnable GL_DEPTH_TEST\nglDepthFunc GL_NEVER\n"
    for _ in range(2):
        t += "glClear GL_DEPTH_BUFFER_BIT\n"  # depth traffic only
        for q in range(quads):
            t += f"glColor3ub 200 {q * 10} 0\nglRectf 0 0 640 480\n"
        t += "present\n"
    return t


def scanout_trace(frames):
    t = HEADER + ortho(1920, 1080)
    for f in range(frames):
        t += f"glClearColor 0 0 {f / frames:.3f} 1\nglClear GL_COLOR_BUFFER_BIT\npresent\n"
    return t


def run(gfxsim, tmp, name, text, sets):
    path = os.path.join(tmp, name + ".gtr")
    with open(path, "w") as f:
        f.write(text)
    out = os.path.join(tmp, name)
    cmd = [gfxsim, "run", path, "-q", "--no-frames", "--out", out]
    for s in sets:
        cmd += ["--set", s]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"validation_table: {' '.join(cmd)}: exit {p.returncode}\n{p.stderr}")
    with open(os.path.join(out, "report.json")) as f:
        return json.load(f)


def frame_seconds(j, i):
    return j["frames"][i]["render_cycles"] / (j["gpu_clock_mhz"] * 1e6)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default="build")
    ap.add_argument("--fidelity", default="approx", choices=["approx", "detailed"])
    a = ap.parse_args()
    gfxsim = os.path.join(a.build, "gfxsim")
    tmp = tempfile.mkdtemp(prefix="gfxsim-validation-")
    fid = f"sim.fidelity={a.fidelity}"
    rows = []

    strip = strip_trace(100002)
    for label, sets in (("", []), (", 256-vertex fetch batches", ["vertex.batch_vertices=256"])):
        j = run(gfxsim, tmp, "triangles", strip, [fid] + sets)
        c = j["config"]
        hz = c["sim"]["gpu_clock_mhz"] * 1e6
        tris = j["frames"][1]["stats"]["setup.triangles_in"]
        per_tri = max(c["vertex"]["cycles_per_vertex"], c["setup"]["cycles_per_triangle"],
                      c["clip"]["cycles_per_primitive"])
        f1 = j["frames"][1]
        rows.append((f"triangle rate{label}", "Mtriangles/s", tris / frame_seconds(j, 1) / 1e6, hz / per_tri / 1e6,
                     f"gpu_clock / max(vertex.cycles_per_vertex, setup, clip) = {hz / 1e6:.0f} MHz / {per_tri:g}",
                     f1["bottleneck"],
                     f"vertex busy {100 * f1['busy_cycles']['vertex'] / f1['render_cycles']:.1f}%, waiting for its "
                     f"fetch {100 * f1['stall_cycles']['vertex'] / f1['render_cycles']:.1f}% of the frame"))

    j = run(gfxsim, tmp, "fill", fill_trace(1000), [fid])
    frags = j["frames"][1]["stats"]["raster.fragments"]
    peak = j["config"]["fragment"]["fragments_per_cycle"] * hz
    rows.append(("fill rate", "Gfragments/s", frags / frame_seconds(j, 1) / 1e9, peak / 1e9,
                 f"fragment.fragments_per_cycle x gpu_clock = {j['config']['fragment']['fragments_per_cycle']:g} x "
                 f"{hz / 1e6:.0f} MHz", j["frames"][1]["bottleneck"], ""))

    for label, sets in (("8x8 tiles", []), ("256x1 tiles", ["depth.tile_w=256", "depth.tile_h=1"])):
        j = run(gfxsim, tmp, "depth", depth_trace(16), [fid] + sets)
        m, b = j["config"]["memory"], j["config"]["bus"]
        mem_peak = m["bytes_per_cycle"] * m["clock_mhz"] * 1e6
        bus_peak = b["width_bytes"] * b["clock_mhz"] * 1e6
        # Frame 1's depth bytes: half the total (two equal frames).
        depth_bytes = j["bus"]["masters"]["depth"]["bytes"] / 2
        misses = j["memory"]["row_misses"] / max(1, j["memory"]["row_hits"] + j["memory"]["row_misses"])
        # Memory time of the run spent opening rows, and the bus idle share.
        miss_s = j["memory"]["row_misses"] * m["row_miss_cycles"] / (m["clock_mhz"] * 1e6)
        run_s = j["total"]["simulated_us"] * 1e-6
        busy_s = frame_seconds(j, 1) * 2
        bus_busy = j["bus"]["busy_cycles"] / (b["clock_mhz"] * 1e6)
        rows.append((f"depth bandwidth, {label}", "GB/s", depth_bytes / frame_seconds(j, 1) / 1e9,
                     min(mem_peak, bus_peak) / 1e9,
                     f"min(memory {m['bytes_per_cycle']} B x {m['clock_mhz']:g} MHz, bus {b['width_bytes']} B x "
                     f"{b['clock_mhz']:g} MHz)", j["frames"][1]["bottleneck"],
                     f"row misses on {100 * misses:.0f}% of bursts cost {100 * miss_s / busy_s:.0f}% of the frames' time; "
                     f"the bus is idle {100 * max(0.0, 1 - bus_busy / busy_s):.0f}% of it (read latency between windows)"))

    j = run(gfxsim, tmp, "scanout", scanout_trace(6), [fid])
    v = j["video"]
    demand = v["pixel_clock_mhz"] * 1e6 * 4 * (v["width"] * v["height"]) / (v["htotal"] * v["vtotal"])
    seconds = v["refreshes"] / v["refresh_hz"]
    rows.append(("scan-out", "GB/s", v["bytes"] / seconds / 1e9, demand / 1e9,
                 f"pixel clock {v['pixel_clock_mhz']:.2f} MHz x 4 B x active/total area; {v['underruns']} underruns",
                 "video", ""))

    print(f"Timed model ({a.fidelity}) against its configured peaks; default configuration\n")
    print("| limit | measured | peak | measured / peak | peak from | frame-1 bottleneck | where the rest goes |")
    print("|---|---|---|---|---|---|---|")
    for name, unit, got, peak, how, neck, why in rows:
        flag = "" if got >= 0.95 * peak else " **below 95%**"
        print(f"| {name} | {got:.3f} {unit} | {peak:.3f} {unit} | {got / peak:.3f}{flag} | {how} | {neck} | {why} |")


if __name__ == "__main__":
    main()
