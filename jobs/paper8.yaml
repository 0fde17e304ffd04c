# The source paper's 8-point drilling task (docs/problem.md): the elbow3 arm with the paper's torque
# bounds drills 8 holes on the work plane x = 1.0 m, which is also an obstacle the tool may only
# touch at the holes. One configuration per point (front_up), closed tour.
name: paper8
robot:
  model: elbow3
  torque_limits: [140, 140, 50]   # N·m, as stated in the paper (also the preset's default)
task:
  points: points/paper8.csv
  tour: closed
  ik: front_up
obstacles:
  - plane: {point: [1.0, 0.0, 0.0], normal: [1.0, 0.0, 0.0], clearance: 0.0}
transfer:
  grid: 50
  optimize_path: true
  starts: 4
sequence:
  seed: 1
output:
  trajectory_rate: 500
