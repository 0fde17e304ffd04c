# The example robot cell (docs/cell.md): a UR5 drilling 104 holes in a curved panel, a segment of
# a cylindrical shell (outer radius 1.2 m, 0.6 m of arc by 0.4 m, 3 mm thick), held by a clamp
# bar across its crest. panel.stl and holes.csv are written by scripts/generate_cell_panel.py
# (deterministic; the command is in its header). The panel lies in front of the robot, its crest
# 0.1 m below the robot's base plane (the UR5 stands on a pedestal beside the fixture table), and
# its holes are a 13 x 8 grid on the outer surface, clear of the clamp. The drill (0.1 m long,
# 20 mm in radius) approaches each hole along minus its surface normal and stops 10 mm out
# (task.standoff_m); the whole arm and the drill keep 5 mm from the panel and the clamp, and the
# arm's non-adjacent links keep apart.
name: cell_ur5
robot:
  model: ../robots/ur5.urdf
  joints: [shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3]
  tool: {length_m: 0.1, radius_m: 0.02}
task:
  points: holes.csv
  standoff_m: 0.01
  tour: closed
  ik: all                          # the UR5's numerical IK branches (ik0 ..)
  tool_rotation: {angles_deg: [0, 180]}   # the drill's two rotations about its axis (the GA picks one)
obstacles:
  # the panel: its own frame has the crest along x through the origin (scripts/generate_cell_panel.py)
  - mesh: {file: panel.stl, pose: {xyz: [0.45, 0.0, -0.1], rpy: [0, 0, 0]}, scale: 1.0}
  # the clamp bar across the crest, 40 mm wide and 30 mm high, 0.05 m from the nearest holes
  - box: {size: [0.04, 0.7, 0.03], pose: {xyz: [0.45, 0.0, -0.085], rpy: [0, 0, 0]}}
collision:
  self: true
  clearance_m: 0.005
sequence:
  matrix: sparse
  candidates: 6
  seed: 1
output:
  trajectory_rate: 500
