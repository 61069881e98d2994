#!/bin/sh
# Issue 16 D5, a few rows only: the faintest single-grain inclusion (radius 0) that `grainpulse sound` still
# finds in the raw surface signal alone, by depth and mass ratio, with the depth error of what it finds and
# the cost. One `sound` per case (its own reference run inside); prints one table row per case:
#   dimension depth mass_ratio | raw: detected, depth error % | difference: detected, depth error % | wall s
# The difference method is the exact one (it has no noise but round-off); the raw method's limit is where
# its echo sinks into the direct signal's detrended tail (analysis/echo.hpp says how the floor is measured).
#
#   bench/buried-limits.sh [BUILD_DIR] [DIMENSION] [DEPTHS] [MASS_RATIOS]
set -eu
cd "$(dirname "$0")/.."
BUILD=${1:-build}
DIM=${2:-1}
DEPTHS=${3:-"200 1000 3000"}
RATIOS=${4:-"1.001 1.01 1.1 0.99 0.9"}
[ -x "$BUILD/grainpulse" ] || { echo "buried-limits: $BUILD/grainpulse not found; build first" >&2; exit 2; }
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
printf '%-3s %-6s %-7s | %-8s %-9s | %-8s %-9s | %s\n' dim depth mu raw err_% diff err_% wall_s
for D in $DEPTHS; do
  H=$(( D * 29 / 10 + 60 ))
  for MU in $RATIOS; do
    "$BUILD/grainpulse" sound --quiet --out "$OUT/s" --set column.dimension="$DIM" --set column.width=8 \
      --set column.grains="$H" --set inclusion[1].depth="$D" --set inclusion[1].mass_ratio="$MU"
    python3 - "$OUT/s/sounding.json" "$DIM" "$D" "$MU" <<'PY'
import json, sys
j = json.load(open(sys.argv[1])); e = j["inclusions"][0]
def cell(m):
    x = e[m]
    err = x.get("depth_error_rel")
    return "%-8s %-9s" % (x["detected"], "%+.2f" % (100 * err) if err is not None else "-")
print("%-3s %-6s %-7s | %s | %s | %.2f" % (sys.argv[2], sys.argv[3], sys.argv[4], cell("raw"), cell("difference"), j["cost"]["wall_s"]))
PY
  done
done
