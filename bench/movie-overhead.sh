#!/bin/sh
# What a movie costs: the default 2D movie scene run with and without its MP4,
# alternately (A B A B …, PAIRS pairs, default 3), printing each wall time, the
# medians and the median ratio. The renderer draws and encodes on a worker
# thread (render/frame_pipeline.*), so on an idle 2-core machine the movie run
# should cost well under twice the plain run; on a loaded machine the worker
# competes for the same cores and the ratio rises.
#
#   bench/movie-overhead.sh [BUILD_DIR] [PAIRS]
set -eu
cd "$(dirname "$0")/.."
BIN=${1:-build}/grainpulse
PAIRS=${2:-3}
[ -x "$BIN" ] || { echo "movie-overhead: $BIN not found; build first (scripts/build.sh)" >&2; exit 2; }
SCENE=assets/scenes/2d_movie.toml
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT

wall() {  # wall seconds of one quiet run with the given extra arguments
  start=$(date +%s%N)
  "$BIN" run "$SCENE" --quiet --out "$OUT/run" "$@"
  echo "scale=3; ($(date +%s%N) - $start) / 1000000000" | bc
}

with="" without=""
i=0
while [ "$i" -lt "$PAIRS" ]; do
  a=$(wall)
  b=$(wall --set 'render.movie=""')
  echo "pair $((i + 1)): movie $a s, no movie $b s"
  with="$with $a" without="$without $b"
  i=$((i + 1))
done
/usr/bin/env python3 - "$with" "$without" "$(uptime)" <<'PY'
import statistics, sys
w = [float(x) for x in sys.argv[1].split()]
n = [float(x) for x in sys.argv[2].split()]
ratios = [a / b for a, b in zip(w, n)]
print(f"median wall: movie {statistics.median(w):.2f} s, no movie {statistics.median(n):.2f} s; "
      f"median ratio {statistics.median(ratios):.2f} (pairs: {', '.join(f'{r:.2f}' for r in ratios)})")
print("load:", sys.argv[3].strip())
PY
