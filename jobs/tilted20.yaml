# 20 points on a work plane tilted 15° back about the y axis, with a 2 cm clearance margin: the
# tool may touch the plane only at the holes and bulges at least 2 cm away mid-transfer
# (jobs/points/tilted20.csv, made by scripts/generate_points.py --n 20 --seed 20 --tilt-deg 15
# --decimals 6 --y-range -0.5 0.5 --check-reach elbow3). The coordinates are written to 6
# decimals, as a CAD export would, so they lie up to 4.6e-7 m off the plane; task.plane_tolerance
# (default 1e-5 m) counts them as on it and projects them onto it before IK. elbow3, front_up,
# closed tour. bench/bench_transfer_quality.cpp uses this task for the solver-quality benchmark
# with a clearance (docs/path_optimisers.md).
name: tilted20
robot:
  model: elbow3
task:
  points: points/tilted20.csv
  tour: closed
  ik: front_up
  plane_tolerance: 1.0e-5
obstacles:
  # through (1.0, 0, 0.6); normal (cos 15°, 0, sin 15°), pointing away from the robot
  - plane: {point: [1.0, 0.0, 0.6], normal: [0.9659258262890683, 0.0, 0.25881904510252074], clearance: 0.02}
transfer:
  grid: 50
  optimize_path: true
  starts: 4
sequence:
  seed: 1
