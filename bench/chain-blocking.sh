#!/usr/bin/env bash
# The 1D chain step by step (BM_Chain, BM_ChainThreads: today's kernel) beside the same chain in
# multi-step passes (BM_ChainBlocked, BM_ChainBlockedThreads: Stepper::step_many), in one
# bench_step invocation with interleaved repetitions. Prints the median ns per grain-step of each
# and the ratio step-by-step / blocked at the same N and threads.
#
#   bench/chain-blocking.sh [--reps R] [--filter REGEX] [--min-time S]
#   bench/chain-blocking.sh --program PAIRS [--grains N]
#
# --program times `grainpulse run` instead (wall_step_s): the whole chain (run.active_region=false,
# dt = 2e-4, about the auto dt at N = 1e6, 600 steps) in passes (the default) against one step at a
# time, PAIRS alternating pairs, each with the tracker's auto interval and with run.sample_every=32.
# A run that records velocities (analysis.spectra_depths) steps singly (Simulation::advance), so that
# key makes the step-by-step run from the same binary; render.every is pushed out so that frame
# boundaries do not cut the passes.
#
# --filter replaces the benchmark selection (e.g. 'BM_ChainBlockedTiles' to choose the pass depth and
# tile; its rows print without a ratio). Single-thread rates are per CPU second, team rates per wall
# second (bench_step.cpp).
set -euo pipefail
cd "$(dirname "$0")/.."
REPS=5 MIN=0.5 PROGRAM=0 GRAINS=1000000
FILTER='BM_Chain/(10000|100000|1000000)$|BM_ChainBlocked/(10000|100000|1000000)$|BM_ChainThreads/|BM_ChainBlockedThreads/'
while [[ $# -gt 0 ]]; do
  case "$1" in
    --reps) REPS=$2; shift 2 ;;
    --filter) FILTER=$2; shift 2 ;;
    --min-time) MIN=$2; shift 2 ;;
    --program) PROGRAM=$2; shift 2 ;;
    --grains) GRAINS=$2; shift 2 ;;
    *) echo "usage: $0 [--reps R] [--filter REGEX] [--min-time S] | --program PAIRS [--grains N]" >&2; exit 2 ;;
  esac
done
if [[ $PROGRAM -gt 0 ]]; then
  GP=${GRAINPULSE:-$PWD/build/grainpulse}
  [[ -x $GP ]] || { echo "chain-blocking: $GP not built" >&2; exit 2; }
  D=$(mktemp -d)
  trap 'rm -rf "$D"' EXIT
  echo "load before: $(uptime)"
  a=$([[ $GRAINS -gt 100000 ]] && echo 1e5 || echo 1e4)
  for ((r = 1; r <= PROGRAM; ++r)); do
    for se in 0 32; do
      for mode in passes single; do
        extra=(); [[ $mode == single ]] && extra=(--set "analysis.spectra_depths=[$((GRAINS / 2))]")
        "$GP" run --set physics.n=2.5 --set physics.g=0.01 --set impulse.velocity=0.01 --set run.threads=1 \
          --set column.dimension=1 --set column.grains="$GRAINS" --set physics.a="$a" --set run.active_region=false \
          --set integrator.dt=2e-4 --set run.max_time=0.12 --set run.energy_every=1e6 \
          --set run.until_depth=$((GRAINS - 10)) --set analysis.fit_from=2 --set analysis.fit_to=8 \
          --set render.every=1e9 --set run.sample_every=$se "${extra[@]}" --out "$D/run" --quiet >"$D/log" 2>&1 ||
          { cat "$D/log" >&2; exit 3; }
        /usr/bin/python3 -c 'import json, sys; j = json.load(open(sys.argv[1])); print(sys.argv[2], sys.argv[3], j["steps"], j["wall_step_s"], j["grains"] - 1)' \
          "$D/run/summary.json" "$se" "$mode" >>"$D/rows"
      done
    done
  done
  echo "load after: $(uptime)"
  /usr/bin/python3 - "$D/rows" <<'EOF'
import statistics, sys
from collections import defaultdict
ns = defaultdict(list)
for l in open(sys.argv[1]):
    se, mode, steps, wall, free = l.split()
    ns[(se, mode)].append(1e9 * float(wall) / (int(steps) * int(free)))
print("\n| run.sample_every | in passes, ns per grain-step | step by step | per-pair ratios | median ratio |")
print("|---|---:|---:|---|---:|")
for se in ("0", "32"):
    p, s = ns[(se, "passes")], ns[(se, "single")]
    ratios = [b / a for a, b in zip(p, s)]
    print(f"| {'auto (2 steps here)' if se == '0' else se} | {statistics.median(p):.3f} | {statistics.median(s):.3f} | "
          f"{', '.join(f'{x:.2f}' for x in ratios)} | {statistics.median(ratios):.2f} |")
EOF
  exit 0
fi
B=${BENCH_STEP:-$PWD/build/bench/bench_step}
[[ -x $B ]] || { echo "chain-blocking: $B not built (cmake --build build --target bench_step)" >&2; exit 2; }
OUT=$(mktemp)
trap 'rm -f "$OUT"' EXIT
echo "load before: $(uptime)"
"$B" --benchmark_filter="$FILTER" --benchmark_repetitions="$REPS" --benchmark_enable_random_interleaving=true \
  --benchmark_min_time="$MIN" --benchmark_report_aggregates_only=false --benchmark_format=json >"$OUT" 2>/dev/null
echo "load after: $(uptime)"
/usr/bin/python3 - "$OUT" <<'EOF'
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
