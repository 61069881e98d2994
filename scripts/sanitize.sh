#!/bin/sh
# Builds build-asan/ with AddressSanitizer + UndefinedBehaviorSanitizer
# (GRAINPULSE_SANITIZE, at -O1 to keep the build short) and runs the unit
# tests under it. Any sanitizer report fails the run. docs/reliability.md.
#
#   scripts/sanitize.sh [EXTRA CTEST ARGS...]
set -eu
cd "$(dirname "$0")/.."
. scripts/compiler-cache.sh
# shellcheck disable=SC2086
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo $CACHE_LAUNCHER \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1" \
  -DGRAINPULSE_SANITIZE=ON -DGRAINPULSE_BENCH=OFF -DGRAINPULSE_WINDOW=OFF
cmake --build build-asan -j"$(nproc)"
export ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1:check_initialization_order=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# Leaks inside system libraries (HDF5, Mesa, fontconfig), each explained in the file.
export LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp"
# Long physics runs add nothing a short run does not already exercise under the
# sanitizers, and at ASan speed they would cost minutes: excluded by name. The
# names are the ctest names, "<module>:<test case>" (catch_discover_tests'
# TEST_PREFIX "core: " loses its trailing space on the way, so " ?" takes either):
#   core:1D weak pulse, n = 5/2 and n = 6; core:2D weak pulse (W = 8), n = 5/2 and
#   n = 6; core:3D weak pulse (4 x 4 x 400, both stackings); numerics:Matrix 3D (seven 3D runs;
#   the 3D kernel stays covered by the short 3D tests: rest state, resume, defects); core:Strong pulse ...; numerics:The compacted lattice is linearly
#   unstable ... (a dense eigensolve of the whole lattice); impure:Void prefactor ...; buried: the 2D
#   soundings, the clutter seeds and the 1D depth-3000 sounding (the 1D depth-200/1000 soundings, the
#   pristine column and the thick layer stay in)
# Check what is left out with  ctest --test-dir build-asan -N -R "$SLOW".
SLOW='^(core: ?((1D|2D|3D) weak pulse|Strong pulse)|numerics: ?(The compacted lattice is linearly unstable|Matrix 3D)|impure: ?Void prefactor|impure: ?figures --quick|buried: ?(2D columns with random voids|2D \(W = 8\): an inclusion at depth|1D: an inclusion at depth 3000))'
# A pattern that matches nothing (the tests were renamed) would silently run everything: refuse.
excluded=$(ctest --test-dir build-asan -N -R "$SLOW" | grep -c 'Test *#' || true)
if [ "$excluded" -eq 0 ]; then
  echo "sanitize.sh: the slow-test pattern matches no test; update SLOW to the names ctest -N lists" >&2
  exit 1
fi
echo "sanitize.sh: leaving out $excluded long physics tests:"
ctest --test-dir build-asan -N -R "$SLOW" | grep 'Test *#' | sed 's/^ *Test *#[0-9]*: /  /'
ctest --test-dir build-asan --output-on-failure -j"$(nproc)" -E "$SLOW" "$@"
