#!/usr/bin/python3
"""Antialiasing benchmark tables and plots (issue 6), from bench_aa.sh's CSV.

  plot_aa.py CSV [DIR]           error-against-cost plots, DIR/aa_SCENE.png
                                 (default DIR: docs)
  plot_aa.py --table CSV         the CSV as an aligned text table
  plot_aa.py --radial-regions SCENE_DIR [MODE...]
                                 RMSE against analytic by region of the
                                 radial scene (centre, spokes near the axes,
                                 diagonal spokes), from bench_aa.sh's frames
                                 (SCENE_DIR: OUT/radial)
  plot_aa.py --timed-figures REPORT_JSON
                                 "render cycles,bus bytes,colour+depth bytes"
                                 of one timed run (what bench_aa.sh records)

Run with /usr/bin/python3 (matplotlib from Debian: python3-matplotlib).
Render cycles are the sum of the frames' render_cycles (first command to
last pixel written), so that waiting for vertical blanking is not counted.
"""
import csv
import json
import math
import os
import sys


def timed_figures(path):
    r = json.load(open(path))
    cycles = sum(f["render_cycles"] for f in r["frames"])
    masters = r["bus"]["masters"]
    aa = sum(masters.get(m, {}).get("bytes", 0) for m in ("color", "depth"))
    print(f"{cycles:.0f},{r['bus']['bytes']},{aa}")


COLUMNS = [
    ("scene", "scene"), ("mode", "mode"), ("wall_ms_median", "wall ms"), ("wall_ms_timed", "timed ms"),
    ("gpu_cycles", "render cycles"), ("bus_bytes", "bus bytes"), ("aa_bus_bytes", "colour+depth B"),
    ("rmse", "RMSE"), ("psnr_db", "PSNR dB"),
]


def table(path):
    rows = list(csv.DictReader(open(path)))
    cells = [[h for _, h in COLUMNS]] + [[r[k] if r[k] else "-" for k, _ in COLUMNS] for r in rows]
    widths = [max(len(c[i]) for c in cells) for i in range(len(COLUMNS))]
    for n, c in enumerate(cells):
        print("  ".join(v.ljust(widths[i]) if i < 2 else v.rjust(widths[i]) for i, v in enumerate(c)))
        if n == 0:
            print("  ".join("-" * w for w in widths))


def family(mode):
    for f in ("ssaa", "msaa", "line", "analytic", "none"):
        if mode.startswith(f):
            return f
    return "other"


STYLE = {"none": ("k", "x"), "ssaa": ("tab:blue", "o"), "msaa": ("tab:green", "s"), "line": ("tab:red", "*"),
         "other": ("tab:gray", ".")}


def plots(path, out_dir):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = [r for r in csv.DictReader(open(path)) if r["mode"] != "analytic"]
    os.makedirs(out_dir, exist_ok=True)
    for scene in dict.fromkeys(r["scene"] for r in rows):
        sr = [r for r in rows if r["scene"] == scene]
        fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
        for ax, key, label in ((axes[0], "gpu_cycles", "simulated render cycles (timed mode)"),
                               (axes[1], "wall_ms_median", "wall time of a functional run (ms)")):
            for r in sr:
                if not r[key] or not r["rmse"]:
                    continue
                color, marker = STYLE.get(family(r["mode"]), STYLE["other"])
                x, y = float(r[key]), max(float(r["rmse"]), 1e-3)
                ax.scatter([x], [y], c=color, marker=marker, s=60 if marker == "*" else 30)
                ax.annotate(r["mode"], (x, y), fontsize=7, xytext=(3, 3), textcoords="offset points")
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_xlabel(label)
            ax.set_ylabel("RMSE against analytic (0..255)")
            ax.grid(True, which="both", alpha=0.3)
        fig.suptitle(f"antialiasing on '{scene}': error against cost")
        fig.tight_layout()
        target = os.path.join(out_dir, f"aa_{scene}.png")
        fig.savefig(target, dpi=90)
        plt.close(fig)
        print(target)


def radial_regions(scene_dir, modes):
    import numpy as np
    from PIL import Image

    def load(m):
        path = os.path.join(scene_dir, m, "frames", "frame_0000.png")
        return np.asarray(Image.open(path).convert("RGB"), dtype=np.float64)

    ref = load("analytic")
    h, w, _ = ref.shape
    y, x = np.mgrid[0:h, 0:w]
    dx, dy = x + 0.5 - w / 2, y + 0.5 - h / 2
    r, a = np.hypot(dx, dy), np.degrees(np.arctan2(dy, dx)) % 90
    regions = [("centre r<40px", r < 40), ("spokes within 15 deg of an axis", (r >= 40) & ((a < 15) | (a > 75))),
               ("spokes 30-60 deg (diagonal)", (r >= 40) & (a > 30) & (a < 60)), ("whole frame", r >= 0)]
    print("mode".ljust(12) + "".join(name.rjust(34) for name, _ in regions))
    for m in modes:
        e = ((load(m) - ref) ** 2).mean(axis=2)
        print(m.ljust(12) + "".join(f"{math.sqrt(e[sel].mean()):34.2f}" for _, sel in regions))


def main(argv):
    if len(argv) >= 3 and argv[1] == "--radial-regions":
        return radial_regions(argv[2], argv[3:] or ["ssaa16", "msaa16", "line"])
    if len(argv) == 3 and argv[1] == "--timed-figures":
        return timed_figures(argv[2])
    if len(argv) == 3 and argv[1] == "--table":
        return table(argv[2])
    if len(argv) in (2, 3) and not argv[1].startswith("-"):
        return plots(argv[1], argv[2] if len(argv) == 3 else "docs")
    sys.stderr.write(__doc__)
    sys.exit(2)


if __name__ == "__main__":
    main(sys.argv)
