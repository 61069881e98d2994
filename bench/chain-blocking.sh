#!/usr/bin/env bash
# The 1D chain step by step beside the same chain in multi-step passes, in one invocation:
#
# 1. Kernel (bench_step, interleaved repetitions): BM_Chain, BM_ChainThreads (one step() per
#    iteration) against BM_ChainBlocked, BM_ChainBlockedThreads (Stepper::step_many, a pass of 32
#    steps per iteration), and BM_ChainBlockedLaw (the pass under n = 2, 5/2, 3: what it costs beside
#    its square roots). Medians of ns per grain-step, and step / passes at the same N and threads.
#    Single-thread rates are per CPU second, team rates per wall second (bench_step.cpp).
# 2. Whole run (grainpulse run, PAIRS alternating pairs): the 1e6-grain chain, every grain integrated
#    (run.active_region=false), its auto dt and the tracker's auto interval (2 steps), STEPS steps,
#    THREADS threads: in passes with the front samples recorded inside them (the default) against
#    step by step (analysis.spectra_depths makes the same binary step singly). Medians of the
#    process's wall time, the summary's wall_s and wall_step_s, ns per grain-step of stepping, and the
#    per-pair ratios; the summaries' state hashes must all agree.
#
#   bench/chain-blocking.sh [--reps R] [--pairs P] [--filter REGEX] [--min-time S]
#                           [--grains N] [--threads T] [--steps S] [--kernel-only | --program-only]
#
# --filter replaces the kernel selection (e.g. 'BM_ChainBlockedDepth' for the steps per pass; rows
# without a step-by-step partner print no ratio). The machine is shared: each part prints the load
# average before and after it.
set -euo pipefail
cd "$(dirname "$0")/.."
REPS=5 MIN=0.5 PAIRS=3 GRAINS=1000000 THREADS=1 STEPS=3000 KERNEL=1 PROGRAM=1
FILTER='BM_Chain/(10000|100000|1000000)$|BM_ChainBlocked/(10000|100000|1000000)$|BM_ChainThreads/|BM_ChainBlockedThreads/|BM_ChainBlockedLaw/'
while [[ $# -gt 0 ]]; do
  case "$1" in
    --reps) REPS=$2; shift 2 ;;
    --pairs) PAIRS=$2; shift 2 ;;
    --program) PAIRS=$2; KERNEL=0; shift 2 ;;  # the earlier spelling of --program-only --pairs P
    --filter) FILTER=$2; shift 2 ;;
    --min-time) MIN=$2; shift 2 ;;
    --grains) GRAINS=$2; shift 2 ;;
    --threads) THREADS=$2; shift 2 ;;
    --steps) STEPS=$2; shift 2 ;;
    --kernel-only) PROGRAM=0; shift ;;
    --program-only) KERNEL=0; shift ;;
    *) echo "usage: $0 [--reps R] [--pairs P] [--filter REGEX] [--min-time S] [--grains N] [--threads T] [--steps S] [--kernel-only | --program-only]" >&2
       exit 2 ;;
  esac
done
D=$(mktemp -d)
trap 'rm -rf "$D"' EXIT

kernel() {
  local B=${BENCH_STEP:-$PWD/build/bench/bench_step}
  [[ -x $B ]] || { echo "chain-blocking: $B not built (cmake --build build --target bench_step)" >&2; exit 2; }
  echo "kernel, load before: $(uptime)"
  "$B" --benchmark_filter="$FILTER" --benchmark_repetitions="$REPS" --benchmark_enable_random_interleaving=true \
    --benchmark_min_time="$MIN" --benchmark_report_aggregates_only=false --benchmark_format=json >"$D/kernel.json" 2>/dev/null
  echo "kernel, load after: $(uptime)"
  /usr/bin/python3 - "$D/kernel.json" <<'EOF'
import json, re, statistics, sys
from collections import defaultdict
runs = defaultdict(list)
for b in json.load(open(sys.argv[1]))["benchmarks"]:
    if b.get("run_type") != "iteration":
        continue
    runs[b["run_name"]].append(1e9 / b["grain_steps/s"])
def key(name):  # (N, threads, blocked) for the step-by-step / blocked pairs
    m = re.match(r"BM_Chain(Blocked)?(Threads)?/(\d+)(?:/(\d+))?", name)
    if not m or (m.group(4) and not m.group(2)):
        return None
    return int(m.group(3)), int(m.group(4) or 1), bool(m.group(1)), bool(m.group(2))
print("\n| benchmark | runs | ns per grain-step (median) | min | max |")
print("|---|---:|---:|---:|---:|")
med = {}
for name, v in runs.items():
    med[name] = statistics.median(v)
    print(f"| {name} | {len(v)} | {med[name]:.3f} | {min(v):.3f} | {max(v):.3f} |")
pairs = defaultdict(dict)
for name in med:
    k = key(name)
    if k:
        N, T, blocked, team = k
        pairs[(N, T, team)]["blocked" if blocked else "step"] = med[name]
rows = [(k, p) for k, p in sorted(pairs.items()) if len(p) == 2]
if rows:
    print("\n| N | threads | timed per | step by step ns | blocked ns | step / blocked |")
    print("|---:|---:|---|---:|---:|---:|")
    for (N, T, team), p in rows:
        print(f"| {N:.0e} | {T} | {'wall s' if team else 'CPU s'} | {p['step']:.3f} | {p['blocked']:.3f} | {p['step'] / p['blocked']:.2f} |")
EOF
}

program() {
  local GP=${GRAINPULSE:-$PWD/build/grainpulse}
  [[ -x $GP ]] || { echo "chain-blocking: $GP not built" >&2; exit 2; }
  local a; a=$([[ $GRAINS -gt 100000 ]] && echo 1e5 || echo 1e4)
  local keys=(--set physics.n=2.5 --set physics.g=0.01 --set impulse.velocity=0.01 --set column.dimension=1
              --set column.grains="$GRAINS" --set physics.a="$a" --set run.until_depth=$((GRAINS - 10))
              --set analysis.fit_from=2 --set analysis.fit_to=8 --set run.threads="$THREADS")
  # The column's auto dt, from a run that ends at once, gives run.max_time for STEPS steps.
  "$GP" run "${keys[@]}" --set run.max_time=1e-12 --out "$D/dry" --quiet >"$D/log" 2>&1 || { cat "$D/log" >&2; exit 3; }
  local dt max_time
  dt=$(/usr/bin/python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["dt"])' "$D/dry/summary.json")
  max_time=$(/usr/bin/python3 -c "import sys; print(repr(($STEPS - 0.5) * float(sys.argv[1])))" "$dt")
  echo "whole run: $GRAINS grains, dt $dt, $STEPS steps, $THREADS thread(s); load before: $(uptime)"
  for ((r = 1; r <= PAIRS; ++r)); do
    for mode in passes single; do
      local extra=()
      [[ $mode == single ]] && extra=(--set "analysis.spectra_depths=[$((GRAINS / 2))]")
      local t0 t1
      t0=$(date +%s.%N)
      "$GP" run "${keys[@]}" --set run.active_region=false --set run.max_time="$max_time" --set run.energy_every=1e6 \
        --set render.every=1e9 "${extra[@]}" --out "$D/run" --quiet >"$D/log" 2>&1 || { cat "$D/log" >&2; exit 3; }
      t1=$(date +%s.%N)
      /usr/bin/python3 -c 'import json, sys; j = json.load(open(sys.argv[1])); print(sys.argv[2], float(sys.argv[4]) - float(sys.argv[3]), j["wall_s"], j["wall_step_s"], j["steps"], j["grains"] - 1, j["state_hash"])' \
        "$D/run/summary.json" "$mode" "$t0" "$t1" >>"$D/rows"
    done
  done
  echo "whole run, load after: $(uptime)"
  /usr/bin/python3 - "$D/rows" <<'EOF'
import statistics, sys
from collections import defaultdict
rows, hashes, steps = defaultdict(list), set(), set()
for l in open(sys.argv[1]):
    mode, proc, wall, step, n, free, h = l.split()
    rows[mode].append((float(proc), float(wall), float(step), 1e9 * float(step) / (int(n) * int(free))))
    hashes.add(h)
    steps.add(n)
print(f"\nsteps per run: {', '.join(sorted(steps))}")
print("\n| run | runs | process wall s | wall_s | wall_step_s | ns per grain-step of stepping |")
print("|---|---:|---:|---:|---:|---:|")
for mode, label in (("passes", "in passes, samples recorded"), ("single", "step by step")):
    med = [statistics.median(c) for c in zip(*rows[mode])]
    print(f"| {label} | {len(rows[mode])} | {med[0]:.2f} | {med[1]:.2f} | {med[2]:.2f} | {med[3]:.3f} |")
print()
for i, name in ((0, "process wall"), (1, "wall_s"), (3, "ns per grain-step")):
    ratios = [s[i] / p[i] for p, s in zip(rows["passes"], rows["single"])]
    print(f"step by step / passes, {name}: per pair {', '.join(f'{x:.2f}' for x in ratios)}; median {statistics.median(ratios):.2f}")
print("state hashes:", "all equal" if len(hashes) == 1 else f"DIFFER: {sorted(hashes)}")
EOF
}

[[ $KERNEL == 1 ]] && kernel
[[ $PROGRAM == 1 ]] && program
exit 0
