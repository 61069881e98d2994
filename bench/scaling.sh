#!/usr/bin/env bash
# Scaling table (issue 7 item 5), measured with the grainpulse program itself:
#   A. cost per step vs N (1D, 1e3 … 1e6 grains), every grain integrated (run.active_region=false),
#      energy sampled only at the start and end (run.energy_every: the default ~400 samples per run would
#      be every step in these short runs and measure the energy sum, not the step),
#      a fixed stretch of simulated time (enough steps for ≥ ~0.3 s of stepping);
#   B. cost per step vs W (H = 2000) and vs H (W = 8) in 2D, the same way;
#   C. total time to take the front to the bottom (run.until_depth = rows − 10) vs N, 1D, default
#      settings (active region on, auto dt), wall time of the whole run and of the stepping.
# Each measurement is the median of R runs (alternating over the sizes: size1 size2 … size1 size2 …).
# n = 5/2, g = 0.01, v = 0.01; a = 1e4 except N = 1e6 (a = 1e5: with a = 1e4 the bottom overlap would
# exceed r_c/2 and the scene is refused). Prints markdown tables.
#
#      Sizes above --max-front are taken only part of the way, to depth --partial-depth (a row marked
#      "to depth D"), once.
#
#      --sections picks tables (e.g. AC; default ABC), --sizes the 1D sizes of A and C (default
#      "1000 10000 100000 1000000"), --front-threads the run.threads of the C runs (default 1).
#
#   bench/scaling.sh [--reps R] [--out DIR] [--max-front N] [--partial-depth D] [--sections ABC]
#                    [--sizes "N ..."] [--front-threads T]
set -euo pipefail
cd "$(dirname "$0")/.."
REPS=3 OUT=out/scaling MAXFRONT=100000 PARTIAL=100000 SECTIONS=ABC SIZES="1000 10000 100000 1000000" FRONT_THREADS=1
usage="usage: $0 [--reps R] [--out DIR] [--max-front N] [--partial-depth D] [--sections ABC] [--sizes \"N ...\"] [--front-threads T]"
while [[ $# -gt 0 ]]; do
  case "$1" in
    --reps) REPS=$2; shift 2 ;;
    --out) OUT=$2; shift 2 ;;
    --max-front) MAXFRONT=$2; shift 2 ;;
    --partial-depth) PARTIAL=$2; shift 2 ;;
    --sections) SECTIONS=$2; shift 2 ;;
    --sizes) SIZES=$2; shift 2 ;;
    --front-threads) FRONT_THREADS=$2; shift 2 ;;
    *) echo "$usage" >&2; exit 2 ;;
  esac
done
[[ $SECTIONS =~ ^[ABC]+$ ]] || { echo "scaling: --sections takes letters of ABC, not '$SECTIONS'" >&2; exit 2; }
[[ $SIZES =~ ^[0-9\ ]+$ ]] || { echo "scaling: --sizes takes grain counts, not '$SIZES'" >&2; exit 2; }
GP=${GRAINPULSE:-$PWD/build/grainpulse}
[[ -x $GP ]] || { echo "scaling: $GP not built" >&2; exit 2; }
mkdir -p "$OUT"
RES=$OUT/results.tsv
: >"$RES"
echo "load before: $(uptime)" | tee "$OUT/load.txt"

# run LABEL KEY=VALUE...  → appends "LABEL rep steps wall_s wall_step_s grain_steps/s effective free_grains"
run() {
  local label=$1 rep=$2; shift 2
  local sets=() d=$OUT/$label-$rep
  for k in physics.n=2.5 physics.g=0.01 impulse.velocity=0.01 run.threads=1 "$@"; do sets+=(--set "$k"); done
  "$GP" run "${sets[@]}" --out "$d" --quiet >"$d.log" 2>&1 || { cat "$d.log" >&2; exit 3; }
  /usr/bin/python3 - "$d/summary.json" "$label" "$rep" >>"$RES" <<'EOF'
import json, sys
j = json.load(open(sys.argv[1]))
assert j["status"] == "completed", (sys.argv[1], j["status"])
free = j["grains"] - j["width"]
print(sys.argv[2], sys.argv[3], j["steps"], j["wall_s"], j["wall_step_s"], j["grain_steps_per_s"],
      j["grain_steps_per_s_effective"], free, j["dt"], j["time"])
EOF
  rm -f "$d/run.h5"
}

a_for() { [[ $1 -gt 100000 ]] && echo 1e5 || echo 1e4; }

for ((r = 1; r <= REPS; ++r)); do
  # A. 1D per-step cost: about 3e8 grain-steps per run (at least 200 steps)
  if [[ $SECTIONS == *A* ]]; then
    for N in $SIZES; do
      steps=$(( 300000000 / N )); [[ $steps -lt 200 ]] && steps=200
      run 1d-N$N "$r" column.dimension=1 column.grains=$N physics.a=$(a_for $N) integrator.dt=1e-3 \
        run.active_region=false run.energy_every=1e6 run.until_depth=$((N - 10)) run.max_time=$(awk "BEGIN{print $steps * 0.001}") \
        analysis.fit_from=2 analysis.fit_to=8
    done
  fi
  # B. 2D per-step cost vs W (H = 2000) and vs H (W = 8)
  if [[ $SECTIONS == *B* ]]; then
    for WH in 8x2000 16x2000 32x2000 64x2000 128x2000 8x500 8x10000 8x50000; do
      W=${WH%x*} H=${WH#*x}
      steps=$(( 200000000 / (W * H) )); [[ $steps -lt 200 ]] && steps=200
      a=1e4
      run 2d-W${W}-H$H "$r" column.dimension=2 column.width=$W column.grains=$H physics.a=$a integrator.dt=1e-3 \
        run.active_region=false run.energy_every=1e6 run.until_depth=$((H - 10)) run.max_time=$(awk "BEGIN{print $steps * 0.001}") \
        analysis.fit_from=2 analysis.fit_to=8
    done
  fi
  # C. front to the bottom, default settings (active region on, auto dt)
  if [[ $SECTIONS == *C* ]]; then
    for N in $SIZES; do
      [[ $N -ge 100000 && $r -gt 1 ]] && continue  # the long ones once
      D=$((N - 10)); [[ $N -le $MAXFRONT ]] || D=$PARTIAL
      [[ $D -lt $N ]] || continue
      run front-N$N-D$D "$r" column.dimension=1 column.grains=$N physics.a=$(a_for $N) run.until_depth=$D \
        analysis.fit_from=10 analysis.fit_to=$((D * 8 / 10)) run.threads=$FRONT_THREADS
    done
  fi
done
echo "load after: $(uptime)" | tee -a "$OUT/load.txt"

/usr/bin/python3 - "$RES" <<'EOF'
import statistics, sys
from collections import defaultdict
R = defaultdict(list)
for l in open(sys.argv[1]):
    lab, rep, steps, wall, wstep, gs, gse, free, dt, t = l.split()
    R[lab].append(dict(steps=int(steps), wall=float(wall), wstep=float(wstep), gs=float(gs), gse=float(gse),
                       free=int(free), dt=float(dt), t=float(t)))
med = lambda lab, k: statistics.median(x[k] for x in R[lab])
if any(l.startswith("1d-") for l in R):
    print("\nA. 1D chain, every grain integrated, dt = 1e-3 (median of", len(next(iter(R.values()))), "runs)\n")
    print("| N | steps | µs per step | ns per grain-step | grain-steps/s |")
    print("|---:|---:|---:|---:|---:|")
for lab in [l for l in R if l.startswith("1d-")]:
    N = int(lab[4:]); us = 1e6 * med(lab, "wstep") / R[lab][0]["steps"]
    print(f"| {N:.0e} | {R[lab][0]['steps']} | {us:.2f} | {1e3 * us / R[lab][0]['free']:.3f} | {med(lab, 'gs'):.3g} |")
if any(l.startswith("2d-") for l in R):
    print("\nB. 2D triangular column, every grain integrated, dt = 1e-3\n")
    print("| W | H | grains | µs per step | ns per grain-step | grain-steps/s |")
    print("|---:|---:|---:|---:|---:|---:|")
for lab in [l for l in R if l.startswith("2d-")]:
    W, H = lab[4:].split("-H"); us = 1e6 * med(lab, "wstep") / R[lab][0]["steps"]
    print(f"| {W} | {H} | {int(W) * int(H)} | {us:.2f} | {1e3 * us / R[lab][0]['free']:.3f} | {med(lab, 'gs'):.3g} |")
if any(l.startswith("front-") for l in R):
    print("\nC. 1D, front from the surface to the bottom (until_depth = N − 10), default settings (auto dt, active region)\n")
    print("| N | front to depth | dt | steps | sim. time | stepping s | total wall s | grain-steps/s (integrated) | effective |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for lab in [l for l in R if l.startswith("front-")]:
        x = R[lab][0]
        N, D = (int(v) for v in lab[7:].split("-D"))
        depth = f"{D} (bottom)" if D == N - 10 else f"**{D}** (part way)"
        print(f"| {N:.0e} | {depth} | {x['dt']:.4g} | {x['steps']} | {x['t']:.1f} | {med(lab, 'wstep'):.3g} | "
              f"{med(lab, 'wall'):.3g} | {med(lab, 'gs'):.3g} | {med(lab, 'gse'):.3g} |")
EOF
