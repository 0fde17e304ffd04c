#!/usr/bin/env bash
# Configures and builds robotour (Release) into build/ (or $ROBOTOUR_BUILD_DIR). Extra arguments go
# to cmake's configure; ROBOTOUR_TARGETS="robotour ..." builds only those targets (default: all).
# run_example.sh and test.sh pass the same flags so that the tests reuse what the example built.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${ROBOTOUR_BUILD_DIR:-$root/build}"
jobs="$(nproc 2>/dev/null || echo 2)"
# ccache speeds up rebuilds when it is installed; it is never required.
if [ -z "${CMAKE_CXX_COMPILER_LAUNCHER:-}" ] && command -v ccache >/dev/null 2>&1; then
  export CMAKE_CXX_COMPILER_LAUNCHER=ccache CMAKE_C_COMPILER_LAUNCHER=ccache
  # Paths relative to the checkout: a clone elsewhere (script_standalone_clone) hits the same entries.
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$root}"
fi
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
targets=()
for t in ${ROBOTOUR_TARGETS:-}; do targets+=(--target "$t"); done
cmake --build "$build" -j "$jobs" "${targets[@]}"
