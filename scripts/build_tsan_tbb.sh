#!/usr/bin/env bash
# Builds oneTBB with ThreadSanitizer (-DTBB_SANITIZE=thread) from Debian's source package of the
# installed libtbb-dev version and installs it into PREFIX, for the TSan build of
# scripts/sanitize.sh. Why: Debian's libtbb12 is not instrumented, so TSan cannot see the
# happens-before edges of TBB's task spawn and join and reports a race on the first write after
# every parallel_for; with an instrumented TBB it sees them, and a report is a race in robotour.
# Usage: scripts/build_tsan_tbb.sh PREFIX
# A PREFIX built from the same version is reused (the build takes about 75 CPU-seconds).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
prefix="${1:?usage: $0 PREFIX}"
version="$(dpkg-query -W -f='${Version}' libtbb-dev)"
stamp="$prefix/robotour-tsan-tbb"
config="$prefix/lib/cmake/TBB/TBBConfig.cmake"
if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "onetbb $version thread" ] && [ -f "$config" ]; then
  echo "build_tsan_tbb: reusing $prefix (onetbb $version)"
  exit 0
fi
start=$SECONDS
bash "$root/scripts/setup_tsan.sh"
work="$prefix.work"
rm -rf "$work" "$prefix"
mkdir -p "$work"
(cd "$work" && apt-get source -qq "onetbb=$version" >source.log 2>&1) || {
  echo "build_tsan_tbb: apt-get source onetbb=$version failed:" >&2; cat "$work/source.log" >&2; exit 1; }
src="$(find "$work" -mindepth 1 -maxdepth 1 -type d -name 'onetbb-*' | head -1)"
[ -n "$src" ] || { echo "build_tsan_tbb: apt-get source left no onetbb-* folder in $work" >&2; exit 1; }
# Only the tbb library: robotour links TBB::tbb, not tbbmalloc nor the hwloc binding (tbbbind);
# no tests, and no -Werror for a compiler the upstream flags were not tuned for.
cmake -S "$src" -B "$work/build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_INSTALL_PREFIX="$prefix" \
      -DTBB_SANITIZE=thread -DTBB_TEST=OFF -DTBB_EXAMPLES=OFF -DTBB_STRICT=OFF \
      -DTBBMALLOC_BUILD=OFF -DTBB_DISABLE_HWLOC_AUTOMATIC_SEARCH=ON >"$work/configure.log" 2>&1 || {
  echo "build_tsan_tbb: configuring oneTBB failed:" >&2; cat "$work/configure.log" >&2; exit 1; }
cmake --build "$work/build" -j "$(nproc 2>/dev/null || echo 2)" >"$work/build.log" 2>&1 || {
  echo "build_tsan_tbb: building oneTBB failed:" >&2; tail -n 60 "$work/build.log" >&2; exit 1; }
cmake --install "$work/build" >/dev/null
echo "onetbb $version thread" >"$stamp"
rm -rf "$work"
echo "build_tsan_tbb: installed a TSan-instrumented oneTBB $version into $prefix in $((SECONDS - start)) s"
