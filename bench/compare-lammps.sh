#!/usr/bin/env bash
# grainpulse against LAMMPS on the same columns (issue 7).
#
#   bench/compare-lammps.sh [--pairs P] [--out DIR] [--only 1d|2d|3d] [--until-3d D] [--sample-every K]
#
# Both columns: n = 5/2, a = 1e4, g = 0.01, m = 1, velocity Verlet, dt = 1e-3, the top grain (1D)
# or top row (2D) kicked down at v = 0.01, no damping, bottom grain/row fixed.
#   1D: 10 000 grains, run until the front passes depth 3000 (+50).
#   2D: W = 8, H = 2000 rows, periodic in x, until the front passes depth 1000 (+50).
#   3D: fcc, W = B = 8, H = 1000 layers, periodic in x and y, until the front passes depth D
#       (--until-3d, default 300; +20): LAMMPS serial takes minutes a hundred layers here.
# LAMMPS writes its fastest grain every K steps (--sample-every, default 10); an arrival time is
# read to about K·dt, so the 3D check at 1e-3 needs K·dt ≤ 1e-3 of the shallower arrival time.
# The LAMMPS data file is written by bench/lammps_column.py from grainpulse's own exact ground state
# (run.h5), the LAMMPS run takes exactly as many steps as grainpulse took. Per pair, in this order:
#   ours-active (the default, run.active_region=true)  LAMMPS  ours-full (run.active_region=false)
# so every program runs once per pair, interleaved (A B C A B C …). Both run serially (run.threads=1,
# one MPI rank). Rates are grain-steps/s over the stepping loop (LAMMPS: "Loop time"; grainpulse:
# wall_step_s), counting free grains. Arrival times at depths 1000 and 3000 (1D), 300 and 1000 (2D)
# must agree to 0.5 %, at depths D/3 and D (3D) to 1e-3; the script exits 1 if they do not. On a shared machine the wall-clock rates
# follow the neighbours' load, so the report adds a CPU-time ratio: LAMMPS's loop time × its reported
# CPU use against grainpulse's whole-process CPU time (set-up and output included, so it favours LAMMPS).
set -euo pipefail
cd "$(dirname "$0")/.."
PAIRS=3 OUT=out/compare-lammps ONLY="" UNTIL3D=300 SAMPLE=10
while [[ $# -gt 0 ]]; do
  case "$1" in
    --pairs) PAIRS=$2; shift 2 ;;
    --out) OUT=$2; shift 2 ;;
    --only) ONLY=$2; shift 2 ;;
    --until-3d) UNTIL3D=$2; shift 2 ;;
    --sample-every) SAMPLE=$2; shift 2 ;;
    *) echo "usage: $0 [--pairs P] [--out DIR] [--only 1d|2d|3d] [--until-3d D] [--sample-every K]" >&2; exit 2 ;;
  esac
done
GP=${GRAINPULSE:-$PWD/build/grainpulse}
PY=/usr/bin/python3
HERE=$PWD/bench
[[ -x $GP ]] || { echo "compare-lammps: $GP not built (scripts/build.sh)" >&2; exit 2; }

# --- LAMMPS: Debian's package, installed if missing ------------------------------------------------
if ! command -v lmp >/dev/null; then
  echo "compare-lammps: installing Debian's lammps (apt-get)"
  SUDO=""; [[ $(id -u) -eq 0 ]] || SUDO=sudo
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -q lammps >/dev/null
fi
LMP=$(command -v lmp)
echo "LAMMPS: $(lmp -h | grep -m1 -o 'Simulator - .*' | sed 's/Simulator - //')  ($LMP, serial)"
echo "grainpulse: $GP"
echo "load before: $(uptime)"

mkdir -p "$OUT"; OUT=$(cd "$OUT" && pwd)
RES=$OUT/results.tsv ARR=$OUT/arrivals.tsv
echo "# case variant pair real_rate effective_rate steps step_s cpu_s" >"$RES"
echo "# case depth t_lammps t_grainpulse" >"$ARR"

# --- the force law, checked on one overlapping pair: LAMMPS must give a n δ^1.5 ------------------
mkdir -p "$OUT/force"
cat >"$OUT/force/pair.data" <<'EOF'
two grains overlapping by 0.01

2 atoms
1 atom types

-2 2 xlo xhi
-2 3 ylo yhi
-0.5 0.5 zlo zhi

Atoms # sphere

1 1 1.0 1.0 0.0 0.0 0.0
2 1 1.0 1.0 0.0 0.99 0.0
EOF
cat >"$OUT/force/in.pair" <<'EOF'
units lj
dimension 2
boundary f f p
atom_style sphere
atom_modify map array
comm_modify vel yes
read_data pair.data
set type 1 mass 1.0
pair_style gran/hertz/history 5e4 0.0 0.0 0.0 0.0 0
pair_coeff * *
variable f2 equal fy[2]
thermo_style custom step v_f2
thermo_modify format float %.17g
run 0
EOF
F=$(cd "$OUT/force" && lmp -in in.pair -log none -echo none | awk '/Step/{getline; print $2}')
$PY -c "import sys; f=float('$F'); e=2.5e4*0.01**1.5; r=abs(f-e)/e; print(f'force check: LAMMPS F(δ=0.01) = {f!r}, a n δ^1.5 = {e!r}, rel. diff {r:.1e}'); sys.exit(r > 1e-12)"

COMMON=(physics.n=2.5 physics.a=1e4 physics.g=0.01 physics.mass=1 impulse.velocity=0.01
        integrator.method=verlet integrator.dt=1e-3 run.threads=1 render.snapshots=false)

ours() {  # ours CASE_DIR active(true|false) KEYS...
  local dir=$1 active=$2; shift 2
  local sets=()
  for k in "${COMMON[@]}" "$@" "run.active_region=$active"; do sets+=(--set "$k"); done
  # CPU seconds of the whole process (set-up and output included: an upper bound on the stepping's)
  local TIMEFORMAT='%3U %3S'
  { time "$GP" run "${sets[@]}" --out "$dir" --quiet >"$dir.log" 2>&1 || { cat "$dir.log" >&2; exit 3; }; } 2>"$dir.cpu"
  awk '{print $1 + $2}' "$dir.cpu" >"$dir.cpu_s"
}

run_case() {  # run_case NAME UNTIL "DEPTHS" KEYS...
  local name=$1 until=$2 depths=$3; shift 3
  local keys=("$@" "run.until_depth=$until") d=$OUT/$name
  mkdir -p "$d"
  echo
  echo "== $name: $*  (until depth $until, $PAIRS pairs)"
  local steps="" p
  for ((p = 1; p <= PAIRS; ++p)); do
    ours "$d/ours-active-$p" true "${keys[@]}"
    read -r real eff s ws < <($PY "$HERE/compare_lammps_stats.py" ours-rate "$d/ours-active-$p/summary.json")
    echo "$name ours-active $p $real $eff $s $ws $(cat "$d/ours-active-$p.cpu_s")" >>"$RES"
    if [[ -z $steps ]]; then
      steps=$s
      # LAMMPS input from this run's ground state and scene; the same number of steps
      $PY "$HERE/lammps_column.py" "$d/ours-active-1/run.h5" "$d/lammps" --steps "$steps" --trace --sample-every "$SAMPLE"
    fi
    [[ $s == "$steps" ]] || { echo "compare-lammps: step count changed between runs ($s vs $steps)" >&2; exit 3; }
    (cd "$d/lammps" && "$LMP" -in in.column -log "log.$p" -echo none -screen none)
    cp "$d/lammps/front.txt" "$d/lammps/front.$p.txt"
    read -r lrate lsteps lloop lcpu < <($PY "$HERE/compare_lammps_stats.py" lammps-rate "$d/lammps/log.$p" "$d/lammps/meta.txt")
    echo "$name lammps $p $lrate $lrate $lsteps $lloop $lcpu" >>"$RES"
    ours "$d/ours-full-$p" false "${keys[@]}"
    read -r freal feff fs fws < <($PY "$HERE/compare_lammps_stats.py" ours-rate "$d/ours-full-$p/summary.json")
    echo "$name ours-full $p $freal $feff $fs $fws $(cat "$d/ours-full-$p.cpu_s")" >>"$RES"
    printf '  pair %d: ours-active %.3e real / %.3e eff (%.2f s)   LAMMPS %.3e (%.2f s)   ours-full %.3e (%.2f s)\n' \
      "$p" "$real" "$eff" "$ws" "$lrate" "$lloop" "$freal" "$fws"
  done
  local tl to
  read -r -a tl < <($PY "$HERE/compare_lammps_stats.py" arrival-lammps "$d/lammps/front.1.txt" "$d/lammps/meta.txt" $depths)
  read -r -a to < <($PY "$HERE/compare_lammps_stats.py" arrival-ours "$d/ours-active-1/run.h5" $depths)
  local i=0
  for z in $depths; do echo "$name $z ${tl[$i]} ${to[$i]}" >>"$ARR"; i=$((i + 1)); done
}

[[ -z $ONLY || $ONLY == 1d ]] && run_case 1d 3050 "1000 3000" column.dimension=1 column.grains=10000
[[ -z $ONLY || $ONLY == 2d ]] && run_case 2d 1050 "300 1000" column.dimension=2 column.width=8 column.grains=2000
[[ -z $ONLY || $ONLY == 3d ]] && run_case 3d $((UNTIL3D + 20)) "$((UNTIL3D / 3)) $UNTIL3D" column.dimension=3 column.width=8 \
  column.breadth=8 column.grains=1000 'column.stacking="fcc"'

echo
echo "load after: $(uptime)"
$PY "$HERE/compare_lammps_stats.py" report "$RES" "$ARR"
