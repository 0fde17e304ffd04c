#!/usr/bin/python3
"""Checks the sampled trajectory of a finished six-axis run against the properties it must have.

  /usr/bin/python3 scripts/check_six_axis_outputs.py JOB.yaml OUTDIR [--robotour BIN]

From OUTDIR/trajectory.csv (the min_time tour, sampled) and what robotour itself reports about
the job (`robotour validate JOB`: the robot's bounds, the tool, the obstacle planes, the points
file; `robotour ik --robot MODEL --q ...`: forward kinematics of every sample, flange pose), it
checks at every sample:
  - torque and velocity ratios |tau| / tau_max and |qd| / qd_max <= 1 + 1e-9 (tau as written
    in trajectory.csv);
  - neither the tool tip (trajectory.csv's x, y, z) nor the flange (the model's own tip) is on
    the forbidden side of any obstacle plane (beyond 1e-9 m);
  - the tool tip is the flange plus the tool offset along the flange z axis (to 1e-9 m);
and at the first and last sample of every segment (the arm at rest on a task point):
  - the tool axis (flange z) within 1e-6 rad of -n, n the point's surface normal;
  - |qd| = 0 and the tool tip on the task point (within the job's plane tolerance, which the
    engine may have used to move the point onto its plane).
Works for preset robots with `robot.tool: {length_m: L}`. Prints the worst value of each
property; exits 1 if any is violated, 2 if the inputs cannot be read, 0 otherwise.
"""
import argparse
import csv
import json
import math
import re
import subprocess
import sys

RATIO_SLACK = 1e-9   # the bound: ratios <= 1 + 1e-9
PLANE_SLACK = 1e-9   # m beyond a plane that still counts as on it
AXIS_LIMIT = 1e-6    # rad between the tool axis at a task point and -n
TIP_SLACK = 1e-9     # m between the written tool tip and flange + L * axis


def fail(msg: str) -> int:
    print(f"check_six_axis_outputs.py: {msg}", file=sys.stderr)
    return 2


def sub(a, b):
    return [x - y for x, y in zip(a, b)]


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def norm(a):
    return math.sqrt(dot(a, a))


def angle(a, b):
    cross = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    return math.atan2(norm(cross), dot(a, b))


def parse_validate(text: str):
    """The robot's bounds, the tool length, the planes, the points file and the plane tolerance
    from `robotour validate`'s echo of the effective job."""
    model = re.search(r"^  model: (\S+)", text, re.M)
    tool = re.search(r"^  tool: \{length_m: ([-+0-9.eE]+)\}", text, re.M)
    points = re.search(r"^  points: (\S+)", text, re.M)
    tolerance = re.search(r"^  plane_tolerance: (\S+)", text, re.M)
    planes = [([float(v) for v in p.split(",")], [float(v) for v in n.split(",")])
              for p, n in re.findall(r"plane: \{point: \[([^\]]*)\], normal: \[([^\]]*)\]", text)]
    joints = re.findall(r"\|tau\| <= ([0-9.eE+-]+) N·m, \|qd\| <= ([0-9.eE+-]+) rad/s", text)
    if not (model and tool and points and tolerance and joints):
        raise ValueError("robotour validate did not echo robot.model, robot.tool {length_m}, task.points, "
                         "task.plane_tolerance and the joint bounds")
    return (model.group(1), float(tool.group(1)), points.group(1), float(tolerance.group(1)), planes,
            [float(t) for t, _ in joints], [float(v) for _, v in joints])


def read_points(path: str):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows or not {"x", "y", "z", "nx", "ny", "nz"} <= set(rows[0]):
        raise ValueError(f"{path}: expected columns x,y,z,nx,ny,nz")
    out = []
    for r in rows:
        n = [float(r["nx"]), float(r["ny"]), float(r["nz"])]
        length = norm(n)
        out.append(([float(r["x"]), float(r["y"]), float(r["z"])], [v / length for v in n]))
    return out


def flange_pose(robotour: str, model: str, q):
    """(flange position, flange z axis) of q by `robotour ik`'s forward kinematics."""
    r = subprocess.run([robotour, "ik", "--robot", model, "--q", ",".join(repr(v) for v in q), "--json"],
                       capture_output=True, text=True, check=True)
    j = json.loads(r.stdout)
    rot = j["flange_rotation"]
    return j["tip"], [rot[0][2], rot[1][2], rot[2][2]]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("job")
    ap.add_argument("outdir")
    ap.add_argument("--robotour", default="robotour")
    a = ap.parse_args()
    try:
        v = subprocess.run([a.robotour, "validate", a.job], capture_output=True, text=True)
        if v.returncode != 0:
            return fail(f"robotour validate {a.job} exited {v.returncode}: {v.stdout}{v.stderr}")
        model, tool_length, points_file, tolerance, planes, tau_max, qd_max = parse_validate(v.stdout)
        points = read_points(points_file)
        with open(f"{a.outdir}/trajectory.csv", newline="") as f:
            reader = csv.reader(f)
            header = next(reader)
            rows = [[float(c) for c in r] for r in reader]
    except (OSError, ValueError, subprocess.SubprocessError) as e:
        return fail(str(e))
    dof = len(tau_max)
    if header[:2] != ["t", "segment"] or len(header) != 2 + 4 * dof + 3:
        return fail(f"{a.outdir}/trajectory.csv: unexpected header for {dof} joints: {','.join(header)}")
    worst = {"torque ratio": 0.0, "velocity ratio": 0.0, "tool tip beyond a plane (m)": -math.inf,
             "flange beyond a plane (m)": -math.inf, "tool tip off flange + L·axis (m)": 0.0,
             "tool axis off -n at a task point (rad)": 0.0, "|qd| at a task point": 0.0,
             "tool tip off its task point (m)": 0.0}
    at_points = 0
    for k, r in enumerate(rows):
        q, qd, tau, tip = r[2:2 + dof], r[2 + dof:2 + 2 * dof], r[2 + 3 * dof:2 + 4 * dof], r[2 + 4 * dof:]
        worst["torque ratio"] = max(worst["torque ratio"], max(abs(t) / m for t, m in zip(tau, tau_max)))
        worst["velocity ratio"] = max(worst["velocity ratio"], max(abs(x) / m for x, m in zip(qd, qd_max)))
        flange, axis = flange_pose(a.robotour, model, q)
        for p, n in planes:
            worst["tool tip beyond a plane (m)"] = max(worst["tool tip beyond a plane (m)"], dot(n, sub(tip, p)) / norm(n))
            worst["flange beyond a plane (m)"] = max(worst["flange beyond a plane (m)"], dot(n, sub(flange, p)) / norm(n))
        expected_tip = [f + tool_length * x for f, x in zip(flange, axis)]
        worst["tool tip off flange + L·axis (m)"] = max(worst["tool tip off flange + L·axis (m)"], norm(sub(tip, expected_tip)))
        boundary = k == 0 or k + 1 == len(rows) or rows[k - 1][1] != r[1] or rows[k + 1][1] != r[1]
        if not boundary:
            continue
        at_points += 1
        point, n = min(points, key=lambda pn: norm(sub(tip, pn[0])))
        worst["tool tip off its task point (m)"] = max(worst["tool tip off its task point (m)"], norm(sub(tip, point)))
        worst["|qd| at a task point"] = max(worst["|qd| at a task point"], norm(qd))
        worst["tool axis off -n at a task point (rad)"] = max(worst["tool axis off -n at a task point (rad)"],
                                                              angle(axis, [-x for x in n]))
    limits = {"torque ratio": 1 + RATIO_SLACK, "velocity ratio": 1 + RATIO_SLACK,
              "tool tip beyond a plane (m)": PLANE_SLACK, "flange beyond a plane (m)": PLANE_SLACK,
              "tool tip off flange + L·axis (m)": TIP_SLACK, "tool axis off -n at a task point (rad)": AXIS_LIMIT,
              "|qd| at a task point": 1e-9, "tool tip off its task point (m)": tolerance}
    print(f"{a.outdir}: {len(rows)} samples, {at_points} at task points, {len(planes)} plane(s), robot {model}, "
          f"tool {tool_length} m")
    bad = 0
    for key, value in worst.items():
        ok = value <= limits[key]
        bad += not ok
        print(f"  {'ok ' if ok else 'BAD'} {key}: worst {value:.12g} (limit {limits[key]:.12g})")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
