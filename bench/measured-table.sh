#!/bin/sh
# The README's "Measured" table (and command 1's printed summary), regenerated: the default scene and
# three asset scenes, one run each, printing slope (fit range), c/c0 at 100 / 300 / 1000 / 3000, the
# largest energy error and the wall time from each summary.json, as table rows.
#
#   bench/measured-table.sh [BUILD_DIR]
set -eu
cd "$(dirname "$0")/.."
BIN=${1:-build}/grainpulse
[ -x "$BIN" ] || { echo "no $BIN: build first (scripts/build.sh)" >&2; exit 2; }
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
row() {  # row LABEL [SCENE]
  label=$1; shift
  "$BIN" run "$@" --quiet --out "$OUT/run"
  /usr/bin/python3 - "$label" "$OUT/run/summary.json" <<'PY'
import json, sys
label, path = sys.argv[1:]
j = json.load(open(path))
ratio = {round(r["depth"]): r["ratio"] for r in j["c_table"]}
cs = " / ".join(f"{ratio[z]:.4f}" if z in ratio and ratio[z] is not None else "—" for z in (100, 300, 1000, 3000))
lo, hi = j["fit_range"]
print(f"| {label} | {j['slope']:.4f} ({lo:.0f}–{hi:.0f}) | {j['slope_predicted']:.4g} | {cs} | "
      f"{j['energy_drift_rel_max']:.2g} | {j['wall_s']:.2f} s |")
PY
}
echo "| scene | slope (fit range) | predicted | c/c0 at 100 / 300 / 1000 / 3000 | energy error (max) | wall |"
echo "|---|---|---|---|---|---|"
row "1D n = 5/2, v = 0.01 (default)"
row "\`1d_n6_weak.toml\` (a = 1e8)" assets/scenes/1d_n6_weak.toml
row "\`1d_hertz_strong.toml\` (v = 0.5, a shock)" assets/scenes/1d_hertz_strong.toml
row "\`2d_hertz_weak.toml\` (W = 8, H = 2000)" assets/scenes/2d_hertz_weak.toml
