#!/usr/bin/env bash
# Builds the libFuzzer harnesses (clang, ASan + UBSan) into build-fuzz/ and runs each for a while
# (docs/testing.md). Usage: scripts/fuzz.sh [SECONDS=30] [harness ...]   (default: all six)
#                            scripts/fuzz.sh replay [harness ...]
# replay runs every committed corpus input once (the fuzz_<name>_corpus ctest cases) and fails on
# any finding: deterministic, so CI gates on it, and every past finding stays a regression case.
# Each harness starts from its committed corpus tests/fuzz/corpus/<name> (never written to) plus
# build-fuzz/corpus/<name> (where new inputs go) with tests/fuzz/<name>.dict. A crash, leak, hang
# (> 60 s wall time for one input, so a loaded machine does not fake one) or more than 2 GiB of memory writes build-fuzz/artifacts/<name>/ and
# fails the script. The last line per harness is libFuzzer's "Done N runs in S second(s)".
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
seconds="${1:-30}"; shift || true
replay=0
if [ "$seconds" = replay ]; then replay=1; fi
harnesses=("$@")
[ ${#harnesses[@]} -gt 0 ] || harnesses=(job_file points_csv tsplib urdf cache stl)
bash "$root/scripts/setup_fuzz.sh"
build="$root/build-fuzz"
if [ -z "${CMAKE_CXX_COMPILER_LAUNCHER:-}" ] && command -v ccache >/dev/null 2>&1; then
  export CMAKE_CXX_COMPILER_LAUNCHER=ccache CMAKE_C_COMPILER_LAUNCHER=ccache
  # Paths relative to the checkout: a clone elsewhere (script_standalone_clone) hits the same entries.
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$root}"
fi
CC=clang-14 CXX=clang++-14 cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DROBOTOUR_FUZZ=ON \
  -DROBOTOUR_BUILD_TESTS=OFF -DROBOTOUR_BUILD_BENCH=OFF >/dev/null
targets=()
for h in "${harnesses[@]}"; do targets+=(--target "fuzz_$h"); done
cmake --build "$build" -j "$(nproc 2>/dev/null || echo 2)" "${targets[@]}"
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
if [ $replay -eq 1 ]; then
  pattern="^fuzz_($(IFS='|'; echo "${harnesses[*]}"))_corpus\$"
  (cd "$build" && ctest --output-on-failure --no-tests=error -R "$pattern")
  exit $?
fi
status=0
for h in "${harnesses[@]}"; do
  mkdir -p "$build/corpus/$h" "$build/artifacts/$h"
  log="$build/fuzz_$h.log"
  echo "== fuzz_$h for ${seconds} s (log: $log)"
  if "$build/tests/fuzz/fuzz_$h" "$build/corpus/$h" "$root/tests/fuzz/corpus/$h" \
       -dict="$root/tests/fuzz/$h.dict" -max_total_time="$seconds" -timeout=60 -rss_limit_mb=2048 \
       -artifact_prefix="$build/artifacts/$h/" -print_final_stats=1 > "$log" 2>&1; then
    grep -E "^Done [0-9]+ runs" "$log" || tail -3 "$log"
  else
    status=1
    echo "fuzz_$h: FINDING (artifacts in $build/artifacts/$h/)"; grep -E "ERROR|SUMMARY|==[0-9]+==" "$log" | head -20
  fi
done
exit $status
