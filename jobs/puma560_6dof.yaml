# The whole six-axis PUMA 560 drilling 40 holes on a work plane tilted 20° forward about the y axis,
# with a 0.1 m drill (README "Six-axis arms", docs/six_axis.md). jobs/points/puma560_6dof.csv
# carries every hole's surface normal (scripts/generate_points.py --n 40 --seed 13 --plane-x 0.45
# --tilt-deg -20 --pivot-z -0.1 --y-range -0.3 0.3 --z-range -0.35 0.15 --min-distance 0.05
# --decimals 6 --normals); the drill approaches each hole along minus that normal, and its
# rotation about the drill axis is sampled every 60°. Every reachable front_up branch (both
# wrist branches) × rotation is a configuration of the hole's cluster; the work plane keeps the
# drill tip and the flange out along every transfer. Corke's base frame sits at shoulder height.
name: puma560_6dof
robot:
  model: puma560_6dof
  tool: {length_m: 0.1}
task:
  points: points/puma560_6dof.csv
  tour: closed
  ik: front_up
  tool_rotation: {step_deg: 60}
obstacles:
  # through (0.45, 0, -0.1); normal (cos 20°, 0, -sin 20°), into the material, away from the robot:
  # the drill points forward and 20° down, the way the forearm reaches holes below the shoulder
  - plane: {point: [0.45, 0.0, -0.1], normal: [0.9396926207859084, 0.0, -0.3420201433256687], clearance: 0.0}
transfer:
  grid: 50
  optimize_path: true
  # Six joints: nine starts polished to 1e-6 measure better than the 3-joint defaults
  # (bench/log/transfer_solver.md, "four starts": 200 six-axis pairs, p95 0.64 % against 1.8 %
  # above the best known).
  starts: 9
  tolerance: 1.0e-6
  start_tolerance: 1.0e-3
  same_basin_distance: 0.03
sequence:
  matrix: sparse
  candidates: 8
  seed: 1
output:
  trajectory_rate: 500
