#!/bin/sh
# What pictures cost: a scene (default: the default 2D movie scene) run with its
# MP4, with PNG frames instead, and with neither, in turn (movie, frames, none;
# ROUNDS rounds, default 3), printing each run's wall and CPU (user + system)
# seconds, the medians and the median ratios to the run without pictures
# (ratios taken within a round, so a load that changes between rounds cancels).
#
# The stepper, the drawing thread and the encoding thread(s) share the cores,
# so on an idle 2-core machine the wall ratio approaches max(1, CPU with
# pictures / (2 × CPU without)) — the run without pictures is one busy thread,
# so its CPU time is its wall time on an idle machine. On a busy machine the
# threads wait for cores and the wall ratio rises while the CPU ratio and that
# bound stay put — read all three.
#
#   bench/movie-overhead.sh [BUILD_DIR] [ROUNDS] [SCENE] [--set key=value …]
#   bench/movie-overhead.sh build 5 assets/scenes/2d_hertz_weak.toml   # the README's frames row
set -eu
cd "$(dirname "$0")/.."
BIN=${1:-build}/grainpulse
ROUNDS=${2:-3}
SCENE=${3:-assets/scenes/2d_movie.toml}
[ $# -ge 3 ] && shift 3 || shift $#
[ -x "$BIN" ] || { echo "movie-overhead: $BIN not found; build first (scripts/build.sh)" >&2; exit 2; }
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT

run() {  # prints "wall cpu" of one quiet run with the given extra arguments
  rm -rf "$OUT/run"
  /usr/bin/time -f "%e %U %S" -o "$OUT/time" "$BIN" run "$SCENE" --quiet --out "$OUT/run" "$@"
  awk '{printf "%.3f %.3f\n", $1, $2 + $3}' "$OUT/time"
}

echo "scene $SCENE; load before: $(uptime)"
rows=""
i=0
while [ "$i" -lt "$ROUNDS" ]; do
  m=$(run "$@" --set 'render.frames=""' --set render.movie=\"pulse.mp4\")
  msize=$(stat -c %s "$OUT/run/pulse.mp4")
  f=$(run "$@" --set 'render.movie=""' --set render.frames=\"frames\")
  nframes=$(ls "$OUT/run/frames" | wc -l)
  fsize=$(du -sb "$OUT/run/frames" | cut -f1)
  n=$(run "$@" --set 'render.movie=""' --set 'render.frames=""')
  echo "round $((i + 1)): movie wall/cpu $m s ($msize bytes); frames $f s ($nframes PNGs, $fsize bytes); none $n s"
  rows="$rows$m $f $n;"
  i=$((i + 1))
done
/usr/bin/python3 - "$rows" "$(uptime)" <<'PY'
import statistics, sys
rounds = [[float(x) for x in r.split()] for r in sys.argv[1].split(";") if r.strip()]
med = statistics.median
none_wall, none_cpu = [r[4] for r in rounds], [r[5] for r in rounds]
print(f"median without pictures: wall {med(none_wall):.2f} s, CPU {med(none_cpu):.2f} s")
for name, k in (("movie", 0), ("frames", 2)):
    wall = [r[k] / r[4] for r in rounds]
    cpu = [r[k + 1] / r[5] for r in rounds]
    bound = [max(1.0, r[k + 1] / (2 * r[5])) for r in rounds]
    print(f"{name}: median wall {med([r[k] for r in rounds]):.2f} s, CPU {med([r[k + 1] for r in rounds]):.2f} s; "
          f"median wall ratio {med(wall):.2f} (rounds: {', '.join(f'{x:.2f}' for x in wall)}), "
          f"CPU ratio {med(cpu):.2f}, 2-core bound on the wall ratio {med(bound):.2f}")
print("load after:", sys.argv[2].strip())
PY
