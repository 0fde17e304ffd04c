#!/usr/bin/env bash
# Sets up the machine, builds robotour with warnings as errors, and runs the whole test suite.
# Same build folder and flags as scripts/run_example.sh: what the example built is not rebuilt.
# Extra arguments go to ctest (e.g. -R Tsplib, -E 'Fuzz|Standalone').
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/scripts/setup.sh"
bash "$root/scripts/build.sh" -DROBOTOUR_WERROR=ON
cd "${ROBOTOUR_BUILD_DIR:-$root/build}"
ctest --output-on-failure -j "$(nproc 2>/dev/null || echo 2)" "$@"
