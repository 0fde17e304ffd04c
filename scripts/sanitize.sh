#!/usr/bin/env bash
# Builds robotour with sanitizers and runs the tests under them (docs/testing.md):
#   asan  AddressSanitizer + UndefinedBehaviorSanitizer into build-asan/, the whole ctest suite
#   tsan  ThreadSanitizer into build-tsan/, the multi-threaded tests (scheduler, cache, GA, end to end)
# Usage: scripts/sanitize.sh [asan|tsan|all] [extra ctest arguments, e.g. -R Ga]
# ROBOTOUR_ASAN_TESTS / ROBOTOUR_TSAN_TESTS override the ctest -R pattern of each, and
# ROBOTOUR_ASAN_TARGETS / ROBOTOUR_TSAN_TARGETS build only those targets (CI's reduced set).
# A finding fails the run: every sanitizer report of every process (test programs and the robotour
# runs inside the scripted tests, whose stderr those scripts may swallow or whose exit code they
# may expect to be non-zero) is written to build-NAME/sanitizer-reports/, printed at the end, and
# any report is a failure even if ctest passed. A hung test is killed by ctest's per-test TIMEOUT.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
which="${1:-all}"; shift || true
jobs="$(nproc 2>/dev/null || echo 2)"
if [ -z "${CMAKE_CXX_COMPILER_LAUNCHER:-}" ] && command -v ccache >/dev/null 2>&1; then
  export CMAKE_CXX_COMPILER_LAUNCHER=ccache CMAKE_C_COMPILER_LAUNCHER=ccache
  # Paths relative to the checkout: a clone elsewhere (script_standalone_clone) hits the same entries.
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$root}"
fi
supp="$root/tests/sanitizers"

build_and_test() {  # name sanitizers test-pattern "targets" [ctest args]
  local name="$1" sanitizers="$2" pattern="$3" target_list="$4"; shift 4
  local dir="$root/build-$name" start=$SECONDS
  local reports="$dir/sanitizer-reports" extra=()
  echo "== $name: -fsanitize=$sanitizers into $dir"
  if [ "$sanitizers" = thread ] && [ "${ROBOTOUR_TSAN_SYSTEM_TBB:-0}" != 1 ]; then
    # TSan sees TBB's spawn/join synchronisation only in a TSan-built TBB (docs/testing.md);
    # it is kept in the build folder, so only the first run of a folder builds it.
    # ROBOTOUR_TSAN_SYSTEM_TBB=1 links Debian's uninstrumented TBB instead: only for tests that
    # run no parallel_for (CI's fallback when the source package cannot be fetched).
    bash "$root/scripts/build_tsan_tbb.sh" "$dir/tbb-tsan"
    extra=(-DTBB_DIR="$dir/tbb-tsan/lib/cmake/TBB")
  fi
  # No -Werror here: the instrumentation makes GCC 12 report false -Wmaybe-uninitialized (seen
  # under TSan in engine/cli/cmd_run.cpp); warnings are the Release build's job (scripts/test.sh).
  cmake -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE=Release -DROBOTOUR_WERROR=OFF \
        -DROBOTOUR_SANITIZE="$sanitizers" -DROBOTOUR_BUILD_BENCH=OFF "${extra[@]}" >/dev/null
  local targets=()
  for t in $target_list; do targets+=(--target "$t"); done
  rm -rf "$reports"; mkdir -p "$reports"
  # log_path: one file per reporting process (prefix.PID), so no report is lost in a swallowed stderr.
  local log="log_path=$reports/$name:log_exe_name=1"
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:halt_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1:$log"
  export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
  export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:$log"
  export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$supp/tsan.supp:report_signal_unsafe=0:$log"
  cmake --build "$dir" -j "$jobs" "${targets[@]}"
  echo "== $name: built in $((SECONDS - start)) s"
  local filter=() status=0 test_start=$SECONDS
  [ -n "$pattern" ] && filter=(-R "$pattern")
  (cd "$dir" && ctest --output-on-failure --no-tests=error -j "$jobs" "${filter[@]}" "$@") || status=1
  echo "== $name: tests ran in $((SECONDS - test_start)) s"
  if [ -n "$(ls -A "$reports")" ]; then
    status=1
    for f in "$reports"/*; do echo "== $name: sanitizer report $f"; cat "$f"; done
  fi
  if [ $status -ne 0 ]; then echo "== $name: FAILED after $((SECONDS - start)) s"; return 1; fi
  echo "== $name: passed with no sanitizer report in $((SECONDS - start)) s"
}

case "$which" in
  asan|all) build_and_test asan address,undefined "${ROBOTOUR_ASAN_TESTS:-}" "${ROBOTOUR_ASAN_TARGETS:-}" "$@" ;;&
  tsan|all) build_and_test tsan thread \
              "${ROBOTOUR_TSAN_TESTS:-^(TransferCache|TransferMatrixSparse|Ga|GaParts|EngineE2E|SparseE2E|InspectCommand)\.|^script_resume|^tsan_}" \
              "${ROBOTOUR_TSAN_TARGETS:-robotour test_transfer_cache test_inspect_command test_ga test_engine_e2e test_transfer_matrix_sparse test_sparse_e2e tsan_tbb_probe}" "$@" ;;&
  asan|tsan|all) ;;
  *) echo "usage: $0 [asan|tsan|all] [ctest args]" >&2; exit 2 ;;
esac
