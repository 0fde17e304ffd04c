# An annotated robotour job file: every key, with its default value and what it means.
# Run it with `robotour run jobs/example_annotated.yaml`; `robotour validate` echoes the effective
# configuration. Paths are relative to this file. Unknown keys are errors. Units are SI (m, rad,
# s, N·m, kg). Keys marked "required" have no default; every other key below may be left out.

name: example_annotated            # required; the default output directory is out/<name>

robot:
  model: elbow3                    # required; a preset (elbow3, puma560, puma560_6dof) or a path to a .urdf file
  # Only for URDF models (presets define their own chain):
  # base_link: base_link           # first link of the chain (default: the URDF root)
  # tip_link: tool0                # the tool point's link (default: the URDF's single leaf)
  # joints: [joint_1, joint_2, joint_3]   # the moving joints (3 to 7), base to tip; default: the first three
  # locked: {joint_4: 0.0, joint_5: 0.0, joint_6: 0.0}   # every other joint, fixed (default 0)
  # Overrides of the model's own values; left out, the model's values are used:
  torque_limits: [140, 140, 50]    # |tau| bound per joint, N·m (> 0); elbow3: [140, 140, 50]
  velocity_limits: [3.0, 3.0, 3.5] # |qdot| bound per joint, rad/s (> 0); elbow3: [3.0, 3.0, 3.5]
  position_limits:                 # [lower, upper] per joint, rad (lower < upper)
    - [-2.9670597283903604, 2.9670597283903604]   # q1 ±170°
    - [-1.5707963267948966, 2.6179938779914944]   # q2 −90°..150°
    - [-2.8797932657906435, 2.8797932657906435]   # q3 ±165°
  friction:                        # tau_friction = viscous*qdot + coulomb*sign(qdot); default none
    viscous: [0.0, 0.0, 0.0]       # N·m·s/rad (>= 0); nonzero friction makes T asymmetric
    coulomb: [0.0, 0.0, 0.0]       # N·m (>= 0)
  payload: 0.0                     # extra point mass at the tool tip, kg (>= 0)
  # tool: {length_m: 0.15}         # default: none (the tip is the model's own). The tool tip's
                                   # offset from the flange along its z axis, m, or
                                   # {offset_m: [x, y, z]} in the flange frame; the tip becomes the
                                   # tool tip and the obstacle planes keep the flange out too.
                                   # radius_m: 0.02 (> 0; needs a length) makes the tool a
                                   # collision cylinder from the flange to the tip (docs/cell.md)

task:
  points: points/paper8.csv        # required; a CSV with header x,y,z (or x,y,z,nx,ny,nz: with the
                                   # surface normal, out of the surface), or an inline list such as
                                   # [[1.0, -0.55, 0.20], [1.0, -0.05, 0.15], ...] (>= 2 distinct points)
  tour: closed                     # closed (return to the first point) or open
  # start: 0                       # default: free. A 0-based point index (an open tour starts
                                   # there; a closed one is listed from there), or home (q = 0)
  ik: front_up                     # all, one branch, or a list of branches among front_up,
                                   # front_down, back_up, back_down (front: waist facing the point;
                                   # up: elbow above the shoulder-target line); a six-axis arm's
                                   # branches add the wrist (front_up_noflip, front_up_flip), and
                                   # front_up allows both
  plane_tolerance: 1.0e-5          # m (0 .. 0.001). A point within this distance of an obstacle
                                   # plane (either side) counts as on it and is projected onto it
                                   # before IK, so CAD coordinates rounded to micrometres still plan
                                   # from the plane. A point beyond a plane by more is an error
                                   # (exit 2) that validate and run report with its number P1.. and
                                   # distance
  # Six-axis arms only (three-joint arms ignore both; docs/six_axis.md): the tool approaches
  # each point along -n, n its surface normal (CSV nx,ny,nz, else task.normal, else minus the
  # normal of the obstacle plane the point lies on), and its rotation about that axis is sampled.
  # normal: [-1.0, 0.0, 0.0]       # default: none (the CSV's or the plane's)
  tool_rotation: {step_deg: 30, min_deg: 0, max_deg: 360}   # 0, 30, ..., 330 degrees (a whole
                                   # turn leaves max out); or {angles_deg: [0, 90, 180, 270]}.
                                   # Every IK branch x rotation is a configuration (front_up_flip@30)
  # standoff_m: 0.0                # default 0 (m, 0 .. 1): the tour visits each point with the tool
                                   # tip this far out along the surface normal (it needs one: the
                                   # CSV's, task.normal's or the plane's)

obstacles:                         # default: none. The tool tip stays on the non-normal side:
  - plane:                         # n·(tip − point) <= −clearance·4s(1−s) along every transfer
      point: [1.0, 0.0, 0.0]       # a point of the plane, m
      normal: [1.0, 0.0, 0.0]      # normalised on reading; must not be zero
      clearance: 0.0               # bulge of the keep-out margin mid-transfer, m (>= 0)
  # Solid obstacles keep the whole arm out (docs/cell.md); any of them turns collision checking
  # on, which needs a robot with collision geometry (a URDF with <collision> elements, such as
  # those in jobs/robots/; presets have none). pose: {xyz (m), rpy (rad, URDF: roll about x,
  # pitch about y, yaw about z, fixed axes)}, both default 0; sizes and radii > 0.
  # - box: {size: [0.4, 0.1, 0.05], pose: {xyz: [1.0, 0.0, 0.3], rpy: [0, 0, 0.5]}}   # centred
  # - cylinder: {radius: 0.05, length: 0.6, pose: {xyz: [1.0, 0.4, 0.3]}}  # axis along local z, centred
  # - sphere: {radius: 0.1, pose: {xyz: [1.2, -0.4, 0.5]}}
  # - mesh: {file: parts/panel.stl, pose: {xyz: [...], rpy: [...]}, scale: 1.0}
  #                                # an STL file (ASCII or binary) relative to this file; scale
  #                                # (> 0) multiplies its coordinates (0.001: a file in mm). An open
  #                                # mesh (not a closed solid) is read with a warning

# collision:                       # default: off; on with these defaults when a solid obstacle is given
#   self: true                     # links that are not adjacent must not touch each other
#   clearance_m: 0.0               # least distance between the arm (links and tool) and any solid, m (0 .. 1)
#   allow: [[link4, link6]]        # extra link pairs that may touch (URDF link names, or tool);
#                                  # adjacent links may touch anyway
#   detour_samples: 32             # sampled stops tried for a pair no single path clears (0: none)

transfer:                          # the point-to-point minimum-time transfers
  grid: 50                         # TOPP-RA stages N on s in [0, 1] (>= 2)
  optimize_path: true              # optimise the Hermite end slopes; false: straight joint line
  starts: 4                        # optimiser starts, the straight line first (>= 1)
  check_factor: 10                 # verification grid = check_factor × grid (>= 1)
  tolerance: 1.0e-7                # optimiser tolerance, relative on T (> 0)
  max_iterations: 200              # optimiser iterations per start (>= 1)
  optimizer: slsqp                 # outer optimiser over the end slopes, the one value: NLopt's SQP
                                   # with the exact gradient, the plane as sampled constraints
                                   # (docs/path_optimisers.md)
  start_tolerance: 3.0e-4          # where each start stops on the coarse grid, relative on T (> 0, <= 1);
                                   # the promising ones are then polished to `tolerance`
  same_basin_distance: 0.2         # a start ending this close (max-norm, in box half-widths) to an
                                   # already polished one is not polished again (> 0, <= 2)
  refine_grid: 0                   # tour refinement (docs/tour_refinement.md): 0 = off (default), or
                                   # a grid finer than `grid` (e.g. 200, <= 10000): after sequencing
                                   # the tours' transfers are re-timed on it (same certified path,
                                   # verified as every transfer) and the min_time tour re-sequenced
                                   # on the refined times until it settles; ~0.2 % faster tours on
                                   # task25/task100 for up to ~28 % more wall time (bench/RESULTS.md,
                                   # "Tour refinement in the engine")
  refine_knots: 0                  # with refine_grid: 0 = the tours keep their cubic paths
                                   # (default); 1..3 = each re-timed transfer also tries the C2
                                   # cubic B-spline with that many interior knots, started from
                                   # the cubic and kept where it verifies faster
                                   # (docs/path_optimisers.md, "The richer path family"); needs
                                   # refine_grid a multiple of refine_knots + 1, no collision section

sequence:                          # the island-model genetic algorithm
  matrix: auto                     # dense (all n² transfers), sparse (K candidate successors per
                                   # configuration + the ones a tour needs, solved on demand), or
                                   # auto: sparse above 250 points (docs/sequencer.md)
  candidates: 8                    # K in sparse mode (< the number of points)
  islands: 4                       # islands evolved in parallel (>= 1)
  population: 64                   # individuals per island (>= 2)
  generations: 2000                # stop after this many generations (>= 1)
  stall_generations: 300           # ... or this many without improvement (>= 1)
  migration_interval: 50           # ring migration every K generations (>= 1)
  migrants: 2                      # best individuals sent per migration (0 <= migrants < population)
  time_limit: 60                   # ... or after this many seconds (> 0)
  seed: 1                          # RNG seed; a run is bit-identical for any thread count
  target_gap: 0                    # ... or once min_time is within this fraction of its lower
                                   # bound (0.005 = 0.5 %; checked at migration epochs, so the
                                   # same for any thread count); 0 = no target (docs/lower_bounds.md)
  bound_rounds: 10                 # sparse jobs: rounds of the lower bound that solve exactly the
                                   # pairs its 1-tree could take (a few per point each); 0 = the
                                   # estimates alone, no extra transfer (docs/lower_bounds.md)

output:
  # dir: out/example_annotated     # default out/<name>, relative to the current directory
  # cache: none                    # default $XDG_CACHE_HOME/robotour/transfers.h5 (~/.cache when
                                   # unset); a path (relative to this file), or none to disable
  trajectory_rate: 500             # trajectory.csv sample rate, Hz (> 0)
  export: []                       # default none; any of ros2, urscript, csv: the min_time tour
                                   # for a controller, written to <dir>/export/ as `robotour
                                   # export` writes it (docs/exports.md); urscript needs 6 joints
  # export_rate: 125               # Hz for every export; default urscript 500 (UR e-Series; 125
                                   # for CB3), ros2 and csv trajectory_rate (the same samples)
