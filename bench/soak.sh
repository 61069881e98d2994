#!/bin/sh
# Soak: the default 2D movie scene at full resolution (1280×720), run to the
# bottom of its column, with the process's resident memory sampled twice a
# second. Memory must stay flat: a leak per frame shows as a positive slope of
# RSS against frames written.
#
#   bench/soak.sh [BUILD_DIR] [OUT_DIR]         (defaults: build, out/soak)
#
# Prints peak RSS (VmHWM), RSS at quarters of the run, and the least-squares
# slope of RSS over the second half of the run in kB per movie frame. Without
# a renderer in the build it soaks the simulation alone and says so.
set -eu
cd "$(dirname "$0")/.."
BUILD=${1:-build}
OUT=${2:-out/soak}
BIN="$BUILD/grainpulse"
[ -x "$BIN" ] || { echo "soak: $BIN not found; build first (scripts/build.sh)" >&2; exit 2; }
SCENE=assets/scenes/2d_movie.toml
[ -f "$SCENE" ] || SCENE=assets/scenes/2d_hertz_weak.toml
rm -rf "$OUT"
mkdir -p "$OUT"

# "To the bottom": the front runs to within 8 rows of the fixed bottom row (the
# tracker cannot resolve the last few rows, where the pulse reflects).
ROWS=$(sed -n 's/^grains *= *\([0-9]*\).*/\1/p' "$SCENE" | head -1)
DEPTH=$((ROWS - 10))
set -- run "$SCENE" --quiet --out "$OUT" --set run.until_depth=$DEPTH --set analysis.fit_to=$((DEPTH * 8 / 10)) \
  --set render.size=[1280,720]
MOVIE=yes
if ! "$BIN" run --help 2>/dev/null | grep -q -- "--movie" || \
   "$BIN" run "$SCENE" --quiet --out "$OUT/probe" --set column.grains=20 --set run.until_depth=5 \
     --set analysis.fit_from=1 --set analysis.fit_to=4 --set render.movie=probe.mp4 2>&1 | grep -q "no renderer"; then
  MOVIE=no
  set -- "$@" --set 'render.movie=""'
  echo "soak: this build has no renderer: soaking the simulation without a movie"
fi
rm -rf "$OUT/probe"

SAMPLES="$OUT/rss.tsv"
START=$(date +%s%N)
"$BIN" "$@" &
PID=$!
: > "$SAMPLES"
while kill -0 "$PID" 2>/dev/null; do
  if [ -r "/proc/$PID/status" ]; then
    MS=$((($(date +%s%N) - START) / 1000000))
    RSS=$(awk '/^VmRSS:/ {print $2}' "/proc/$PID/status" 2>/dev/null || true)
    HWM=$(awk '/^VmHWM:/ {print $2}' "/proc/$PID/status" 2>/dev/null || true)
    [ -n "$RSS" ] && printf '%s.%03d\t%s\t%s\n' $((MS / 1000)) $((MS % 1000)) "$RSS" "$HWM" >> "$SAMPLES"
  fi
  sleep 0.5
done
wait "$PID" && RC=0 || RC=$?
MS=$((($(date +%s%N) - START) / 1000000))
WALL=$((MS / 1000)).$((MS % 1000 / 100))
[ "$RC" -eq 0 ] || { echo "soak: grainpulse exited with $RC" >&2; exit 1; }

FRAMES=$(python3 -c "import json;j=json.load(open('$OUT/summary.json'));print(sum(o['frames'] for o in j.get('outputs',[])))")
python3 - "$SAMPLES" "$FRAMES" "$WALL" "$MOVIE" "$OUT/summary.json" <<'PY'
import json, sys
path, frames, wall, movie, summary = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), sys.argv[4], sys.argv[5]
rows = [tuple(map(float, l.split("\t"))) for l in open(path) if l.strip()]
if len(rows) < 4:
    sys.exit("soak: too few RSS samples (run too short?)")
t = [r[0] for r in rows]; rss = [r[1] / 1024 for r in rows]; peak = max(r[2] for r in rows) / 1024
j = json.load(open(summary))
print(f"soak: {j['status']}, {j['rows']} rows x {j['width']}, front depth {j['front_depth']:.0f}, "
      f"{j['steps']} steps, {wall:.1f} s wall, movie: {movie} ({frames} frames)")
print(f"peak RSS (VmHWM): {peak:.1f} MB")
for q in (0.25, 0.5, 0.75, 1.0):
    i = min(len(rss) - 1, int(q * (len(rss) - 1)))
    print(f"  RSS at {int(q * 100):3d}% of the run (t = {t[i]:6.1f} s): {rss[i]:.1f} MB")
# Slope over the second half: memory per unit time, converted to per frame.
h = [(a, b) for a, b in zip(t, rss) if a >= t[-1] / 2]
n = len(h); mt = sum(a for a, _ in h) / n; mr = sum(b for _, b in h) / n
var = sum((a - mt) ** 2 for a, _ in h)
slope = sum((a - mt) * (b - mr) for a, b in h) / var if var > 0 else 0.0  # MB per second
per_frame = slope * 1024 * t[-1] / frames if frames else float("nan")
print(f"RSS slope over the second half: {slope * 1024:.1f} kB/s" +
      (f" = {per_frame:.2f} kB per frame" if frames else ""))
PY
