#!/usr/bin/env bash
# ctest case: scripts/check_six_axis_outputs.py (a six-axis trajectory's properties, checked from a
# run's outputs) passes a real six-axis run and catches each kind of violation planted in a copy
# of its trajectory.csv: a velocity over its bound, a tool tip beyond the work plane, a tool axis
# off the normal at a task point.
#   bash tests/scripts/script_check_six_axis.sh <robotour-binary> <source-dir>
set -euo pipefail
bin="$1"; src="$2"
py=/usr/bin/python3
dir="$(mktemp -d)"; trap 'rm -rf "$dir"' EXIT
# Four holes of jobs/puma560_6dof.yaml's tilted plane with their normals, a 0.1 m drill.
cat >"$dir/points.csv" <<'CSV'
x,y,z,nx,ny,nz
0.510760,0.218879,0.066938,-0.9396926207859084,0.0,0.3420201433256687
0.409205,0.186614,-0.212084,-0.9396926207859084,0.0,0.3420201433256687
0.526350,-0.253680,0.109770,-0.9396926207859084,0.0,0.3420201433256687
0.364945,0.068275,-0.333687,-0.9396926207859084,0.0,0.3420201433256687
CSV
cat >"$dir/job.yaml" <<'YAML'
name: six
robot: {model: puma560_6dof, tool: {length_m: 0.1}}
task: {points: points.csv, ik: front_up, tool_rotation: {angles_deg: [0, 120, 240]}}
obstacles:
  - plane: {point: [0.45, 0.0, -0.1], normal: [0.9396926207859084, 0.0, -0.3420201433256687], clearance: 0.0}
transfer: {grid: 24, starts: 2}
sequence: {matrix: dense, generations: 80, stall_generations: 30, islands: 2, population: 16}
output: {trajectory_rate: 50}
YAML
"$bin" run "$dir/job.yaml" --out "$dir/out" --cache none --progress never --log-level warn >/dev/null
check() { "$py" "$src/scripts/check_six_axis_outputs.py" "$dir/job.yaml" "$1" --robotour "$bin"; }
check "$dir/out"
# Each planted fault on its own copy; the checker must exit 1 and name the property.
plant() {  # plant NAME AWK-PROGRAM EXPECTED-LINE
  mkdir -p "$dir/$1"
  awk -F, -v OFS=, "$2" "$dir/out/trajectory.csv" >"$dir/$1/trajectory.csv"
  set +e; out="$(check "$dir/$1")"; rc=$?; set -e
  [ "$rc" -eq 1 ] || { echo "planted $1: checker exit $rc, expected 1"; echo "$out"; exit 1; }
  grep -q "BAD $3" <<<"$out" || { echo "planted $1: no 'BAD $3' line"; echo "$out"; exit 1; }
}
# Row 5 (mid-segment): qd1 (column 9) at 10 rad/s, far over the waist's 1.9 rad/s.
plant velocity 'NR == 5 {$9 = 10} {print}' "velocity ratio"
# Row 5: the tool tip (columns x, y, z: the last three) moved 1 cm along the plane normal, into the material.
plant plane 'NR == 5 {$(NF-2) += 0.01 * 0.9396926207859084; $NF -= 0.01 * 0.3420201433256687} {print}' "tool tip beyond a plane"
# The first sample (at rest on a task point): q5 (column 7) turned by 0.01 rad, which tilts the
# flange z axis (q6 would not: the flange z axis is its own joint axis).
plant axis 'NR == 2 {$7 += 0.01} {print}' "tool axis off -n at a task point"
echo "check_six_axis_outputs.py: a real run passes, each planted fault is caught"
