#!/usr/bin/python3
"""robotour from Python: load the UR5 with a 0.1 m drill, time a few transfers, plot the torque
profile of one and plan the fastest tour over five holes (docs/python.md).

    PYTHONPATH=build/python /usr/bin/python3 examples/ur5_tour.py [OUTDIR]

Writes OUTDIR/ur5_torques.png (default: the current folder) and prints the times and the tour.
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt
import numpy as np

import robotour

HERE = os.path.dirname(os.path.abspath(__file__))
URDF = os.path.join(HERE, "..", "jobs", "robots", "ur5.urdf")
JOINTS = ["shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3"]
# Five holes on a table 0.1 m below the base, the drill pointing straight down.
HOLES = np.array([[0.45, -0.20, -0.05], [0.50, 0.00, -0.05], [0.45, 0.20, -0.05], [0.35, 0.10, -0.05],
                  [0.35, -0.10, -0.05]])
DOWN = np.diag([1.0, -1.0, -1.0])  # flange z axis along −z


def main(outdir):
    robot = robotour.Robot.from_urdf(URDF, joints=JOINTS, tool=0.1)
    print(f"{robot.name}: {robot.dof} joints, torque bounds {robot.torque_limits} N·m")

    # One IK solution per hole: the flange rotation puts the tool tip on the hole.
    configurations = []
    for hole in HOLES:
        solutions = robot.ik(hole, DOWN)
        if not solutions:
            raise SystemExit(f"hole {hole} is out of reach")
        configurations.append(solutions[0][1])
    configurations = np.array(configurations)

    # A few transfers, each verified; the first one's torques over time.
    transfers = [robotour.transfer(robot, configurations[a], configurations[b]) for a, b in [(0, 1), (1, 2), (0, 3)]]
    for (a, b), t in zip([(0, 1), (1, 2), (0, 3)], transfers):
        print(f"hole {a + 1} -> {b + 1}: {t.time:.4f} s ({t.status}; straight line {t.straight_time:.4f} s, "
              f"max |tau|/tau_b {t.max_torque_ratio:.4f})")
    first = transfers[0]
    s = first.sample(500.0)
    fig, ax = plt.subplots(figsize=(7, 4))
    for j in range(robot.dof):
        ax.plot(s.t, s.tau[:, j] / robot.torque_limits[j], label=robot.joint_names[j])
    ax.set_xlabel("t (s)")
    ax.set_ylabel("tau / tau_b")
    ax.set_title(f"UR5, hole 1 -> 2: {first.time:.3f} s")
    ax.legend(fontsize="small")
    fig.tight_layout()
    os.makedirs(outdir, exist_ok=True)
    plot = os.path.join(outdir, "ur5_torques.png")
    fig.savefig(plot, dpi=100)
    print(f"wrote {plot}")

    # The tour: every transfer between the holes, the fastest order and the source paper's two
    # baselines, all timed on the same verified transfers.
    plan = robotour.plan_tour(robot, configurations=configurations, seed=1, threads=2)
    order = plan.min_time.order
    print("tour: " + " -> ".join(str(p + 1) for p in order) + f" -> {order[0] + 1}, {plan.min_time.time:.4f} s")
    print(f"shortest tool path {plan.min_distance.time:.4f} s, least joint travel {plan.min_angle.time:.4f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "."))
