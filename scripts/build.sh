#!/bin/sh
# Configures and builds grainpulse into build/ (Release).
set -eu
cd "$(dirname "$0")/.."
. scripts/compiler-cache.sh
# shellcheck disable=SC2086
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release $CACHE_LAUNCHER
cmake --build build -j"$(nproc)"
