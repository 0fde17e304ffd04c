# The source paper's 25-point task (its Table 1 row): 25 points drawn uniformly on the work
# plane x = 1.0 m (jobs/points/task25.csv, made by scripts/generate_points.py --seed 25),
# elbow3 arm, the plane as obstacle, closed tour; one configuration per point (front_up).
name: task25
robot:
  model: elbow3
task:
  points: points/task25.csv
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
