#!/bin/sh
# Builds the libFuzzer targets with clang into build-fuzz/ and runs each for
# SECONDS (default 60) on its seed corpus and regression inputs. A crash fails
# the run; the input that caused it is left in build-fuzz/crashes/NAME/ — fix
# the bug, then keep the input in tests/fuzz/NAME_regressions/. docs/reliability.md.
#
#   scripts/fuzz.sh [SECONDS]
set -eu
cd "$(dirname "$0")/.."
SECONDS_EACH=${1:-60}
. scripts/compiler-cache.sh
# shellcheck disable=SC2086
CC=clang CXX=clang++ cmake -S . -B build-fuzz $CACHE_LAUNCHER -DCMAKE_BUILD_TYPE=Release -DGRAINPULSE_FUZZ=ON -DGRAINPULSE_BENCH=OFF -DGRAINPULSE_WINDOW=OFF
NAMES="scene"
[ -f ui/script.cpp ] && NAMES="$NAMES ui_script"
TARGETS=""
for n in $NAMES; do TARGETS="$TARGETS fuzz_$n"; done
# shellcheck disable=SC2086
cmake --build build-fuzz -j"$(nproc)" --target $TARGETS
for n in $NAMES; do
  # New inputs go to the first corpus folder: a scratch copy, so the seeds stay as committed.
  WORK=build-fuzz/corpus/$n
  mkdir -p "$WORK" "build-fuzz/crashes/$n"
  echo "fuzz: $n for ${SECONDS_EACH} s"
  "build-fuzz/tests/fuzz/fuzz_$n" -max_total_time="$SECONDS_EACH" -print_final_stats=1 \
    -artifact_prefix="build-fuzz/crashes/$n/" "$WORK" "tests/fuzz/${n}_corpus" "tests/fuzz/${n}_regressions"
done
