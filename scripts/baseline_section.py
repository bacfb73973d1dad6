#!/usr/bin/python3
"""Prints one [section] of configs/baseline.toml: every key of that unit at its
default, in `gfxsim config dump` order, typed as the report's config holds it.
Usage: scripts/baseline_section.py SECTION (from the top of the checkout, after
a build). Keeps baseline.toml whole when a unit gains keys."""
import json, subprocess, sys, tempfile, os

section = sys.argv[1]
gfxsim = os.environ.get("GFXSIM", "build/gfxsim")
dump = subprocess.run([gfxsim, "config", "dump"], capture_output=True, text=True, check=True).stdout
order = [l.split()[0].split(".", 1)[1] for l in dump.splitlines() if l.startswith(section + ".")]
with tempfile.TemporaryDirectory() as d:
    trace = os.path.join(d, "t.gtr")
    subprocess.run([gfxsim, "gen", "tiny", "-q", "-o", trace], check=True)
    subprocess.run([gfxsim, "run", trace, "-q", "--no-frames", "--set", "sim.mode=functional", "--out", d + "/o"], check=True)
    values = json.load(open(d + "/o/report.json"))["config"][section]
print(f"[{section}]")
for k in order:
    v = values[k]
    print(f"{k} = {json.dumps(v) if not isinstance(v, bool) else str(v).lower()}")
