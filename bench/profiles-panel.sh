#!/bin/sh
# What the profiles panel costs a frame: one stored run per kind (1D chain of 2000
# grains; 2D, W = 8, 1000 rows), re-drawn by `grainpulse render --frames` with the
# default panels and with "profiles" added, in turn (ROUNDS rounds, default 5).
# Prints the render milliseconds per frame `grainpulse render` reports (drawing:
# draw list + rasterise + read back; PNG encoding runs on other threads and is
# left out), their medians, and the median of the per-round ratios (taken within a
# round, so a load that changes between rounds cancels).
#
#   bench/profiles-panel.sh [BUILD_DIR] [ROUNDS]
set -eu
cd "$(dirname "$0")/.."
BIN=${1:-build}/grainpulse
ROUNDS=${2:-5}
[ -x "$BIN" ] || { echo "profiles-panel: $BIN not found; build first (scripts/build.sh)" >&2; exit 2; }
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT

"$BIN" run --quiet --out "$OUT/1d" --set column.grains=2000 --set render.snapshots=true --set render.frame_count=60
"$BIN" run --quiet --out "$OUT/2d" --set column.dimension=2 --set column.grains=1000 --set render.snapshots=true \
  --set render.frame_count=60
PROFILES='render.panels=["overview","window","closeup","profiles","colour_bar"]'

ms() {  # render ms/frame of one re-render of run $1 with the extra arguments
  k=$1
  shift
  rm -rf "$OUT/f"
  "$BIN" render "$OUT/$k/run.h5" --frames "$OUT/f" "$@" | sed -n 's/.*(render \([0-9.]*\) ms\/frame.*/\1/p'
}

echo "load before: $(uptime)"
rows=""
i=0
while [ "$i" -lt "$ROUNDS" ]; do
  a=$(ms 1d); b=$(ms 1d --set "$PROFILES"); c=$(ms 2d); d=$(ms 2d --set "$PROFILES")
  echo "round $((i + 1)): 1D $a → $b ms/frame with profiles; 2D $c → $d ms/frame"
  rows="$rows$a $b $c $d;"
  i=$((i + 1))
done
/usr/bin/python3 - "$rows" "$(uptime)" <<'PY'
import statistics, sys
rounds = [[float(x) for x in r.split()] for r in sys.argv[1].split(";") if r.strip()]
med = statistics.median
for name, k in (("1D, 2000 grains", 0), ("2D, 8 x 1000", 2)):
    ratio = [r[k + 1] / r[k] for r in rounds]
    print(f"{name}: median {med([r[k] for r in rounds]):.2f} ms/frame default panels, "
          f"{med([r[k + 1] for r in rounds]):.2f} with profiles; median ratio {med(ratio):.3f} "
          f"(rounds: {', '.join(f'{x:.3f}' for x in ratio)})")
print("load after:", sys.argv[2].strip())
PY
