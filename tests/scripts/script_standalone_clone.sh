#!/usr/bin/env bash
# The repository stands alone (docs/testing.md): a clone of the committed HEAD into a fresh temporary
# folder with no sibling folders configures, builds and passes the tests that read bundled data
# (TSPLIB instances in tests/data/tsplib, jobs/, robots) and runs the example job. Anything that
# reaches outside the repository (a sibling folder of the checkout) fails here. ccache is used when installed.
# Invoked by ctest as: bash script_standalone_clone.sh <robotour-binary> <source-dir>
set -euo pipefail
src="$2"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
clone="$tmp/robotour"
git clone --quiet --no-hardlinks "$src" "$clone"
echo "cloned $(git -C "$clone" rev-parse --short HEAD) into $clone"
[ -z "$(ls -A "$tmp" | grep -v '^robotour$')" ] || { echo "the clone has siblings"; exit 1; }

# ccache keys on paths relative to CCACHE_BASEDIR, so a clone anywhere hits the same entries.
if command -v ccache >/dev/null 2>&1; then
  export CMAKE_CXX_COMPILER_LAUNCHER=ccache CMAKE_C_COMPILER_LAUNCHER=ccache CCACHE_BASEDIR="$clone"
fi
# The reduced set: the data-reading test programs only (benchmarks and the rest are not built).
targets="robotour test_tsplib test_job_file test_points_csv test_urdf"
cmake -S "$clone" -B "$clone/build" -DCMAKE_BUILD_TYPE=Release -DROBOTOUR_WERROR=ON \
      -DROBOTOUR_BUILD_BENCH=OFF >/dev/null
for t in $targets; do cmake --build "$clone/build" -j 2 --target "$t" > "$tmp/build-$t.log" 2>&1 ||
  { tail -30 "$tmp/build-$t.log"; exit 1; }; done

cd "$clone/build"
ctest --output-on-failure -j 2 -R '^(Tsplib|JobFile|PointsCsv|Urdf)\.'
"$clone/build/robotour" run "$clone/jobs/paper8.yaml" --out "$tmp/paper8" --cache none \
    --progress never --log-level warn
test -s "$tmp/paper8/summary.json"
echo "standalone clone: build, tests and example passed"
