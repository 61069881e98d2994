#!/usr/bin/env bash
# Sweep scheduling, measured (issue 17 item 7): the mixed-size sweep bench/sweeps/mixed_1d.toml
# (24 runs, 1D, 1 000 … 8 000 grains) from a fresh folder on 1 rank, on 2 ranks (mpirun -n 2) and,
# for comparison, in one process with --jobs 2, alternating (1 2 J 1 2 J …); per sweep the wall time,
# the runs' own time, the efficiency (runs' time / (workers × wall)) and the workers' idle time at the
# end (timeline.json). Then the model of a 1000-run sweep over N nodes (bench/sweep_model.py), drawn
# from the 1-rank sweeps' measured run times.
#
#   bench/sweep-scaling.sh [--pairs P] [--out DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
PAIRS=2 OUT=out/sweep-scaling
while [[ $# -gt 0 ]]; do
  case "$1" in
    --pairs) PAIRS=$2; shift 2 ;;
    --out) OUT=$2; shift 2 ;;
    *) echo "usage: $0 [--pairs P] [--out DIR]" >&2; exit 2 ;;
  esac
done
GP=${GRAINPULSE:-$PWD/build/grainpulse}
SWEEP=bench/sweeps/mixed_1d.toml
[[ -x $GP ]] || { echo "sweep-scaling: $GP not built" >&2; exit 2; }
command -v mpirun >/dev/null || { echo "sweep-scaling: no mpirun (apt-get install openmpi-bin)" >&2; exit 2; }
[[ $(id -u) -eq 0 ]] && export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mkdir -p "$OUT"
echo "load before: $(uptime)" | tee "$OUT/load.txt"

summarise() {  # DIR LABEL  (DIR/cpu.txt: "wall user sys" of the whole command, mpirun's ranks included)
  python3 - "$1" "$2" "$(cut -d' ' -f1 /proc/loadavg)" <<'PY'
import json, sys
d, label, load = sys.argv[1:]
wall, user, sys_ = (float(x) for x in open(d + "/cpu.txt").read().split()[-3:])
t = json.load(open(d + "/timeline.json"))
runs = [r for r in t["runs"] if r["end_s"] is not None]
busy = sum(r["end_s"] - r["start_s"] for r in runs)
own = sum(r["wall_s"] for r in runs)
workers = t["ranks"] * t["jobs"]
print(f"| {label} | {load} | {t['wall_s']:.1f} s | {busy:.1f} s | {own:.1f} s | {busy / (workers * t['wall_s']):.2f} | "
      f"{t['idle_at_end_s']:.2f} s ({100 * t['idle_at_end_s'] / (workers * t['wall_s']):.1f} %) | "
      f"{user + sys_:.1f} s ({(user + sys_) / wall:.2f}) |")
PY
}

echo "| sweep | load (1 min) | wall | runs' time (dispatch to row) | runs' own wall_s | efficiency | idle at the end | CPU time (cores used) |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|"
for p in $(seq 1 "$PAIRS"); do
  for mode in 1 2 J; do
    d=$OUT/p$p-$mode
    rm -rf "$d"
    mkdir -p "$d.cpu"
    timed=(/usr/bin/time -f "%e %U %S" -o "$d.cpu/cpu.txt")
    case $mode in
      1) "${timed[@]}" "$GP" sweep "$SWEEP" --out "$d" --quiet; label="1 rank" ;;
      2) "${timed[@]}" mpirun -n 2 --oversubscribe "$GP" sweep "$SWEEP" --out "$d" --quiet; label="2 ranks (mpirun -n 2)" ;;
      J) "${timed[@]}" "$GP" sweep "$SWEEP" --out "$d" --quiet --jobs 2; label="1 process, --jobs 2" ;;
    esac
    mv "$d.cpu/cpu.txt" "$d/cpu.txt" && rmdir "$d.cpu"
    summarise "$d" "$label, pair $p"
  done
  # Same rows whatever the ranks or jobs (wall_s aside).
  for mode in 2 J; do
    python3 - "$OUT/p$p-1/sweep.csv" "$OUT/p$p-$mode/sweep.csv" <<'PY' || exit 1
import csv, sys
a, b = ([{k: v for k, v in r.items() if k != "wall_s"} for r in csv.DictReader(open(f))] for f in sys.argv[1:])
if a != b:
    sys.exit(f"sweep-scaling: rows differ between {sys.argv[1]} and {sys.argv[2]}")
PY
  done
done
echo "load after: $(uptime)" | tee -a "$OUT/load.txt"
echo
timelines=()
for p in $(seq 1 "$PAIRS"); do timelines+=("$OUT/p$p-1/timeline.json"); done
python3 bench/sweep_model.py "${timelines[@]}" --check "$OUT/p1-2/timeline.json"
