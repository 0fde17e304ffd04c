#!/usr/bin/env bash
# ctest case: `cmake --install` gives a usable package.
#   bash tests/scripts/script_install_consumer.sh <robotour-binary> <source-dir>
# Installs the build next to the binary into a temporary prefix, builds a small consumer project
# with find_package(robotour) and target robotour::robotour against it, and checks that the
# consumer's transfer time equals the installed `robotour transfer --json`'s, bit for bit. Then
# moves the source scripts out of reach (ROBOTOUR_SCRIPTS_DIR unset) and checks that the installed
# `robotour report` renders with the installed report.py, and that the installed Python module
# (when built) imports and finds its library.
set -euo pipefail
robotour="$1"
src="$2"
build="$(cd "$(dirname "$robotour")" && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"
# A sanitizer build's library cannot serve an uninstrumented consumer (the runtime must load first).
if grep -q '^ROBOTOUR_SANITIZE:STRING=.' "$build/CMakeCache.txt"; then echo "sanitizer build: skipped"; exit 77; fi

cmake --install "$build" --prefix "$prefix" >/dev/null
test -f "$prefix/include/robotour/robotour.hpp"
test -f "$prefix/share/robotour/scripts/report.py"

mkdir -p "$work/consumer"
cat > "$work/consumer/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.22)
project(consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(robotour REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE robotour::robotour)
file(WRITE ${CMAKE_BINARY_DIR}/scripts_dir.txt "${ROBOTOUR_SCRIPTS_DIR}")
CMAKE
cat > "$work/consumer/main.cpp" <<'CPP'
#include <robotour/robotour.hpp>

#include <cmath>
#include <cstdio>

int main() {
  namespace api = robotour::api;
  const api::Robot robot("elbow3");
  Eigen::VectorXd qa(3), qb(3), qc(3);
  qa << 0.3, 0.6, -1.0;
  qb << -0.5, 1.1, -0.4;
  qc << 0.9, 0.2, -1.3;
  const api::Transfer t = api::solve_transfer(robot, qa, qb);
  std::printf("%.17g\n", t.time);
  const api::Trajectory s = t.sample(500.0);
  if (s.t[s.t.size() - 1] != t.time || s.tau.cols() != 3) return 1;
  api::MatrixOptions m;
  m.threads = 2;
  const api::MatrixResult times = api::solve_matrix(robot, {qa, qb, qc}, api::Obstacles(), {}, m);
  if (times.time(0, 1) != t.time) return 1;
  const api::SequenceResult tour = api::sequence(times.time);
  if (tour.order.size() != 3 || !std::isfinite(tour.cost)) return 1;
  try {
    api::Robot unknown("no_such_robot");
  } catch (const api::Error& e) {
    std::printf("error %d\n", e.code());
  }
  try {
    api::run_job("/nonexistent/job.yaml", {.out = "/nonexistent/out"});
  } catch (const api::Error& e) {
    std::printf("error %d\n", e.code());
  }
  return 0;
}
CPP
cmake -S "$work/consumer" -B "$work/consumer/build" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/consumer/build" >/dev/null
[ "$(cat "$work/consumer/build/scripts_dir.txt")" = "$prefix/share/robotour/scripts" ]
out="$("$work/consumer/build/consumer")"
mine="$(echo "$out" | head -1)"
[ "$(echo "$out" | tail -2 | tr '\n' ' ')" = "error 2 error 2 " ] || { echo "consumer: no Error with code 2: $out"; exit 1; }
theirs="$("$prefix/bin/robotour" transfer --robot elbow3 --qa 0.3,0.6,-1.0 --qb -0.5,1.1,-0.4 --json |
          /usr/bin/python3 -c 'import json,sys; print("%.17g" % json.load(sys.stdin)["time"])')"
[ "$mine" = "$theirs" ] || { echo "consumer time $mine, robotour transfer $theirs"; exit 1; }

# The installed binary renders a report with the installed report.py, not the source tree's: the
# installed copy leaves a mark. A relocated install finds its scripts as well.
unset ROBOTOUR_SCRIPTS_DIR
/usr/bin/python3 "$src/scripts/make_synthetic_results.py" "$work/results" >/dev/null
rm -f "$work/results/report.md"
sed -i '1a import sys as _s; open(_s.argv[1] + "/installed_report_py_ran", "w").close()' \
  "$prefix/share/robotour/scripts/report.py"
mkdir -p "$work/moved"
mv "$prefix" "$work/moved/prefix"
"$work/moved/prefix/bin/robotour" report "$work/results" >/dev/null
test -s "$work/results/report.md"
test -f "$work/results/installed_report_py_ran" || { echo "the installed robotour ran another report.py"; exit 1; }

# The Python module, when the build has it: installed, it finds its library and gives the same time.
if ls "$build"/python/robotour*.so >/dev/null 2>&1; then
  module="$(ls "$work/moved/prefix"/lib*/robotour/python/robotour*.so)"
  py_time="$(PYTHONPATH="$(dirname "$module")" /usr/bin/python3 -c '
import numpy as np, robotour
t = robotour.transfer(robotour.Robot("elbow3"), np.array([0.3, 0.6, -1.0]), np.array([-0.5, 1.1, -0.4]))
print("%.17g" % t.time)')"
  [ "$py_time" = "$theirs" ] || { echo "installed module: time $py_time, robotour transfer $theirs"; exit 1; }
fi
echo "install consumer: ok (time $mine)"
