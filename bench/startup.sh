#!/bin/sh
# Start-up of the lean `grainpulse` front against grainpulse-pictures (src/cli/front.cpp):
# ROUNDS rounds (default 11), each timing, for both programs in turn, `keys` and the small
# 1D column (10 000 grains, 20 000 steps at dt = 1e-3, no pictures), and printing the
# medians of: keys' wall, the run's process wall, its summary.json `wall_s` (the program's
# own clock, from the start of `run` to its summary) and their ratio, and the ratios of the
# full program to the front. Ratios are taken within a round, so a load that changes between
# rounds cancels; the load average is printed before and after. Outputs go to a fresh folder
# under TMPDIR (summary.json is fsync'ed there, outside `wall_s`).
#
#   bench/startup.sh [BUILD_DIR] [ROUNDS]
set -eu
cd "$(dirname "$0")/.."
BUILD=${1:-build}
ROUNDS=${2:-11}
for b in grainpulse grainpulse-pictures; do
  [ -x "$BUILD/$b" ] || { echo "startup: $BUILD/$b not found; build first (scripts/build.sh)" >&2; exit 2; }
done
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT

/usr/bin/python3 - "$BUILD" "$ROUNDS" "$OUT" <<'PY'
import json, os, shutil, statistics, subprocess, sys, time

build, rounds, out = sys.argv[1], int(sys.argv[2]), sys.argv[3]
programs = {"front": os.path.join(build, "grainpulse"), "full": os.path.join(build, "grainpulse-pictures")}
run_args = ["run", "--set", "integrator.dt=1e-3", "--set", "run.max_time=20", "--quiet"]

def wall(argv):
    t0 = time.perf_counter()
    subprocess.run(argv, check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - t0

def column(program):
    d = os.path.join(out, "run")
    shutil.rmtree(d, ignore_errors=True)
    w = wall([program] + run_args + ["--out", d])
    with open(os.path.join(d, "summary.json")) as f:
        s = json.load(f)
    assert s["steps"] == 20000 and s["grains"] == 10000, (s["steps"], s["grains"])
    return w, s["wall_s"]

print("load before:", os.getloadavg())
for p in programs.values():  # page cache warm for both
    wall([p, "keys"])
rows = []
for r in range(rounds):
    row = {}
    for name, p in programs.items():
        row[name + " keys"] = wall([p, "keys"])
        row[name + " run"], row[name + " wall_s"] = column(p)
    rows.append(row)
    print(f"round {r + 1}: " + ", ".join(f"{k} {v * 1e3:.1f} ms" for k, v in row.items()))
med = statistics.median
print(f"medians of {rounds} rounds:")
for name in programs:
    ratio = [x[name + " run"] / x[name + " wall_s"] for x in rows]
    print(f"  {name:5} ({programs[name]}): keys {med(x[name + ' keys'] for x in rows) * 1e3:.1f} ms; "
          f"1D run process {med(x[name + ' run'] for x in rows) * 1e3:.1f} ms, wall_s {med(x[name + ' wall_s'] for x in rows) * 1e3:.1f} ms, "
          f"process / wall_s {med(ratio):.2f} (rounds: {', '.join(f'{v:.2f}' for v in ratio)})")
print(f"  full / front: keys {med(x['full keys'] / x['front keys'] for x in rows):.1f}×, "
      f"1D run process {med(x['full run'] / x['front run'] for x in rows):.2f}×")
print("load after:", os.getloadavg())
PY
