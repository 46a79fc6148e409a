#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer
# (docs/reliability.md): its own build directory, -DMOMAV_SANITIZE=address,undefined,
# then ctest. Leaks and reports inside third-party libraries are silenced only by
# the targeted suppressions in tests/sanitizers/ (each says why).
#   scripts/sanitize.sh [CTEST ARGS...]        e.g. scripts/sanitize.sh -R Airframe
# Environment: MOMAV_SANITIZE_BUILD_DIR (default build-sanitize), MOMAV_SANITIZE_JOBS (build jobs,
# default 2), MOMAV_SANITIZE_CTEST_JOBS (default 2), MOMAV_SANITIZE_TARGETS (build only these
# targets, e.g. "test_io test_hardware"; ctest then skips the tests of the others),
# CC/CXX (default gcc).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${MOMAV_SANITIZE_BUILD_DIR:-$root/build-sanitize}"
jobs="${MOMAV_SANITIZE_JOBS:-2}"
ctest_jobs="${MOMAV_SANITIZE_CTEST_JOBS:-2}"
sup="$root/tests/sanitizers"
export ASAN_OPTIONS="detect_leaks=1:detect_stack_use_after_return=0:check_initialization_order=1:strict_init_order=1"
export LSAN_OPTIONS="suppressions=$sup/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="suppressions=$sup/ubsan.supp:print_stacktrace=1:halt_on_error=1"
# The build runs the test binaries too (gtest test discovery), hence the exports above.
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DMOMAV_SANITIZE=address,undefined
targets=()
for t in ${MOMAV_SANITIZE_TARGETS:-}; do targets+=(--target "$t"); done
cmake --build "$build" -j "$jobs" "${targets[@]}"
cd "$build"
start=$(date +%s)
status=0
ctest -j "$ctest_jobs" --output-on-failure -E '_NOT_BUILT$' "$@" || status=$?
echo "sanitize.sh: ctest took $(( $(date +%s) - start )) s, exit $status"
exit $status
