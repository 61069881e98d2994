#!/usr/bin/env bash
# The 1D chain step by step (BM_Chain, BM_ChainThreads: today's kernel) beside the same chain in
# multi-step passes (BM_ChainBlocked, BM_ChainBlockedThreads: Stepper::step_many), in one
# bench_step invocation with interleaved repetitions. Prints the median ns per grain-step of each
# and the ratio step-by-step / blocked at the same N and threads.
#
#   bench/chain-blocking.sh [--reps R] [--filter REGEX] [--min-time S]
#
# --filter replaces the benchmark selection (e.g. 'BM_ChainBlockedTiles' to choose the pass depth and
# tile; its rows print without a ratio). Single-thread rates are per CPU second, team rates per wall
# second (bench_step.cpp).
set -euo pipefail
cd "$(dirname "$0")/.."
REPS=5 MIN=0.5
FILTER='BM_Chain/(10000|100000|1000000)$|BM_ChainBlocked/(10000|100000|1000000)$|BM_ChainThreads/|BM_ChainBlockedThreads/'
while [[ $# -gt 0 ]]; do
  case "$1" in
    --reps) REPS=$2; shift 2 ;;
    --filter) FILTER=$2; shift 2 ;;
    --min-time) MIN=$2; shift 2 ;;
    *) echo "usage: $0 [--reps R] [--filter REGEX] [--min-time S]" >&2; exit 2 ;;
  esac
done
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
