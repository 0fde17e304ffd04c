#!/usr/bin/env bash
# Sets up the machine, builds the robotour program (only that target) and runs the bundled 8-point
# drilling job end to end. Results land in out/paper8/ (summary.json, trajectory.csv, results.h5,
# report.md, figures). The build flags are the ones scripts/test.sh uses, so running the tests
# afterwards reuses this build instead of compiling it again.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/scripts/setup.sh"
ROBOTOUR_TARGETS=robotour bash "$root/scripts/build.sh" -DROBOTOUR_WERROR=ON
"${ROBOTOUR_BUILD_DIR:-$root/build}/robotour" run "$root/jobs/paper8.yaml" --out "$root/out/paper8" "$@"
echo "results: $root/out/paper8 (open report.md)"
