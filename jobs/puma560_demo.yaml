# A PUMA 560 (first three joints; the tip is the wrist centre) drilling 10 holes on the plane
# x = 0.5 m in front of it (jobs/points/puma560_demo.csv, scripts/generate_points.py --seed 560,
# every point checked reachable on the front_up branch). Corke's base frame sits at shoulder
# height, so z is measured from the shoulder; the reach from it is ≈ 0.86 m.
name: puma560_demo
robot:
  model: puma560
task:
  points: points/puma560_demo.csv
  tour: closed
  ik: front_up
obstacles:
  - plane: {point: [0.5, 0.0, 0.0], normal: [1.0, 0.0, 0.0], clearance: 0.0}
transfer:
  grid: 50
  optimize_path: true
  starts: 4
sequence:
  seed: 1
output:
  trajectory_rate: 500
