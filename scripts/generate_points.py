#!/usr/bin/python3
"""Generates the committed task point sets (docs/problem.md) and checks that a robot can reach them.

Points are drawn uniformly on a plane x = const over a y–z rectangle with numpy's
default_rng(seed); a candidate closer than --min-distance to an accepted point is rejected and
redrawn, so the set is reproducible from (seed, bounds, n) alone. Coordinates are written with
--decimals decimals (default four) and the spacing is re-checked after rounding.

--tilt-deg T tilts that plane by T degrees about the line y-axis-parallel through
(plane_x, 0, --pivot-z): a point drawn at height z lies at in-plane distance z − pivot_z along
u = (−sin T, 0, cos T) from the pivot, and the plane's normal (towards the forbidden side, away
from the robot) is n = (cos T, 0, sin T); the script prints that plane for the job file. The
rounded coordinates then lie off the plane by up to ~1e-6 m at six decimals, like a CAD export:
the points robotour's task.plane_tolerance is for.

--normals adds the surface normal of the plane to every row (header x,y,z,nx,ny,nz): minus the
plane normal above, pointing out of the surface towards the robot, the axis a six-axis arm's
tool approaches along (docs/six_axis.md). Six-axis reachability is checked with `robotour
validate` on the job instead (pose IK with every sampled tool rotation).

--check-reach ROBOT verifies with the closed-form inverse kinematics of the elbow family that
every point has a configuration on the requested branch inside the joint limits, and exits
non-zero otherwise, so a committed job never fails `robotour validate` for reachability.

The committed sets were made with (run from the repository root):
  scripts/generate_points.py --n 10  --seed 10  --check-reach elbow3 --out jobs/points/task10.csv
  scripts/generate_points.py --n 25  --seed 25  --check-reach elbow3 --out jobs/points/task25.csv
  scripts/generate_points.py --n 50  --seed 50  --check-reach elbow3 --out jobs/points/task50.csv
  scripts/generate_points.py --n 100 --seed 100 --check-reach elbow3 --out jobs/points/task100.csv
  scripts/generate_points.py --n 10 --seed 560 --plane-x 0.5 --y-range -0.3 0.3 \
      --z-range -0.2 0.3 --check-reach puma560 --out jobs/points/puma560_demo.csv
  scripts/generate_points.py --n 20 --seed 20 --tilt-deg 15 --decimals 6 --y-range -0.5 0.5 \
      --check-reach elbow3 --out jobs/points/tilted20.csv
  scripts/generate_points.py --n 40 --seed 13 --plane-x 0.45 --tilt-deg -20 --pivot-z -0.1 \
      --y-range -0.3 0.3 --z-range -0.35 0.15 --min-distance 0.05 --decimals 6 --normals \
      --out jobs/points/puma560_6dof.csv
Run it with /usr/bin/python3 (Debian's, which has numpy).
"""
import argparse
import math
import sys

import numpy as np

# --- elbow3 (docs/robots.md): waist about z, shoulder at height 0.5 m, two 0.8 m links. -----------
ELBOW3_D1 = 0.5
ELBOW3_L2 = 0.8
ELBOW3_L3 = 0.8
ELBOW3_LOWER = np.radians([-170.0, -90.0, -165.0])
ELBOW3_UPPER = np.radians([170.0, 150.0, 165.0])

# --- puma560: standard DH, Corke's parameters; the tip is the wrist centre. -------------------
PUMA_A2, PUMA_A3, PUMA_D3, PUMA_D4 = 0.4318, 0.0203, 0.15005, 0.4318
PUMA_DH = [  # (a, d, alpha) of links 1..3
    (0.0, 0.0, math.pi / 2),
    (PUMA_A2, 0.0, 0.0),
    (PUMA_A3, PUMA_D3, -math.pi / 2),
]
# Joint limits of Corke's mdl_puma560 (docs/robots.md gives none for the preset; these are the
# published ones, so a point that passes here is reachable by the real arm).
PUMA_LOWER = np.radians([-160.0, -45.0, -225.0])
PUMA_UPPER = np.radians([160.0, 225.0, 45.0])


def wrap_angle(a):
    """Maps an angle to (−π, π]."""
    return math.atan2(math.sin(a), math.cos(a))


def elbow3_tip(q):
    r = ELBOW3_L2 * math.cos(q[1]) + ELBOW3_L3 * math.cos(q[1] + q[2])
    return np.array([r * math.cos(q[0]), r * math.sin(q[0]),
                     ELBOW3_D1 + ELBOW3_L2 * math.sin(q[1]) + ELBOW3_L3 * math.sin(q[1] + q[2])])


def elbow3_elbow(q):
    r = ELBOW3_L2 * math.cos(q[1])
    return np.array([r * math.cos(q[0]), r * math.sin(q[0]), ELBOW3_D1 + ELBOW3_L2 * math.sin(q[1])])


def dh_matrix(a, d, alpha, theta):
    ct, st, ca, sa = math.cos(theta), math.sin(theta), math.cos(alpha), math.sin(alpha)
    return np.array([[ct, -st * ca, st * sa, a * ct],
                     [st, ct * ca, -ct * sa, a * st],
                     [0.0, sa, ca, d],
                     [0.0, 0.0, 0.0, 1.0]])


def puma_frames(q):
    """World transforms of DH frames 1..3 for joint angles q (3)."""
    t = np.eye(4)
    frames = []
    for (a, d, alpha), theta in zip(PUMA_DH, q):
        t = t @ dh_matrix(a, d, alpha, theta)
        frames.append(t)
    return frames


def puma_tip(q):
    """Wrist centre: frame 4's origin, d4 along frame 3's z axis (independent of q4..q6)."""
    return (puma_frames(q)[2] @ np.array([0.0, 0.0, PUMA_D4, 1.0]))[:3]


def puma_elbow(q):
    return puma_frames(q)[1][:3, 3]


def classify(p, q, shoulder, elbow_fn):
    """Names a configuration as docs/robots.md does: front/back of the point's azimuth, elbow up/down."""
    azimuth = math.atan2(p[1], p[0])
    side = "front" if abs(wrap_angle(q[0] - azimuth)) <= math.pi / 2 else "back"
    # Up: the elbow lies above the straight line from the shoulder to the target.
    e = elbow_fn(q) - shoulder
    t = p - shoulder
    horizontal = np.hypot(t[0], t[1])
    e_horizontal = np.hypot(e[0], e[1])
    line_z = t[2] * (e_horizontal / horizontal) if horizontal > 1e-12 else e[2]
    return side + ("_up" if e[2] > line_z else "_down")


def elbow3_ik(p):
    """All elbow3 configurations (branch name → q) reaching p within the joint limits."""
    x, y, z = p
    rho = math.hypot(x, y)
    h = z - ELBOW3_D1
    c3 = (rho * rho + h * h - ELBOW3_L2 ** 2 - ELBOW3_L3 ** 2) / (2 * ELBOW3_L2 * ELBOW3_L3)
    if abs(c3) > 1.0:
        return {}
    solutions = {}
    for q1, r in ((math.atan2(y, x), rho), (wrap_angle(math.atan2(y, x) + math.pi), -rho)):
        for sign in (1.0, -1.0):
            q3 = sign * math.acos(c3)
            q2 = math.atan2(h, r) - math.atan2(ELBOW3_L3 * math.sin(q3), ELBOW3_L2 + ELBOW3_L3 * math.cos(q3))
            q = np.array([q1, wrap_angle(q2), q3])
            if np.all(q >= ELBOW3_LOWER) and np.all(q <= ELBOW3_UPPER):
                assert np.allclose(elbow3_tip(q), p, atol=1e-9)
                solutions[classify(p, q, np.array([0.0, 0.0, ELBOW3_D1]), elbow3_elbow)] = q
    return solutions


def puma_reach_interval():
    """Distance from the shoulder the wrist centre can have once the d3 offset is removed."""
    forearm = math.hypot(PUMA_A3, PUMA_D4)
    return abs(PUMA_A2 - forearm), PUMA_A2 + forearm


def puma_ik(p):
    """All PUMA 560 wrist-centre configurations (branch name → q) within Corke's joint limits."""
    px, py, pz = p
    rho2 = px * px + py * py
    if rho2 < PUMA_D3 ** 2:
        return {}
    lo, hi = puma_reach_interval()
    reach = math.sqrt(rho2 - PUMA_D3 ** 2 + pz * pz)
    if not lo <= reach <= hi:
        return {}
    solutions = {}
    rho = math.sqrt(rho2)
    for q1 in (math.atan2(py, px) + math.asin(PUMA_D3 / rho),
               math.atan2(py, px) + math.pi - math.asin(PUMA_D3 / rho)):
        q1 = wrap_angle(q1)
        radial = px * math.cos(q1) + py * math.sin(q1)  # in-plane horizontal distance, signed
        r = math.hypot(radial, pz)
        cos_psi = (PUMA_A2 ** 2 - PUMA_D4 ** 2 - PUMA_A3 ** 2 + radial ** 2 + pz ** 2) / (2 * PUMA_A2 * r)
        psi = math.acos(max(-1.0, min(1.0, cos_psi)))
        for sign in (1.0, -1.0):
            q2 = math.atan2(pz, radial) + sign * psi
            num = math.cos(q2) * radial + math.sin(q2) * pz - PUMA_A2
            den = math.cos(q2) * pz - math.sin(q2) * radial
            q3 = math.atan2(PUMA_A3, PUMA_D4) - math.atan2(num, den)
            q = np.array([q1, q2, q3])
            # Bring each angle into the joint range where a 2π shift allows it (q2, q3 span > 180°).
            for j in range(3):
                while q[j] > PUMA_UPPER[j]:
                    q[j] -= 2 * math.pi
                while q[j] < PUMA_LOWER[j]:
                    q[j] += 2 * math.pi
            if not np.allclose(puma_tip(q), p, atol=1e-9):
                raise AssertionError(f"PUMA IK round trip failed for {p}: q = {q}")
            if np.all(q >= PUMA_LOWER) and np.all(q <= PUMA_UPPER):
                solutions[classify(p, q, np.zeros(3), puma_elbow)] = q
    return solutions


IK_SOLVERS = {"elbow3": elbow3_ik, "puma560": puma_ik}


def plane_frame(plane_x, tilt_deg, pivot_z):
    """(point, normal, up) of the work plane: x = plane_x tilted by tilt_deg about y at pivot_z."""
    t = math.radians(tilt_deg)
    point = np.array([plane_x, 0.0, pivot_z if tilt_deg else 0.0])
    return point, np.array([math.cos(t), 0.0, math.sin(t)]), np.array([-math.sin(t), 0.0, math.cos(t)])


def draw_points(n, seed, plane_x, y_range, z_range, min_distance, decimals=4, tilt_deg=0.0, pivot_z=0.6,
                max_draws=100000):
    rng = np.random.default_rng(seed)
    centre, _, up = plane_frame(plane_x, tilt_deg, pivot_z)
    points = []
    for _ in range(max_draws):
        if len(points) == n:
            break
        y, z = rng.uniform(*y_range), rng.uniform(*z_range)
        if tilt_deg:
            p = centre + np.array([0.0, y, 0.0]) + (z - pivot_z) * up
        else:
            p = np.array([plane_x, y, z])
        p = p.round(decimals)
        if all(np.linalg.norm(p - other) >= min_distance for other in points):
            points.append(p)
    if len(points) < n:
        raise SystemExit(f"generate_points: only {len(points)} of {n} points fit {min_distance} m apart")
    return np.array(points)


def check_reach(points, robot, branch):
    """Returns a list of messages, one per point that has no configuration on `branch`."""
    problems = []
    for i, p in enumerate(points):
        branches = IK_SOLVERS[robot](p)
        if branch not in branches:
            problems.append(f"point {i + 1} {tuple(p)}: no {branch} configuration "
                            f"(reachable branches: {sorted(branches) or 'none'})")
    return problems


def write_csv(path, points, decimals=4, normal=None):
    """Writes the points; with `normal` (the surface normal, unit) each row carries it too."""
    with open(path, "w", encoding="utf-8") as f:
        f.write("x,y,z\n" if normal is None else "x,y,z,nx,ny,nz\n")
        for p in points:
            cells = [f"{c:.{decimals}f}" for c in p]
            if normal is not None:
                cells += [repr(float(c) + 0.0) for c in normal]  # + 0.0: no "-0.0"
            f.write(",".join(cells) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--n", type=int, required=True, help="number of points")
    ap.add_argument("--seed", type=int, required=True, help="numpy default_rng seed")
    ap.add_argument("--plane-x", type=float, default=1.0, help="work plane x (m), default 1.0")
    ap.add_argument("--y-range", type=float, nargs=2, default=(-0.6, 0.6), metavar=("MIN", "MAX"))
    ap.add_argument("--z-range", type=float, nargs=2, default=(0.1, 1.1), metavar=("MIN", "MAX"))
    ap.add_argument("--tilt-deg", type=float, default=0.0, help="tilt of the plane about y (degrees)")
    ap.add_argument("--pivot-z", type=float, default=0.6, help="height of the tilt axis (m), default 0.6")
    ap.add_argument("--decimals", type=int, default=4, help="decimals written per coordinate, default 4")
    ap.add_argument("--min-distance", type=float, default=0.05, help="minimum spacing (m)")
    ap.add_argument("--check-reach", choices=sorted(IK_SOLVERS), help="verify IK reachability")
    ap.add_argument("--branch", default="front_up", help="IK branch required by --check-reach")
    ap.add_argument("--normals", action="store_true", help="add the surface normal columns nx,ny,nz")
    ap.add_argument("--out", required=True, help="CSV file to write (header x,y,z)")
    args = ap.parse_args()

    points = draw_points(args.n, args.seed, args.plane_x, args.y_range, args.z_range, args.min_distance,
                         args.decimals, args.tilt_deg, args.pivot_z)
    if args.check_reach:
        problems = check_reach(points, args.check_reach, args.branch)
        if problems:
            print(f"generate_points: {len(problems)} point(s) unreachable by {args.check_reach}:",
                  file=sys.stderr)
            for msg in problems:
                print("  " + msg, file=sys.stderr)
            return 1
    surface_normal = -plane_frame(args.plane_x, args.tilt_deg, args.pivot_z)[1] if args.normals else None
    write_csv(args.out, points, args.decimals, surface_normal)
    print(f"generate_points: wrote {len(points)} points to {args.out}")
    if args.tilt_deg:
        point, normal, _ = plane_frame(args.plane_x, args.tilt_deg, args.pivot_z)
        offsets = [float(normal @ (p - point)) for p in points]
        print(f"generate_points: plane point {point.tolist()}, normal {[repr(float(c)) for c in normal]}; "
              f"rounding puts the points {min(offsets):.3g} .. {max(offsets):.3g} m off it")
    return 0


if __name__ == "__main__":
    sys.exit(main())
