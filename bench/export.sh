#!/usr/bin/env bash
# What [store] and `grainpulse export` cost, in one invocation: a 2D column (W = 8, ROWS rows, to
# 0.9 of its depth) run REPS times, alternating, with snapshots only (store.snapshots) and with
# snapshots plus per-grain kinetic energy and contact forces; then its run.h5 exported REPS times in
# each format. Medians of the process's wall time, run.h5's size, and the ratios against the
# snapshots-only run.
#
#   [REPS=5] [ROWS=400] [EVERY=0.5] bench/export.sh   (build/grainpulse must be built)
#
# The machine is shared: the load average is printed before and after.
set -euo pipefail
cd "$(dirname "$0")/.."
REPS=${REPS:-5} ROWS=${ROWS:-400} EVERY=${EVERY:-0.5}
G=build/grainpulse
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
KEYS=(--set column.dimension=2 --set column.width=8 --set column.grains="$ROWS" --set store.snapshots=true
      --set store.every="$EVERY")
wall() { local t0 t1; t0=$(date +%s.%N); "$@" > /dev/null; t1=$(date +%s.%N); echo "$t1 - $t0" | bc -l; }
median() { sort -g | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
: > "$OUT/plain" && : > "$OUT/all"
for ((i = 0; i < REPS; ++i)); do
  wall $G run --quiet --out "$OUT/p" "${KEYS[@]}" >> "$OUT/plain"
  wall $G run --quiet --out "$OUT/a" "${KEYS[@]}" --set store.kinetic_energy=true --set store.contact_forces=true >> "$OUT/all"
done
p=$(median < "$OUT/plain") a=$(median < "$OUT/all")
sp=$(stat -c %s "$OUT/p/run.h5") sa=$(stat -c %s "$OUT/a/run.h5")
frames=$(/usr/bin/python3 -c "import h5py; print(h5py.File('$OUT/p/run.h5')['particles/column/position/time'].shape[0])")
printf '%-44s %9s %12s %7s\n' "W = 8, $ROWS rows, $frames snapshots" "median s" "run.h5 bytes" "ratio"
printf '%-44s %9.3f %12d %7s\n' "run, store.snapshots" "$p" "$sp" "1"
printf '%-44s %9.3f %12d %7.2f\n' "run, + kinetic_energy + contact_forces" "$a" "$sa" "$(echo "$a / $p" | bc -l)"
for f in extxyz lammps-dump vtk csv; do
  : > "$OUT/x"
  for ((i = 0; i < REPS; ++i)); do wall $G export "$OUT/p/run.h5" --format $f --out "$OUT/x_$f" --quiet >> "$OUT/x"; done
  m=$(median < "$OUT/x")
  printf '%-44s %9.3f %12d %7.2f\n' "export --format $f" "$m" "$(du -sb "$OUT/x_$f" | cut -f1)" "$(echo "$m / $p" | bc -l)"
done
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
