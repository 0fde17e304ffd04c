#!/usr/bin/env bash
# ctest case: `robotour export` and output.export (docs/exports.md), each export parsed back by
# tests/scripts/check_exports.py (PyYAML, a URScript line parser) and compared with the run's
# trajectory.csv and results.h5: times and joint values to 1e-9, bounds after resampling, every
# transfer starting and ending at rest. The bundled paper8 job (3 joints) gives ros2 and csv; a
# small UR5 job (written here) gives urscript from its output.export at 125 Hz (CB3) and from the
# command at 500 Hz (e-Series). Then proves the checks and the errors bite.
#   bash tests/scripts/script_exports.sh <robotour-binary> <source-dir>
set -euo pipefail
robotour="$1"
src="$(cd "$2" && pwd)"
py=/usr/bin/python3
check="$src/tests/scripts/check_exports.py"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
source "$src/tests/scripts/expect_lib.sh"

p8="$work/paper8"
"$robotour" run "$src/jobs/paper8.yaml" --out "$p8" --cache none --threads 2 --progress never >/dev/null 2>&1
"$robotour" export "$p8" --format ros2 >/dev/null
"$robotour" export "$p8" --format csv >/dev/null
"$robotour" export "$p8" --format csv --tour min_distance --rate 100 >/dev/null
"$robotour" export "$p8" --format csv --tour min_angle --rate 1000 --out "$work/angle.csv" >/dev/null
# At the run's own rate the CSV export is trajectory.csv, byte for byte.
cmp "$p8/trajectory.csv" "$p8/export/min_time_500hz.csv" || fail "the 500 Hz CSV export differs from trajectory.csv"
"$py" "$check" "$p8" ros2 "$p8/export/min_time.ros2.yaml"
"$py" "$check" "$p8" csv "$p8/export/min_time_500hz.csv" min_time 500
"$py" "$check" "$p8" csv "$p8/export/min_distance_100hz.csv" min_distance 100
"$py" "$check" "$p8" csv "$work/angle.csv" min_angle 1000

# Wrong joint count, bad rate, missing results: exit 2 with the reason.
expect_exit 2 "$work/log" "$robotour" export "$p8" --format urscript
grep -q "six-joint UR arms; robot elbow3 has 3 joints" "$work/log" || { cat "$work/log"; fail "no reason for the joint count"; }
expect_exit 2 "$work/log" "$robotour" export "$work/nowhere" --format csv
expect_exit 2 "$work/log" "$robotour" export "$p8" --format csv --rate -5
sed 's/^output:/output:\n  export: [urscript]/' "$src/jobs/paper8.yaml" >"$work/paper8_ur.yaml"
sed -i "s#points/paper8.csv#$src/jobs/points/paper8.csv#" "$work/paper8_ur.yaml"
expect_exit 2 "$work/log" "$robotour" validate "$work/paper8_ur.yaml"
grep -q "output.export" "$work/log" || { cat "$work/log"; fail "the job's urscript export on 3 joints was not named"; }

# The checks bite: a changed joint value, a dropped servoj step.
awk '/positions:/ && ++n == 40 {sub(/\[/, "[1"); } {print}' "$p8/export/min_time.ros2.yaml" >"$work/bad.yaml"
cmp -s "$work/bad.yaml" "$p8/export/min_time.ros2.yaml" && fail "tampering did not change the YAML"
expect_exit 1 "$work/log" "$py" "$check" "$p8" ros2 "$work/bad.yaml"

# A six-joint UR5 job with output.export: the files are written with the run.
cat >"$work/ur5.yaml" <<JOB
name: ur5_export
robot:
  model: $src/jobs/robots/ur5.urdf
  joints: [shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3]
task:
  points: [[-0.45, -0.25, 0.05], [-0.55, -0.05, 0.05], [-0.40, 0.15, 0.05], [-0.35, -0.10, 0.05]]
  normal: [0.0, 0.0, 1.0]
  tool_rotation: {angles_deg: [0, 90]}
  tour: closed
  ik: all
transfer:
  grid: 30
  optimize_path: false
output:
  trajectory_rate: 250
  export: [urscript, ros2, csv]
  export_rate: 125
JOB
ur="$work/ur5"
"$robotour" run "$work/ur5.yaml" --out "$ur" --cache none --threads 2 --progress never >/dev/null 2>&1
for f in min_time.script min_time.ros2.yaml min_time_125hz.csv; do [ -s "$ur/export/$f" ] || fail "output.export did not write $f"; done
"$py" "$check" "$ur" csv "$ur/export/min_time_125hz.csv" min_time 125
"$py" "$check" "$ur" urscript "$ur/export/min_time.script" "$ur/export/min_time_125hz.csv"
"$robotour" export "$ur" --format urscript --out "$work/e_series.script" >/dev/null
"$robotour" export "$ur" --format csv --rate 500 --out "$work/ur500.csv" >/dev/null
"$py" "$check" "$ur" urscript "$work/e_series.script" "$work/ur500.csv"
grep -q "t=0.002," "$work/e_series.script" || fail "the default URScript rate is not 500 Hz"
awk '/servoj/ && ++n == 5 {next} {print}' "$work/e_series.script" >"$work/short.script"
expect_exit 1 "$work/log" "$py" "$check" "$ur" urscript "$work/short.script" "$work/ur500.csv"
echo "script_exports: all checks passed"
