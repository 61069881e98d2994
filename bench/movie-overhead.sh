#!/bin/sh
# What a movie costs: a scene (default: the default 2D movie scene) run with and
# without its MP4, alternately (A B A B …, PAIRS pairs, default 3), printing each
# run's wall and CPU (user + system) seconds, the medians and the median ratios.
#
# The stepper, the drawing thread and the encoding thread share the cores, so
# on an idle 2-core machine the wall ratio approaches max(1, CPU with movie /
# (2 × wall without)); on a busy machine the threads wait for cores and the
# wall ratio rises while the CPU ratio stays put — read both.
#
#   bench/movie-overhead.sh [BUILD_DIR] [PAIRS] [SCENE] [--set key=value …]
set -eu
cd "$(dirname "$0")/.."
BIN=${1:-build}/grainpulse
PAIRS=${2:-3}
SCENE=${3:-assets/scenes/2d_movie.toml}
[ $# -ge 3 ] && shift 3 || shift $#
[ -x "$BIN" ] || { echo "movie-overhead: $BIN not found; build first (scripts/build.sh)" >&2; exit 2; }
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT

run() {  # prints "wall cpu" of one quiet run with the given extra arguments
  /usr/bin/time -f "%e %U %S" -o "$OUT/time" "$BIN" run "$SCENE" --quiet --out "$OUT/run" "$@"
  awk '{printf "%.3f %.3f\n", $1, $2 + $3}' "$OUT/time"
}

echo "scene $SCENE; load before: $(uptime)"
rows=""
i=0
while [ "$i" -lt "$PAIRS" ]; do
  a=$(run "$@" --set render.movie=\"pulse.mp4\")
  size=$(stat -c %s "$OUT/run/pulse.mp4")
  b=$(run "$@" --set 'render.movie=""' --set 'render.frames=""')
  echo "pair $((i + 1)): movie wall/cpu $a s ($size bytes), no movie $b s"
  rows="$rows$a $b;"
  i=$((i + 1))
done
/usr/bin/python3 - "$rows" "$(uptime)" <<'PY'
import statistics, sys
pairs = [[float(x) for x in r.split()] for r in sys.argv[1].split(";") if r.strip()]
med = lambda xs: statistics.median(xs)
wall = [a / c for a, _, c, _ in pairs]
cpu = [b / d for _, b, _, d in pairs]
print(f"median wall: movie {med([p[0] for p in pairs]):.2f} s, no movie {med([p[2] for p in pairs]):.2f} s; "
      f"median wall ratio {med(wall):.2f} (pairs: {', '.join(f'{r:.2f}' for r in wall)})")
print(f"median CPU: movie {med([p[1] for p in pairs]):.2f} s, no movie {med([p[3] for p in pairs]):.2f} s; "
      f"median CPU ratio {med(cpu):.2f}; 2-core bound on the wall ratio "
      f"{med([max(1.0, p[1] / (2 * p[2])) for p in pairs]):.2f}")
print("load after:", sys.argv[2].strip())
PY
