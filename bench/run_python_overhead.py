#!/usr/bin/python3
"""The Python binding's overhead (bench/RESULTS.md): robotour.transfer() against the same C++ call
(bench_api's BM_SolveTransfer, same pair, grid N = 50), and solve_matrix() against
`robotour matrix` on the same configurations.

    PYTHONPATH=build/python /usr/bin/python3 bench/run_python_overhead.py build [REPEATS]
"""
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

import robotour

QA, QB = np.array([0.3, 0.6, -1.0]), np.array([-0.5, 1.1, -0.4])


def python_transfer_ms(repeats, **settings):
    robot = robotour.Robot("elbow3")
    robotour.transfer(robot, QA, QB, **settings)  # warm
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        robotour.transfer(robot, QA, QB, **settings)
        times.append((time.perf_counter() - t0) * 1e3)
    return statistics.median(times), min(times)


def cpp_transfer_ms(build, repeats):
    out = subprocess.run([f"{build}/bench/bench_api", "--benchmark_format=json",
                          f"--benchmark_repetitions={repeats}", "--benchmark_min_time=0.01"],
                         capture_output=True, text=True, check=True).stdout
    rows = json.loads(out)["benchmarks"]
    pick = lambda name, agg: next(r["real_time"] for r in rows if r["name"].startswith(name) and
                                  r.get("aggregate_name") == agg)
    return {arg: (pick(f"BM_SolveTransfer/{arg}", "median"), pick(f"BM_SolveTransfer/{arg}", "mean"))
            for arg in (1, 0)}


def matrix_seconds(build, n):
    """robotour matrix on a job of n paper-plane points against solve_matrix on its configurations."""
    rng = np.random.default_rng(1)
    with tempfile.TemporaryDirectory() as work:
        pts = np.column_stack([np.ones(n), rng.uniform(-0.6, 0.6, n), rng.uniform(-0.2, 0.5, n)])
        np.savetxt(f"{work}/points.csv", pts, delimiter=",", header="x,y,z", comments="", fmt="%.6f")
        job = f"{work}/job.yaml"
        with open(job, "w") as f:
            f.write("name: overhead\nrobot: {model: elbow3}\ntask: {points: points.csv, ik: front_up}\n"
                    "obstacles:\n  - plane: {point: [1.0, 0.0, 0.0], normal: [1.0, 0.0, 0.0]}\n"
                    f"output: {{dir: {work}/out, cache: none}}\n")
        t0 = time.perf_counter()
        subprocess.run([f"{build}/robotour", "matrix", job, "--threads", "2", "--progress", "never"], check=True,
                       capture_output=True)
        cli = time.perf_counter() - t0
        robot = robotour.Robot.from_job(job)
        configs = np.array([robot.ik(p)[0][1] for p in pts])  # front_up is the first branch
        t0 = time.perf_counter()
        robotour.solve_matrix(robot, configs, obstacles=robotour.Obstacles.from_job(job), threads=2)
        return cli, time.perf_counter() - t0


def main():
    build = sys.argv[1]
    repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 30
    cpp = cpp_transfer_ms(build, repeats)
    for arg, label, settings in ((1, "optimised path", {}), (0, "straight line", {"straight_only": True})):
        med, best = python_transfer_ms(repeats, **settings)
        print(f"transfer ({label}, N = 50): Python median {med:.3f} ms (min {best:.3f}), C++ median "
              f"{cpp[arg][0]:.3f} ms (mean {cpp[arg][1]:.3f}); extra {100 * (med / cpp[arg][0] - 1):+.2f} %")
    for n in (20, 40):
        cli, py = matrix_seconds(build, n)
        print(f"matrix of {n} points ({n * (n - 1)} transfers, 2 threads): robotour matrix {cli:.2f} s, "
              f"solve_matrix {py:.2f} s ({100 * (py / cli - 1):+.1f} %)")


if __name__ == "__main__":
    main()
