name: inline
robot:
  model: robot.urdf
  torque_limits: [140, 140, 50]
  velocity_limits: [3.0, 3.0, 3.5]
  friction: {viscous: [0.1, 0.1, 0.1], coulomb: [1, 1, 1]}
  payload: 1.5
task:
  points: [[1.0, 0.2, 0.3], [1.0, -0.2, 0.3]]
  tour: open
  ik: [front_up, back_up]
obstacles:
  - plane: {point: [1.0, 0, 0], normal: [1, 0, 0], clearance: 0.01}
transfer: {grid: 20, optimize_path: false, starts: 1, check_factor: 4, tolerance: 1.0e-5, max_iterations: 10, optimizer: pattern}
sequence: {islands: 2, population: 8, generations: 10, stall_generations: 5, migration_interval: 5, migrants: 1, time_limit: 1, seed: 3}
output: {trajectory_rate: 100, cache: none}
