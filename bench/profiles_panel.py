#!/usr/bin/env python3
"""What the profiles panel costs a frame.

One stored run per kind (1D chain of 2000 grains; 2D, W = 8, 1000 rows, 60 snapshots each) is
re-drawn by `grainpulse render --frames` with the default panels and with "profiles" added, in
turn, ROUNDS times (default 5). Prints the render milliseconds per frame `grainpulse render`
reports (draw list + rasterise + read back; the PNG encoding runs on other threads and is left
out), their medians, and the median of the per-round ratios (taken within a round, so a load
that changes between rounds cancels).

    bench/profiles_panel.py [BUILD_DIR] [ROUNDS]
"""
import os, re, statistics, subprocess, sys, tempfile

build = sys.argv[1] if len(sys.argv) > 1 else "build"
rounds = int(sys.argv[2]) if len(sys.argv) > 2 else 5
binary = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", build, "grainpulse")
if not os.access(binary, os.X_OK):
    sys.exit(f"profiles_panel: {binary} not found; build first (scripts/build.sh)")
PROFILES = 'render.panels=["overview","window","closeup","profiles","colour_bar"]'
KINDS = {"1D, 2000 grains": ["column.grains=2000"], "2D, 8 x 1000": ["column.dimension=2", "column.grains=1000"]}


def grainpulse(*args):
    return subprocess.run([binary, *args], check=True, capture_output=True, text=True).stdout


with tempfile.TemporaryDirectory() as tmp:
    for i, sets in enumerate(KINDS.values()):
        extra = [a for s in sets + ["render.snapshots=true", "render.frame_count=60"] for a in ("--set", s)]
        grainpulse("run", "--quiet", "--out", f"{tmp}/{i}", *extra)

    def ms_per_frame(i, *extra):
        out = grainpulse("render", f"{tmp}/{i}/run.h5", "--frames", f"{tmp}/f{i}", *extra)
        return float(re.search(r"render ([0-9.]+) ms/frame", out).group(1))

    print("load before:", os.getloadavg())
    results = {name: [] for name in KINDS}
    for r in range(rounds):
        for i, name in enumerate(KINDS):
            results[name].append((ms_per_frame(i), ms_per_frame(i, "--set", PROFILES)))
        print(f"round {r + 1}: " + "; ".join(f"{n} {a:.1f} -> {b:.1f} ms/frame" for n, v in results.items() for a, b in v[-1:]))
    for name, pairs in results.items():
        ratios = [b / a for a, b in pairs]
        print(f"{name}: median {statistics.median(a for a, _ in pairs):.2f} ms/frame with the default panels, "
              f"{statistics.median(b for _, b in pairs):.2f} with profiles; median ratio {statistics.median(ratios):.3f} "
              f"(rounds: {', '.join(f'{x:.3f}' for x in ratios)})")
    print("load after:", os.getloadavg())
