#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz (clang, ASan + UBSan, its own
# build directory, -DMOMAV_FUZZ=ON) and runs each for SECONDS (default 60).
# Prints executions and findings per target; exit 1 when anything was found,
# 77 when clang or its libFuzzer runtime is missing (ctest: skipped).
#   scripts/fuzz.sh [SECONDS] [TARGET...]      e.g. scripts/fuzz.sh 600 natnet_frame
# Environment: MOMAV_FUZZ_BUILD_DIR (default build-fuzz), MOMAV_FUZZ_JOBS
# (build jobs, default 2), MOMAV_FUZZ_RUNS (stop a target after this many
# executions, default unlimited), MOMAV_FUZZ_NO_BUILD=1 (run the targets as built,
# e.g. while a build of the tree is under way). A target's `// fuzz-args:` line adds libFuzzer
# options for it (e.g. -max_len). Findings land in $BUILD/findings/<target>/,
# the grown corpus in $BUILD/corpus/<target>/ (seeds: tests/fuzz/corpus/<target>/).
# docs/reliability.md.
set -uo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
seconds="${1:-60}"
shift || true
build="${MOMAV_FUZZ_BUILD_DIR:-$root/build-fuzz}"
cc="${MOMAV_FUZZ_CC:-clang}" cxx="${MOMAV_FUZZ_CXX:-clang++}"

if ! [[ "$seconds" =~ ^[0-9]+$ ]] || [ "$seconds" -lt 1 ]; then
  echo "fuzz.sh: SECONDS must be a positive integer, got '$seconds'" >&2
  exit 2
fi
if ! command -v "$cxx" >/dev/null 2>&1; then
  echo "fuzz.sh: $cxx not found (install clang libclang-rt-14-dev llvm): skipped" >&2
  exit 77
fi
mkdir -p "$build"
probe="$build/probe"
printf 'extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }\n' >"$probe.cpp"
if ! "$cxx" -fsanitize=fuzzer,address,undefined "$probe.cpp" -o "$probe" >/dev/null 2>&1; then
  echo "fuzz.sh: $cxx cannot link libFuzzer (install libclang-rt-14-dev): skipped" >&2
  exit 77
fi

if [ "${MOMAV_FUZZ_NO_BUILD:-0}" = 1 ]; then
  echo "fuzz.sh: MOMAV_FUZZ_NO_BUILD=1: running the targets already built in $build" >&2
else
echo "fuzz.sh: building the fuzz targets in $build" >&2
# Configured once; later builds re-run CMake themselves when a CMakeLists changed.
[ -f "$build/CMakeCache.txt" ] || CC="$cc" CXX="$cxx" cmake -S "$root" -B "$build" -DMOMAV_FUZZ=ON -DCMAKE_BUILD_TYPE=Fuzz \
  -DCMAKE_CXX_FLAGS_FUZZ="-O2 -g" -DCMAKE_C_FLAGS_FUZZ="-O2 -g" >"$build/configure.log" 2>&1 ||
  { cat "$build/configure.log" >&2; echo "fuzz.sh: configure failed" >&2; exit 1; }
cmake --build "$build" --target fuzz_targets -j "${MOMAV_FUZZ_JOBS:-2}" >"$build/build.log" 2>&1 ||
  { tail -50 "$build/build.log" >&2; echo "fuzz.sh: build failed" >&2; exit 1; }
fi

targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  for exe in "$build"/fuzz/fuzz_*; do [ -x "$exe" ] && targets+=("${exe##*/fuzz_}"); done
fi
[ ${#targets[@]} -gt 0 ] || { echo "fuzz.sh: no fuzz targets built" >&2; exit 1; }

# Cheaper ASan bookkeeping (docs/reliability.md, "Throughput"): no allocation
# stacks in reports (reproduce a finding with `build-fuzz/fuzz/fuzz_<name> FILE`
# to get them) and a 32 MB instead of 256 MB quarantine of freed memory (still
# hundreds of inputs' worth). Every check stays on, leak detection included.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:malloc_context_size=0:quarantine_size_mb=32}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
total_findings=0
printf '%-22s %12s %10s %8s %11s %9s  %s\n' target executions exec/s cpu_s exec/cpu_s findings result
for t in "${targets[@]}"; do
  exe="$build/fuzz/fuzz_$t"
  if [ ! -x "$exe" ]; then echo "fuzz.sh: no target '$t'" >&2; total_findings=$((total_findings + 1)); continue; fi
  work="$build/corpus/$t" found="$build/findings/$t" log="$build/logs/$t.log"
  mkdir -p "$work" "$build/logs"
  rm -rf "$found" && mkdir -p "$found"
  args=(-max_total_time="$seconds" -print_final_stats=1 -timeout=10 -rss_limit_mb=2048
        -artifact_prefix="$found/" -close_fd_mask=1)
  [ -n "${MOMAV_FUZZ_RUNS:-}" ] && args+=(-runs="$MOMAV_FUZZ_RUNS")
  # Per-target libFuzzer options from the target's `// fuzz-args:` line (e.g. -max_len).
  read -r -a extra <<<"$(sed -n 's|^// fuzz-args:||p' "$root/tests/fuzz/fuzz_$t.cpp" 2>/dev/null)"
  args+=("${extra[@]}")
  [ -f "$root/tests/fuzz/dict/$t.dict" ] && args+=(-dict="$root/tests/fuzz/dict/$t.dict")
  seeds=()
  [ -d "$root/tests/fuzz/corpus/$t" ] && seeds=("$root/tests/fuzz/corpus/$t")
  start=$(date +%s)
  # CPU seconds (user + sys) besides the wall time: on a shared machine exec/s
  # mostly measures the share of a core the run got, exec/cpu_s the target's cost.
  TIMEFORMAT='%U %S'
  { time "$exe" "${args[@]}" "$work" "${seeds[@]}" >"$log" 2>&1; } 2>"$log.cpu"
  rc=$?
  elapsed=$(( $(date +%s) - start ))
  cpu=$(awk '{printf "%.1f", $1 + $2}' "$log.cpu")
  execs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$log" | tail -1 | awk '{print $2}')
  [ -n "$execs" ] || execs=$(grep -oE '^#[0-9]+' "$log" | tail -1 | tr -d '#')
  execs=${execs:-0}
  n=$(find "$found" -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \) | wc -l)
  if [ "$rc" -ne 0 ] && [ "$n" -eq 0 ]; then n=1; fi
  result=ok
  if [ "$n" -gt 0 ]; then
    result="FINDING (log $log)"
    grep -m3 -E 'ERROR: |FUZZ FINDING|runtime error' "$log" | sed 's/^/    /' >&2
  fi
  per_cpu=$(awk -v e="$execs" -v c="$cpu" 'BEGIN {printf "%d", (c > 0 ? e / c : 0)}')
  printf '%-22s %12s %10s %8s %11s %9s  %s\n' "$t" "$execs" "$(( execs / (elapsed > 0 ? elapsed : 1) ))" "$cpu" "$per_cpu" "$n" "$result"
  total_findings=$((total_findings + n))
done
[ "$total_findings" -eq 0 ] || { echo "fuzz.sh: $total_findings finding(s)" >&2; exit 1; }
