# The source paper's 100-point task (its Table 1 row): 100 points drawn uniformly on the work
# plane x = 1.0 m (jobs/points/task100.csv, made by scripts/generate_points.py --seed 100),
# elbow3 arm, the plane as obstacle, closed tour; one configuration per point (front_up).
name: task100
robot:
  model: elbow3
task:
  points: points/task100.csv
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
