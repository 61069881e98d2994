#!/usr/bin/env bash
# Thread speedup on the 2D column of issue 7: W = 8, H = 10 000 rows, every grain integrated
# (run.active_region=false; energy sampled only at the ends, so the step is what is timed), n = 5/2, a = 1e4, dt = 1e-3, a fixed stretch of simulated time.
# Runs run.threads=1 and run.threads=2 alternately (1 2 1 2 …, P pairs, one invocation) and prints
# the grain-steps/s of each run (over the stepping loop, wall clock), the medians, the ratio of the
# medians and the median of the per-pair ratios, with the machine's load before and after.
#
#   bench/threads.sh [--pairs P] [--time T] [--out DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
PAIRS=5 T=4 OUT=out/threads
while [[ $# -gt 0 ]]; do
  case "$1" in
    --pairs) PAIRS=$2; shift 2 ;;
    --time) T=$2; shift 2 ;;
    --out) OUT=$2; shift 2 ;;
    *) echo "usage: $0 [--pairs P] [--time T] [--out DIR]" >&2; exit 2 ;;
  esac
done
GP=${GRAINPULSE:-$PWD/build/grainpulse}
[[ -x $GP ]] || { echo "threads: $GP not built" >&2; exit 2; }
mkdir -p "$OUT"
KEYS=(column.dimension=2 column.width=8 column.grains=10000 physics.n=2.5 physics.a=1e4 physics.g=0.01
      integrator.method=verlet integrator.dt=1e-3 run.active_region=false run.energy_every=1e6 run.until_depth=9990 run.max_time=$T)
SETS=(); for k in "${KEYS[@]}"; do SETS+=(--set "$k"); done
echo "2D column W = 8, H = 10000, active region off, t = 0 … $T (dt = 1e-3), $PAIRS pairs"
echo "load before: $(uptime)"
: >"$OUT/rates.txt"
for ((p = 1; p <= PAIRS; ++p)); do
  for th in 1 2; do
    d=$OUT/t$th-$p
    "$GP" run "${SETS[@]}" --set run.threads=$th --out "$d" --quiet >"$d.log" 2>&1 || { cat "$d.log" >&2; exit 3; }
    /usr/bin/python3 - "$d/summary.json" "$th" "$p" >>"$OUT/rates.txt" <<'EOF'
import json, sys
j = json.load(open(sys.argv[1]))
assert j["status"] == "completed", j["status"]
print(sys.argv[2], sys.argv[3], j["grain_steps_per_s"], j["steps"], j["wall_step_s"])
EOF
  done
  tail -2 "$OUT/rates.txt" | awk -v p="$p" '{r[$1]=$3; s[$1]=$5} END {printf "  pair %d: 1 thread %.3e (%.2f s)   2 threads %.3e (%.2f s)   ratio %.3f\n", p, r[1], s[1], r[2], s[2], r[2]/r[1]}'
done
echo "load after: $(uptime)"
/usr/bin/python3 - "$OUT/rates.txt" <<'EOF'
import statistics, sys
rows = [l.split() for l in open(sys.argv[1])]
r = {1: {}, 2: {}}
for th, p, rate, steps, wall in rows:
    r[int(th)][int(p)] = float(rate)
m1, m2 = statistics.median(r[1].values()), statistics.median(r[2].values())
pairs = sorted(r[1])
print(f"median grain-steps/s: 1 thread {m1:.3e}   2 threads {m2:.3e}")
print(f"ratio of medians (2 threads / 1 thread): {m2 / m1:.3f}")
print(f"median of per-pair ratios:               {statistics.median(r[2][p] / r[1][p] for p in pairs):.3f}")
EOF
# bit-identity across thread counts: the final states must be equal (the run.h5 summary carries a state hash
# only if the build writes one; compare the front tracks instead, which are written by every run)
/usr/bin/python3 - "$OUT/t1-1/run.h5" "$OUT/t2-1/run.h5" <<'EOF'
import h5py, numpy as np, sys
a, b = (h5py.File(f, "r") for f in sys.argv[1:3])
k = "observables/pulse_front/depth/value"
same = np.array_equal(a[k][:], b[k][:]) and np.array_equal(a["observables/energy/total/value"][:], b["observables/energy/total/value"][:])
print("front track and energy series, 1 vs 2 threads:", "bit-identical" if same else "DIFFERENT")
sys.exit(0 if same else 1)
EOF
