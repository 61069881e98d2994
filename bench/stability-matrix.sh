#!/bin/sh
# The stability matrix at full size (the ctest part, tests/numerics/test_stability_matrix.cpp, runs it small).
# Every case must end with a bounded, reported error or a stop that names the cause and the remedy.
#
#   bench/stability-matrix.sh [--full] [BUILD_DIR]
#
# Prints one line per case (outcome, dt, steps, energy error, wall time, and the failure or warning) and writes
# them to BUILD_DIR/stability-matrix/matrix.tsv. --full runs the 1e5-grain column to depth 90 000 (~20 min on
# one core) instead of 20 000; everything else is the same. docs/numerics.md lists the outcomes.
set -eu
FULL=0
if [ "${1:-}" = "--full" ]; then FULL=1; shift; fi
BUILD=${1:-build}
BIN="$BUILD/grainpulse"
[ -x "$BIN" ] || { echo "no $BIN: build first (cmake --build $BUILD)" >&2; exit 2; }
OUT="$BUILD/stability-matrix"
mkdir -p "$OUT"
TSV="$OUT/matrix.tsv"
printf 'case\toutcome\tdt\tsteps\tenergy_err_max\twall_s\tnote\n' > "$TSV"

field() {  # field FILE KEY: a scalar from summary.json (one key per line)
  sed -n "s/^  \"$2\": \"\{0,1\}\([^\",]*\)\"\{0,1\},\{0,1\}$/\1/p" "$1" | head -n 1
}

run_case() {  # run_case NAME --set k=v ...
  name=$1; shift
  dir="$OUT/$name"
  rm -rf "$dir"
  start=$(date +%s)
  set +e
  "$BIN" run "$@" --quiet --out "$dir" 2> "$dir.err"
  rc=$?
  set -e
  wall=$(( $(date +%s) - start ))
  note=$(tr '\n' ' ' < "$dir.err" | cut -c1-220)
  if [ -f "$dir/summary.json" ]; then
    outcome=$(field "$dir/summary.json" status)
    dt=$(field "$dir/summary.json" dt)
    steps=$(field "$dir/summary.json" steps)
    err=$(field "$dir/summary.json" energy_drift_rel_max)
    sym=$(field "$dir/summary.json" symmetry_broken_time)
    [ -n "$sym" ] && [ "$sym" != "null" ] && note="symmetry lost at t = $sym; $note"
    warn=$(awk '/^  "warnings": \[\]/ { exit } /^  "warnings": \[/ { on = 1; next } on && /^  \]/ { exit } on { print }' \
             "$dir/summary.json" | sed 's/^ *"//; s/",\{0,1\}$//' | cut -c1-160)
    [ -n "$warn" ] && note="warning: $warn $note"
  else
    outcome="refused(rc=$rc)"; dt=-; steps=-; err=-
  fi
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$name" "$outcome" "$dt" "$steps" "$err" "$wall" "$note" | tee -a "$TSV"
}

# a for δ_max = 0.02 at the bottom of an N-grain chain: a n δ^(n−1) = m g N.
a_for() { awk -v n="$1" -v N="$2" 'BEGIN { printf "%.6g", 0.01 * (N - 1) / (n * 0.02 ^ (n - 1)) }'; }

N=10000
COL="--set column.grains=$N --set run.until_depth=9000"
echo "== exponent n × impact speed (1D, $N grains, δ_max = 0.02)"
for n in 2 2.5 3 6 10; do
  a=$(a_for "$n" "$N")
  for v in 1e-4 1e-2 1 10; do
    run_case "n${n}_v${v}" $COL --set physics.n="$n" --set physics.a="$a" --set impulse.velocity="$v"
  done
done

echo "== compaction (δ_max → r_c/2) and stiffness (a → 1e16), n = 5/2, $N grains"
for d in 0.1 0.3 0.45 0.5; do
  a=$(awk -v d="$d" -v N="$N" 'BEGIN { printf "%.8g", 0.01 * (N - 1) / (2.5 * d ^ 1.5) }')
  run_case "compaction_${d}" $COL --set physics.a="$a"
done
for a in 1e8 1e12 1e16; do run_case "stiff_a${a}" $COL --set physics.a="$a"; done

echo "== time step at and beyond the stability limit (default chain; limit printed in dt_reason)"
LIMIT=$("$BIN" run $COL --set run.until_depth=10 --set analysis.fit_from=2 --set analysis.fit_to=8 --quiet --out "$OUT/probe" 2>/dev/null; field "$OUT/probe/summary.json" dt_stability_limit)
for f in 0.5 0.9 0.99 1.0 1.5; do
  # %.17g: at f = 1 the dt must be the limit itself (with %.10g it came out 2e-12 below it and ran).
  dt=$(awk -v l="$LIMIT" -v f="$f" 'BEGIN { printf "%.17g", l * f }')
  run_case "dt_${f}_of_limit" $COL --set integrator.dt="$dt"
done
for m in gear3 yoshida4; do
  run_case "dt_0.99_${m}" $COL --set integrator.method=$m --set integrator.dt=$(awk -v l="$LIMIT" -v m=$m 'BEGIN { L = (m == "gear3") ? 1.41421 : 1.57340; printf "%.17g", 0.99 * l * L / 2 }')
done

echo "== integrators on the strong pulse (v = 0.5), long run"
for m in verlet gear3 yoshida4 dopri5; do
  run_case "strong_${m}_dt4e-3" $COL --set impulse.velocity=0.5 --set integrator.method=$m --set integrator.dt=4e-3
done
run_case "strong_gear3_zero_start" $COL --set impulse.velocity=0.5 --set integrator.method=gear3 --set integrator.dt=4e-3 --set integrator.gear_start=zero

echo "== mass ratios (1D, $N grains, 30 % of the grains replaced by grains of mass ratio·m)"
for r in 1e-2 1e-1 10 1e2; do
  run_case "mass_ratio_${r}" $COL --set defects.mass_fraction=0.3 --set defects.mass_ratio="$r" --set impulse.velocity=0.05
done
run_case "mass_ratio_1e2_all" $COL --set defects.mass_fraction=1 --set defects.mass_ratio=1e2

echo "== strong kicks on heavy and light defects (issue 15: the surface must not hold the front)"
run_case "heavy_1e2_v1" --set defects.mass_fraction=0.3 --set defects.mass_ratio=100 --set impulse.velocity=1 --set run.until_depth=5000
run_case "heavy_1e3_v1_a1e7" --set defects.mass_fraction=0.3 --set defects.mass_ratio=1000 --set impulse.velocity=1 --set physics.a=1e7 --set run.until_depth=5000
run_case "light_1e-2_v1" --set defects.mass_fraction=0.3 --set defects.mass_ratio=0.01 --set impulse.velocity=1 --set run.until_depth=5000
run_case "heavy_0.9_of_grains_v1" --set defects.mass_fraction=0.9 --set defects.mass_ratio=10 --set impulse.velocity=1 --set physics.a=1e5
run_case "2d_heavy_1e2_v1" --set column.dimension=2 --set column.width=6 --set column.grains=600 --set physics.n=3 --set physics.a=1e5 \
  --set defects.mass_fraction=0.3 --set defects.mass_ratio=100 --set impulse.velocity=1 --set run.until_depth=500
run_case "stall_heavy_1e6" --set column.grains=2000 --set defects.mass_fraction=0.3 --set defects.mass_ratio=1e6 --set physics.a=1e9 --set impulse.velocity=1

echo "== voids at the 12.5 % limit (2D, W = 8, 2000 rows), weak and strong"
V2="--set column.dimension=2 --set column.grains=2000 --set run.until_depth=1800 --set analysis.fit_to=1500"
run_case "2d_voids_0.125" $V2 --set defects.void_fraction=0.125
run_case "2d_voids_0.125_v1" $V2 --set defects.void_fraction=0.125 --set impulse.velocity=1
run_case "2d_voids_0.13" $V2 --set defects.void_fraction=0.13

echo "== long columns"
if [ "$FULL" = 1 ]; then DEEP=90000; else DEEP=20000; fi
run_case "1d_1e5_grains" --set column.grains=100000 --set run.until_depth=$DEEP --set analysis.fit_to=$((DEEP * 8 / 10))
run_case "2d_1e4_rows" --set column.dimension=2 --set column.width=8 --set column.grains=10000 --set physics.n=6 --set physics.a=1e8 --set run.until_depth=9000

echo "== 2D lattice symmetry (W = 8, 2000 rows)"
L2="--set column.dimension=2 --set column.grains=2000 --set run.until_depth=1800 --set analysis.fit_to=1500"
run_case "2d_symmetric" $L2
run_case "2d_noise_1e-12" $L2 --set impulse.sideways_noise=1e-12
run_case "2d_noise_1e-12_v1e-3" $L2 --set impulse.sideways_noise=1e-12 --set impulse.velocity=1e-3
run_case "2d_noise_1e-6" $L2 --set impulse.sideways_noise=1e-6

echo "== a depth the pulse cannot reach (never a hang)"
run_case "until_bottom" --set column.grains=$N --set run.until_depth=$((N - 1))

echo "wrote $TSV"
