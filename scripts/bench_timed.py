#!/usr/bin/python3
"""Speed of the timed SystemC model (issue 4), one process per run.

Per scene: CPU time of `gfxsim run` in functional mode, timed at approx and
at detailed fidelity (median of R runs each, --no-frames so that PNG
encoding is not timed), the ratios, the render cycles of both fidelities and
their difference, simulated cycles per second and fragments per second of
wall time, and the peak RSS of each run. Then the peak RSS of the same scene
at growing frame counts, which must stay flat.

CPU time (user + system of the child, from wait4) is quoted because the
machine is shared; wall time is beside it. Prints markdown tables.

Usage: scripts/bench_timed.py [--replays R] [--build DIR] [--quick]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

BUNNY = "/usr/share/glmark2/models/bunny.obj"


def run(cmd):
    """Runs cmd; returns (cpu_s, wall_s, maxrss_mib)."""
    t0 = time.monotonic()
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, ru = os.wait4(p.pid, 0)
    wall = time.monotonic() - t0
    err = p.stderr.read().decode(errors="replace")
    p.stderr.close()
    code = os.waitstatus_to_exitcode(status)
    if code != 0:
        sys.exit(f"bench_timed: {' '.join(cmd)} exited {code}:\n{err}")
    return ru.ru_utime + ru.ru_stime, wall, ru.ru_maxrss / 1024.0


def median_run(cmd, replays):
    runs = [run(cmd) for _ in range(replays)]
    return (statistics.median(r[0] for r in runs), statistics.median(r[1] for r in runs), max(r[2] for r in runs))


def report(out_dir):
    with open(os.path.join(out_dir, "report.json")) as f:
        return json.load(f)


def total(j, key):
    return j["total"][key]["value"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--replays", type=int, default=3)
    ap.add_argument("--build", default="build")
    ap.add_argument("--quick", action="store_true", help="smaller scenes (a smoke run)")
    a = ap.parse_args()
    gfxsim = os.path.join(a.build, "gfxsim")
    tmp = tempfile.mkdtemp(prefix="gfxsim-bench-timed-")
    size, frames = ("320x240", 2) if a.quick else ("640x480", 4)

    scenes = []  # (name, trace path)

    def gen(name, scene, *extra):
        path = os.path.join(tmp, name + ".gtrb")
        subprocess.run([gfxsim, "gen", scene, "-q", "-o", path, "--size", size, "--frames", str(frames), *extra],
                       check=True)
        scenes.append((name, path))

    if os.path.exists(BUNNY):
        gen("bunny", "mesh", BUNNY)
    gen("sphere", "sphere", "--count", "20000" if a.quick else "100000")
    gen("fill", "fill")
    gen("random", "random")
    scenes.append(("gears", "traces/recorded/gears.trace"))

    print(f"CPU ms per run, median of {a.replays}; one process per run; --no-frames\n")
    print("| scene | triangles | fragments | functional ms | approx ms | detailed ms | approx / functional "
          "| detailed / approx | render cycles approx | detailed | approx vs detailed | Mcycles/s (approx) "
          "| Mfragments/s wall (approx) | RSS MiB func / approx / detailed |")
    print("|" + "---|" * 14)
    for name, path in scenes:
        res = {}
        for mode in ("functional", "approx", "detailed"):
            out = os.path.join(tmp, f"{name}_{mode}")
            sets = ["--set", "sim.mode=functional"] if mode == "functional" else ["--set", f"sim.fidelity={mode}"]
            res[mode] = median_run([gfxsim, "run", path, "-q", "--no-frames", "--out", out, *sets], a.replays)
            res[mode + "_report"] = report(out)
        ja, jd = res["approx_report"], res["detailed_report"]
        ra = sum(f["render_cycles"] for f in ja["frames"])
        rd = sum(f["render_cycles"] for f in jd["frames"])
        frags = total(ja, "raster.fragments")
        tris = total(ja, "setup.triangles_in")
        cpu = {m: res[m][0] for m in ("functional", "approx", "detailed")}
        print(f"| {name} | {tris} | {frags} | {cpu['functional'] * 1e3:.1f} | {cpu['approx'] * 1e3:.1f} "
              f"| {cpu['detailed'] * 1e3:.1f} | {cpu['approx'] / cpu['functional']:.2f} "
              f"| {cpu['detailed'] / cpu['approx']:.2f} | {ra:.0f} | {rd:.0f} | {100 * (ra - rd) / rd:+.2f}% "
              f"| {ja['total']['cycles'] / res['approx'][1] / 1e6:.1f} | {frags / res['approx'][1] / 1e6:.2f} "
              f"| {res['functional'][2]:.1f} / {res['approx'][2]:.1f} / {res['detailed'][2]:.1f} |")
        sys.stdout.flush()

    print("\nPeak RSS against frame count (fill, approx, one run each)\n")
    print("| frames | RSS MiB | CPU ms |")
    print("|---|---|---|")
    for n in (2, 8, 32) if not a.quick else (2, 8):
        path = os.path.join(tmp, f"fill_{n}.gtrb")
        subprocess.run([gfxsim, "gen", "fill", "-q", "-o", path, "--size", size, "--frames", str(n)], check=True)
        cpu, _, rss = run([gfxsim, "run", path, "-q", "--out", os.path.join(tmp, f"fill_{n}")])
        print(f"| {n} | {rss:.1f} | {cpu * 1e3:.0f} |")


if __name__ == "__main__":
    main()
