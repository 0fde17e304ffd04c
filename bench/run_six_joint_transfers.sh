#!/usr/bin/env bash
# Path-optimised transfers of the six-joint PUMA 560 (12 Hermite slopes) against the same arm with
# its wrist locked (6 slopes): solve time per pair (median, p90, max), status counts and
# the verified gain over the straight joint line, from `robotour transfer --json` (default settings,
# no obstacles, one process per pair, one thread).
#   bench/run_six_joint_transfers.sh [PAIRS]      (default 20)
# The pairs are pseudo-random configurations inside the joint limits (fixed seed); the locked
# model gets the same first three joint angles (its wrist at 0). Run pinned: taskset -c 1.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="$root/build/robotour"
pairs="${1:-20}"
python3 - "$bin" "$pairs" <<'EOF'
import json, math, random, statistics, subprocess, sys

binary, pairs = sys.argv[1], int(sys.argv[2])
rng = random.Random(13)
# Inside Corke's qlim with a margin, and away from the folded elbow (q3 near 0 or -180 degrees).
lo = [-2.4, 0.2, -2.6, -1.5, -1.4, -3.0]
hi = [2.4, 1.6, -0.8, 2.5, 1.4, 3.0]


def solve(robot, qa, qb):
    fmt = lambda q: ",".join(f"{v:.6f}" for v in q)  # noqa: E731
    out = subprocess.run([binary, "transfer", "--robot", robot, "--qa", fmt(qa), "--qb", fmt(qb), "--json"],
                         capture_output=True, text=True)
    if out.returncode not in (0, 3):
        raise SystemExit(f"{robot}: exit {out.returncode}: {out.stderr.strip()}")
    return json.loads(out.stdout)


rows = {"puma560": [], "puma560_6dof": []}
for _ in range(pairs):
    qa = [rng.uniform(a, b) for a, b in zip(lo, hi)]
    qb = [rng.uniform(a, b) for a, b in zip(lo, hi)]
    rows["puma560_6dof"].append(solve("puma560_6dof", qa, qb))
    rows["puma560"].append(solve("puma560", qa[:3], qb[:3]))

print(f"{'robot':<14} {'pairs':>5} {'median_ms':>10} {'p90_ms':>8} {'max_ms':>8} {'statuses':<24} {'gain_median_%':>13}")
medians = {}
for robot, results in rows.items():
    ms = sorted(1e3 * r["solve_seconds"] for r in results)
    statuses = {}
    for r in results:
        statuses[r["status"]] = statuses.get(r["status"], 0) + 1
    gains = [100.0 * (1.0 - r["time"] / r["straight_time"]) for r in results
             if r["time"] is not None and r["straight_time"] not in (None, 0.0)]
    medians[robot] = statistics.median(ms)
    p90 = ms[min(len(ms) - 1, math.ceil(0.9 * len(ms)) - 1)]
    print(f"{robot:<14} {len(ms):>5} {medians[robot]:>10.1f} {p90:>8.1f} {ms[-1]:>8.1f} "
          f"{','.join(f'{k}:{v}' for k, v in sorted(statuses.items())):<24} "
          f"{statistics.median(gains) if gains else float('nan'):>13.2f}")
print(f"median ratio six joints / wrist locked: {medians['puma560_6dof'] / medians['puma560']:.2f}")
EOF
