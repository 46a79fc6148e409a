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
# The slowest numeric tests take a documented smaller size under the sanitizers
# (tests/sanitizer_sizes.hpp); MOMAV_TEST_SIZE=full runs them at the normal size.
export MOMAV_TEST_SIZE="${MOMAV_TEST_SIZE:-small}"
# The build runs the test binaries too (gtest test discovery), hence the exports above.
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DMOMAV_SANITIZE=address,undefined
targets=()
for t in ${MOMAV_SANITIZE_TARGETS:-}; do targets+=(--target "$t"); done
cmake --build "$build" -j "$jobs" "${targets[@]}"
# Open MPI (DesignCli.MpiTwoRanksEqualOneProcess runs `mpirun ... momav`): its
# libraries have no frame pointers and unload their plugins at MPI_Finalize, so
# with ASan's fast unwinder its leaks show one `<unknown module>` frame that no
# suppression can name. The ranks get the slow (DWARF) unwinder instead, whose
# stacks reach the Open MPI library frames that lsan.supp names. An mpirun
# wrapper first on PATH adds it for them only (the rest of the suite keeps the fast one).
if real_mpirun="$(command -v mpirun)"; then
  mkdir -p "$build/sanitizer-bin"
  cat >"$build/sanitizer-bin/mpirun" <<EOF
#!/bin/sh
# Written by scripts/sanitize.sh: $real_mpirun with ASan's slow unwinder for the ranks.
export ASAN_OPTIONS="\${ASAN_OPTIONS:+\$ASAN_OPTIONS:}fast_unwind_on_malloc=0"
exec "$real_mpirun" "\$@"
EOF
  chmod +x "$build/sanitizer-bin/mpirun"
  export PATH="$build/sanitizer-bin:$PATH"
fi
cd "$build"
start=$(date +%s)
status=0
ctest -j "$ctest_jobs" --output-on-failure -E '_NOT_BUILT$' "$@" || status=$?
echo "sanitize.sh: ctest took $(( $(date +%s) - start )) s, exit $status"
exit $status
