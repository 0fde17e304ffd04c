#!/usr/bin/python3
"""TEST FIXTURE GENERATOR: writes a synthetic but self-consistent results.h5 + summary.json.

This is not robotour's solver. It lets the report renderer (scripts/report.py) and its checker
(scripts/check_report.py) be tested without the engine, against the documented output schemas
"robotour.results/1" and "robotour.summary/1" (docs/formats.md).

The numbers are plausible rather than true: each transfer follows the straight joint line with a
trapezoidal time scaling under per-joint velocity and (made-up) acceleration bounds, slowed by a
random factor in [1, 1.3] per pair (a stand-in for the configuration-dependent dynamics, so the
three tours differ); the torque is a made-up diagonal inertia times q̈ plus elbow3's exact
gravity, and `straight_time` pretends the path optimiser found a 0–8 % gain. Tours are exact
optima up to 9 points (exhaustive search over orders with an exact configuration decode) and
nearest neighbour + 2-opt beyond; min_time falls back to a baseline tour that is faster, as the
engine's GA (seeded with the baselines) would, so it is never worse than either.

  /usr/bin/python3 scripts/make_synthetic_results.py OUTDIR [--points random|paper8] [--n 8]
      [--tour closed|open] [--ik front_up|all] [--failed K] [--from-cache FRACTION] [--seed S]
(With the paper8 points this simple time model makes all three tours the same perimeter tour, so
the default is 8 random points on the paper's work plane, for which the tours differ.)
"""
import argparse
import itertools
import json
import math
import os
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import generate_points as gp  # noqa: E402  (elbow3 IK and FK live there)

PAPER8 = np.array([
    [1.0, -0.55, 0.20], [1.0, -0.05, 0.15], [1.0, 0.50, 0.25], [1.0, -0.60, 0.75],
    [1.0, 0.55, 0.70], [1.0, 0.05, 0.65], [1.0, -0.30, 1.10], [1.0, 0.35, 1.05]])
TORQUE_LIMITS = np.array([140.0, 140.0, 50.0])
VELOCITY_LIMITS = np.array([3.0, 3.0, 3.5])
ACCEL_LIMITS = np.array([6.0, 5.0, 10.0])      # fixture only: stands in for the torque bound
EFFECTIVE_INERTIA = np.array([4.0, 4.0, 1.0])  # fixture only: τ = I q̈ + g(q)
METHODS = ("min_time", "min_distance", "min_angle")


def elbow3_gravity(q):
    """Exact elbow3 gravity torques (docs/robots.md: 8 kg + 4 kg rods, 2 kg tool)."""
    g = 9.81
    c2, c23 = math.cos(q[1]), math.cos(q[1] + q[2])
    tau3 = g * (4.0 * 0.4 + 2.0 * 0.8) * c23
    tau2 = g * (8.0 * 0.4 + 6.0 * 0.8) * c2 + tau3
    return np.array([0.0, tau2, tau3])


def slowdown(a, b, seed):
    """Deterministic per-pair time stretch in [1, 1.3], the same for a→b and b→a."""
    lo, hi = min(a, b), max(a, b)
    return 1.0 + 0.3 * np.random.default_rng([seed, lo, hi]).random()


def trapezoid(qa, qb):
    """Minimum-time trapezoidal scaling of s ∈ [0, 1] on the straight line: (T, s_acc, s_vel)."""
    d = np.abs(qb - qa)
    moving = d > 1e-12
    if not moving.any():
        return 0.0, 1.0, 1.0
    acc = np.min(ACCEL_LIMITS[moving] / d[moving])
    vel = np.min(VELOCITY_LIMITS[moving] / d[moving])
    if vel * vel / acc >= 1.0:  # never reaches the velocity bound: bang-bang
        return 2.0 * math.sqrt(1.0 / acc), acc, math.sqrt(acc)
    return 1.0 / vel + vel / acc, acc, vel


def scaling(t, total, acc, vel):
    """s, ṡ, s̈ of the trapezoid at times t."""
    t_acc = vel / acc
    s = np.empty_like(t)
    sd = np.empty_like(t)
    sdd = np.empty_like(t)
    rise = t < t_acc
    fall = t > total - t_acc
    cruise = ~(rise | fall)
    s[rise], sd[rise], sdd[rise] = 0.5 * acc * t[rise] ** 2, acc * t[rise], acc
    s[cruise] = 0.5 * vel * t_acc + vel * (t[cruise] - t_acc)
    sd[cruise], sdd[cruise] = vel, 0.0
    r = total - t[fall]
    s[fall], sd[fall], sdd[fall] = 1.0 - 0.5 * acc * r ** 2, acc * r, -acc
    return s, sd, sdd


def tip_path_length(qa, qb, samples=200):
    s = np.linspace(0.0, 1.0, samples)
    tips = np.array([gp.elbow3_tip(qa + si * (qb - qa)) for si in s])
    return float(np.sum(np.linalg.norm(np.diff(tips, axis=0), axis=1)))


def best_tour(cost, clusters, closed):
    """Exact GTSP optimum of `cost` [K,K] by enumerating point orders (vectorised), each decoded
    optimally over the configurations by dynamic programming. Returns (order, configs)."""
    n = len(clusters)
    width = max(len(c) for c in clusters)
    # C[a, ka, b, kb]: cost from configuration ka of point a to kb of point b (inf if absent).
    padded = np.full((n, width), -1)
    for p, members in enumerate(clusters):
        padded[p, :len(members)] = members
    c = np.full((n, width, n, width), np.inf)
    for a, ka, b, kb in itertools.product(range(n), range(width), range(n), range(width)):
        if padded[a, ka] >= 0 and padded[b, kb] >= 0 and a != b:
            c[a, ka, b, kb] = cost[padded[a, ka], padded[b, kb]]
    rest = range(1, n) if closed else range(n)
    perms = np.array([((0,) + p) if closed else p for p in itertools.permutations(rest)])
    best = (np.inf, None, None)
    # A closed tour is decoded once per configuration of its fixed first point (the return leg
    # depends on it); an open tour may start in any configuration of its first point.
    for k0 in (range(width) if closed else [None]):
        if k0 is None:
            value = np.where(padded[perms[:, 0]] >= 0, 0.0, np.inf)
        elif padded[0, k0] < 0:
            continue
        else:
            value = np.full((len(perms), width), np.inf)
            value[:, k0] = 0.0
        back = []
        for i in range(n - 1):
            step = c[perms[:, i], :, perms[:, i + 1], :]  # [P, K, K]
            total = value[:, :, None] + step
            back.append(np.argmin(total, axis=1))
            value = np.min(total, axis=1)
        if closed:
            value = value + c[perms[:, -1], :, perms[:, 0], k0]
        p_idx, k_last = np.unravel_index(int(np.argmin(value)), value.shape)
        if value[p_idx, k_last] < best[0]:
            ks = [int(k_last)]
            for b in reversed(back):
                ks.append(int(b[p_idx, ks[-1]]))
            ks.reverse()
            order = perms[p_idx].tolist()
            best = (value[p_idx, k_last], order, [int(padded[o, kk]) for o, kk in zip(order, ks)])
    if best[1] is None or not np.isfinite(best[0]):
        raise SystemExit("make_synthetic_results: no feasible tour (too many failed pairs)")
    return best[1], best[2]


def decode_configs(order, cost, clusters, closed):
    """Optimal configuration choice for a fixed point order (used to time the distance baseline)."""
    best = (np.inf, None)
    for start in clusters[order[0]]:
        value = {start: (0.0, [start])}
        for p in order[1:]:
            value = {kb: min(((v + cost[ka, kb], path + [kb]) for ka, (v, path) in value.items()),
                             key=lambda x: x[0]) for kb in clusters[p]}
        for kb, (v, path) in value.items():
            total = v + (cost[kb, start] if closed else 0.0)
            if total < best[0]:
                best = (total, path)
    return best[1]


def heuristic_tour(cost, clusters, closed):
    """Nearest neighbour + 2-opt over the points (each pair costed by its cheapest configurations),
    then the exact configuration decode. For the fixture's symmetric matrices beyond 9 points."""
    n = len(clusters)
    point_cost = np.array([[0.0 if a == b else cost[np.ix_(clusters[a], clusters[b])].min()
                            for b in range(n)] for a in range(n)])
    order, left = [0], set(range(1, n))
    while left:
        nxt = min(left, key=lambda b: point_cost[order[-1], b])
        order.append(nxt)
        left.remove(nxt)
    improved = True
    while improved:
        improved = False
        for i in range(n - 1):
            for j in range(i + 2, n if closed else n - 1):
                a, b, c = order[i], order[i + 1], order[j]
                d = order[(j + 1) % n]
                if closed and (j + 1) % n == i:
                    continue
                if point_cost[a, c] + point_cost[b, d] < point_cost[a, b] + point_cost[c, d] - 1e-12:
                    order[i + 1:j + 1] = reversed(order[i + 1:j + 1])
                    improved = True
    return order, decode_configs(order, cost, clusters, closed)


def transfers_of(configs, closed):
    pairs = list(zip(configs[:-1], configs[1:]))
    return pairs + [(configs[-1], configs[0])] if closed else pairs


def build(args):
    if args.points == "paper8":
        points = PAPER8
    else:
        points = gp.draw_points(args.n, args.seed, 1.0, (-0.6, 0.6), (0.1, 1.1), 0.05)
    rng = np.random.default_rng(args.seed)
    closed = args.tour == "closed"

    q, point_of, branch_of = [], [], []
    for i, p in enumerate(points):
        for name, qi in sorted(gp.elbow3_ik(p).items()):
            if args.ik == "all" or name == args.ik:
                q.append(qi)
                point_of.append(i)
                branch_of.append(name)
    q = np.array(q)
    k = len(q)
    clusters = [[c for c in range(k) if point_of[c] == p] for p in range(len(points))]
    if any(not c for c in clusters):
        raise SystemExit("make_synthetic_results: a point has no configuration on the branch")

    time = np.zeros((k, k))
    straight = np.zeros((k, k))
    length = np.zeros((k, k))
    angular = np.zeros((k, k))
    status = np.full((k, k), "degenerate", dtype=object)
    for a in range(k):
        for b in range(a + 1, k):
            t = trapezoid(q[a], q[b])[0] * slowdown(a, b, args.seed)
            gain = rng.uniform(0.0, 0.08)
            time[a, b] = time[b, a] = t
            straight[a, b] = straight[b, a] = t / (1.0 - gain)
            length[a, b] = length[b, a] = tip_path_length(q[a], q[b])
            angular[a, b] = angular[b, a] = float(np.sum(np.abs(q[b] - q[a])))
            status[a, b] = status[b, a] = "optimal" if gain > 0.005 else "straight"
    off_diagonal = [(a, b) for a in range(k) for b in range(a + 1, k) if point_of[a] != point_of[b]]
    for idx in rng.choice(len(off_diagonal), size=args.failed, replace=False):
        a, b = off_diagonal[idx]
        time[a, b] = time[b, a] = straight[a, b] = straight[b, a] = np.inf
        status[a, b] = status[b, a] = "infeasible"

    task_distance = np.linalg.norm(points[:, None] - points[None], axis=2)
    config_distance = task_distance[np.ix_(point_of, point_of)]
    solve = best_tour if len(points) <= 9 else heuristic_tour
    tours = {"min_time": solve(time, clusters, closed)}
    order, _ = solve(config_distance, clusters, closed)
    tours["min_distance"] = (order, decode_configs(order, time, clusters, closed))
    tours["min_angle"] = solve(np.where(np.isfinite(time), angular, np.inf), clusters, closed)

    def total_time(tour):
        return sum(time[a, b] for a, b in transfers_of(tour[1], closed))
    for baseline in ("min_distance", "min_angle"):
        if total_time(tours[baseline]) < total_time(tours["min_time"]):
            tours["min_time"] = tours[baseline]

    method_data = {}
    for method, (order, configs) in tours.items():
        legs = transfers_of(configs, closed)
        tt = [float(time[a, b]) for a, b in legs]
        tl = [float(length[a, b]) for a, b in legs]
        method_data[method] = {
            "order": [int(o) for o in order], "configs": [int(c) for c in configs],
            "branches": [branch_of[c] for c in configs],
            "total_time": float(sum(tt)), "path_length": float(sum(tl)),
            "angular_travel": float(sum(angular[a, b] for a, b in legs)),
            "transfer_times": tt, "transfer_lengths": tl}
    if not math.isfinite(method_data["min_distance"]["total_time"]):
        raise SystemExit("make_synthetic_results: the distance baseline uses a failed pair; change --seed")
    return points, q, point_of, branch_of, time, straight, length, angular, status, method_data, closed, rng


def sample_trajectory(q, legs, rate, seed):
    ts, seg, qs, qds, qdds = [], [], [], [], []
    start = 0.0
    for i, (a, b) in enumerate(legs):
        base, acc, vel = trapezoid(q[a], q[b])
        alpha = slowdown(a, b, seed)
        total = alpha * base
        t = np.append(np.arange(0.0, total, 1.0 / rate), total)
        # Slowing the trapezoid down uniformly by α scales ṡ by 1/α and s̈ by 1/α².
        s, sd, sdd = scaling(t / alpha, base, acc, vel)
        sd, sdd = sd / alpha, sdd / alpha ** 2
        d = q[b] - q[a]
        ts.append(start + t)
        seg.append(np.full(len(t), i, dtype=np.int32))
        qs.append(q[a] + s[:, None] * d)
        qds.append(sd[:, None] * d)
        qdds.append(sdd[:, None] * d)
        start += total
    qv, qdd = np.vstack(qs), np.vstack(qdds)
    tau = EFFECTIVE_INERTIA * qdd + np.array([elbow3_gravity(x) for x in qv])
    tip = np.array([gp.elbow3_tip(x) for x in qv])
    return np.concatenate(ts), np.concatenate(seg), qv, np.vstack(qds), qdd, tau, tip


SYNTHETIC_EPOCH = 10  # generations between two epoch boundaries (sequence.migration_interval)
SYNTHETIC_BOUND_FRACTION = 0.97  # the lower bound, as a fraction of the min_time tour's time


def convergence_curves(rng, best, seeded, islands=4, generations=120):
    """Best cost per generation per island; islands start from the seeded (baseline) tours."""
    curves = np.empty((islands, generations))
    for i in range(islands):
        value = best + (seeded - best) * rng.uniform(0.8, 1.0)
        for g in range(generations):
            if rng.random() < 0.15:
                value = best + (value - best) * rng.uniform(0.3, 0.9)
            curves[i, g] = value
    curves[0, generations // 2:] = best  # one island finds the optimum, then the run stalls
    return curves


def write(outdir, args):
    points, q, point_of, branch_of, time, straight, length, angular, status, methods, closed, rng = build(args)
    k = len(q)
    os.makedirs(outdir, exist_ok=True)
    n = len(points)
    same_point = np.equal.outer(point_of, point_of)
    total_pairs = int(k * k - same_point.sum())
    failed = int(np.sum(~np.isfinite(time)))
    from_cache = (rng.random((k, k)) < args.from_cache) & ~same_point
    from_cache = from_cache | from_cache.T
    timing = {"ik_s": 0.0012, "matrix_s": 0.8421, "sequence_s": 0.5137}
    timing["total_s"] = sum(timing.values()) + 0.0316
    pairs = {"total": total_pairs, "solved": total_pairs - failed - int(from_cache.sum()),
             "from_cache": int(from_cache.sum()), "failed": failed}
    job = f"synthetic{n}_{args.tour}_{args.ik}"
    stop_reason = "stall: 60 generations without improvement"
    mt = methods["min_time"]["total_time"]
    improvement = {f"vs_{m}": (methods[m]["total_time"] - mt) / methods[m]["total_time"]
                   for m in ("min_distance", "min_angle")}
    rate = 500.0
    lower, upper = gp.ELBOW3_LOWER, gp.ELBOW3_UPPER

    str_t = h5py.string_dtype()
    with h5py.File(os.path.join(outdir, "results.h5"), "w") as f:
        f.attrs.update({"schema": "robotour.results/1", "version": "0.1.0 (synthetic fixture)",
                        "job": job, "robot": "elbow3", "seed": np.int64(args.seed), "threads": np.int64(2),
                        "stop_reason": stop_reason, "tour_kind": args.tour})
        f["points"] = points
        g = f.create_group("configurations")
        g["q"] = q
        g["point"] = np.array(point_of, dtype=np.int32)
        g.create_dataset("branch", data=np.array(branch_of, dtype=object), dtype=str_t)
        g = f.create_group("matrix")
        g["time"] = time
        g["straight_time"] = straight
        g.create_dataset("status", data=status, dtype=str_t)
        g["slopes"] = rng.normal(0.0, 0.5, (k, k, 6))
        g["iterations"] = rng.integers(5, 60, (k, k)).astype(np.int32)
        g["solve_seconds"] = rng.uniform(0.002, 0.02, (k, k))
        g["path_length"] = length
        g["angular_travel"] = angular
        g["from_cache"] = from_cache.astype(np.int8)
        for method, m in methods.items():
            t = f.create_group(f"tours/{method}")
            t.attrs.update({"total_time": m["total_time"], "path_length": m["path_length"],
                            "angular_travel": m["angular_travel"]})
            t["order"] = np.array(m["order"], dtype=np.int32)
            t["configs"] = np.array(m["configs"], dtype=np.int32)
            t["transfer_times"] = np.array(m["transfer_times"])
            t["transfer_lengths"] = np.array(m["transfer_lengths"])
        legs = transfers_of(methods["min_time"]["configs"], closed)
        t, seg, qv, qd, qdd, tau, tip = sample_trajectory(q, legs, rate, args.seed)
        g = f.create_group("trajectory")
        g.attrs["rate"] = rate
        for name, data in (("t", t), ("segment", seg), ("q", qv), ("qd", qd), ("qdd", qdd),
                           ("tau", tau), ("tip", tip)):
            g[name] = data
        g = f.create_group("robot")
        g.attrs.update({"name": "elbow3", "torque_limits": TORQUE_LIMITS,
                        "velocity_limits": VELOCITY_LIMITS, "lower": lower, "upper": upper})
        f["obstacles/planes"] = np.array([[1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0]])
        seeded = min(methods[m]["total_time"] for m in ("min_distance", "min_angle"))
        # A lower bound below the min_time tour, as a cluster 1-tree leaves one.
        bound = SYNTHETIC_BOUND_FRACTION * mt
        gap = {"tour_cost": mt, "lower_bound": bound, "gap": (mt - bound) / bound, "bound_method": "1-tree",
               "bound_iterations": 100, "candidate_bound": bound, "candidate_gap": (mt - bound) / bound}
        convergence = convergence_curves(rng, mt, seeded)
        f["ga/convergence"] = convergence
        # An epoch boundary every SYNTHETIC_EPOCH generations, at a made-up but increasing GA clock.
        epochs = np.arange(0, convergence.shape[1], SYNTHETIC_EPOCH, dtype=np.int32)
        f["ga/epoch_generation"] = epochs
        f["ga/epoch_seconds"] = 0.05 + 0.02 * epochs.astype(float)
        f.create_group("gap").attrs.update(gap)
        f.create_group("timing").attrs.update(timing)
        f.create_group("pairs").attrs.update(pairs)

    summary = {"schema": "robotour.summary/1", "version": "0.1.0 (synthetic fixture)", "job": job,
               "robot": "elbow3", "points": n, "configs": k, "tour": args.tour, "pairs": pairs,
               "methods": methods, "improvement": improvement, "timing": timing, "threads": 2,
               "seed": args.seed, "generations": int(convergence.shape[1]), "stop_reason": stop_reason, "gap": gap}
    with open(os.path.join(outdir, "summary.json"), "w", encoding="utf-8") as f:
        json.dump(summary, f, indent=2)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("outdir")
    ap.add_argument("--points", choices=("random", "paper8"), default="random",
                    help="random points on the paper's work plane (default) or the paper8 set")
    ap.add_argument("--n", type=int, default=8, help="number of random points")
    ap.add_argument("--tour", choices=("closed", "open"), default="closed")
    ap.add_argument("--ik", default="front_up", help="a branch name or 'all'")
    ap.add_argument("--failed", type=int, default=0, help="pairs to mark infeasible")
    ap.add_argument("--from-cache", type=float, default=0.0, help="fraction of pairs marked cached")
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    write(args.outdir, args)
    print(f"make_synthetic_results: wrote {args.outdir}/results.h5 and summary.json")
    return 0


if __name__ == "__main__":
    sys.exit(main())
