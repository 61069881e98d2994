#!/usr/bin/env bash
# 3D scaling rows and thread speedup (issue 14 item 7), measured with the grainpulse program:
#   A. cost per step with every grain integrated (run.active_region=false, energy only at the
#      ends), a fixed stretch of simulated time T: 8×8×1000 (layer kernel) and 16×16×1000 (the
#      contact list: the layer kernel holds W = 8), R runs each, alternating, medians;
#   B. run.threads=2 against 1 on 8×8×1000, the same way, alternating pairs: medians, the ratio
#      of the medians and the median of the per-pair ratios;
#   C. 8×8×10000 with the default settings (active region on) from the kick until the front
#      passes depth D (run.until_depth), once: wall time of the run and of the stepping.
# fcc, n = 5/2, a = 1e4, g = 0.01, v = 0.01, dt = 1e-3. Prints the load before and after.
#
#   bench/scaling-3d.sh [--reps R] [--time T] [--depth D] [--out DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
REPS=3 T=0.2 DEPTH=1000 OUT=out/scaling-3d
while [[ $# -gt 0 ]]; do
  case "$1" in
    --reps) REPS=$2; shift 2 ;;
    --time) T=$2; shift 2 ;;
    --depth) DEPTH=$2; shift 2 ;;
    --out) OUT=$2; shift 2 ;;
    *) echo "usage: $0 [--reps R] [--time T] [--depth D] [--out DIR]" >&2; exit 2 ;;
  esac
done
GP=${GRAINPULSE:-$PWD/build/grainpulse}
[[ -x $GP ]] || { echo "scaling-3d: $GP not built" >&2; exit 2; }
mkdir -p "$OUT"
RES=$OUT/results.tsv
: >"$RES"
echo "load before: $(uptime)"

# one LABEL REP W B H KEY=VALUE... → appends "LABEL rep steps wall_s wall_step_s grain_steps/s"
one() {
  local label=$1 rep=$2 w=$3 b=$4 h=$5; shift 5
  local sets=() d=$OUT/$label-$rep
  for k in column.dimension=3 column.width=$w column.breadth=$b column.grains=$h 'column.stacking="fcc"' physics.n=2.5 \
           physics.a=1e4 physics.g=0.01 impulse.velocity=0.01 integrator.method=verlet render.snapshots=false "$@"; do
    sets+=(--set "$k")
  done
  "$GP" run "${sets[@]}" --out "$d" --quiet >"$d.log" 2>&1 || { cat "$d.log" >&2; exit 3; }
  /usr/bin/python3 - "$d/summary.json" "$label" "$rep" >>"$RES" <<'EOF'
import json, sys
j = json.load(open(sys.argv[1]))
assert j["status"] == "completed", (sys.argv[1], j["status"])
print(sys.argv[2], sys.argv[3], j["steps"], j["wall_s"], j["wall_step_s"], j["grain_steps_per_s"])
EOF
}
FULL=(integrator.dt=1e-3 run.active_region=false run.energy_every=1e6 run.max_time=$T run.until_depth=990)
for ((r = 1; r <= REPS; ++r)); do
  one A-8x8x1000 "$r" 8 8 1000 "${FULL[@]}" run.threads=1
  one A-16x16x1000 "$r" 16 16 1000 "${FULL[@]}" run.threads=1
  one B-threads2 "$r" 8 8 1000 "${FULL[@]}" run.threads=2
done
one C-8x8x10000 1 8 8 10000 run.threads=1 run.until_depth=$DEPTH
echo "load after: $(uptime)"

/usr/bin/python3 - "$RES" "$T" "$DEPTH" <<'EOF'
import statistics, sys
rows = [l.split() for l in open(sys.argv[1])]
by = {}
kernel = {"A-8x8x1000": "close-packed layers", "A-16x16x1000": "contact list (W ≠ 8)", "B-threads2": "close-packed layers"}
for label, rep, steps, wall, step_s, rate in rows:
    by.setdefault(label, []).append((int(rep), kernel.get(label, ""), int(steps), float(wall), float(step_s), float(rate)))
print(f"\n| column | kernel | steps | stepping s (median) | grain-steps/s (median) |")
print("|---|---|---|---|---|")
for label in ("A-8x8x1000", "A-16x16x1000", "B-threads2"):
    R = by[label]
    print(f"| {label[2:]}{' (2 threads)' if label[0] == 'B' else ''} | {R[0][1]} | {R[0][2]} | "
          f"{statistics.median(r[4] for r in R):.3f} | {statistics.median(r[5] for r in R):.3e} |")
one = {r[0]: r[5] for r in by["A-8x8x1000"]}
two = {r[0]: r[5] for r in by["B-threads2"]}
print(f"\n8x8x1000, run.threads 2 vs 1: ratio of medians {statistics.median(two.values()) / statistics.median(one.values()):.2f}, "
      f"median of per-pair ratios {statistics.median(two[p] / one[p] for p in one):.2f}")
c = by["C-8x8x10000"][0]
print(f"8x8x10000, front to depth {sys.argv[3]} (active region): {c[2]} steps, run {c[3]:.1f} s wall, stepping {c[4]:.1f} s, "
      f"{c[5]:.3e} grain-steps/s integrated")
EOF
