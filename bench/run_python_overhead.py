#!/usr/bin/python3
"""The Python binding's overhead (bench/RESULTS.md): robotour.transfer() against the same C++ call
(bench_api's BM_SolveTransfer, same pair, grid N = 50), and solve_matrix() against
`robotour matrix` on the same configurations.

    PYTHONPATH=build/python /usr/bin/python3 bench/run_python_overhead.py build [ROUNDS]
"""
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

import robotour

QA, QB = np.array([0.3, 0.6, -1.0]), np.array([-0.5, 1.1, -0.4])


def python_transfer_ms(calls, **settings):
    """The fastest of `calls` robotour.transfer() calls, ms (on a shared machine noise only adds)."""
    robot = robotour.Robot("elbow3")
    robotour.transfer(robot, QA, QB, **settings)  # warm
    times = []
    for _ in range(calls):
        t0 = time.perf_counter()
        robotour.transfer(robot, QA, QB, **settings)
        times.append((time.perf_counter() - t0) * 1e3)
    return min(times)


def cpp_transfer_ms(build, calls):
    """The fastest of bench_api's repetitions of the same call, ms, per argument (1: optimised, 0: straight)."""
    out = subprocess.run([f"{build}/bench/bench_api", "--benchmark_format=json",
                          f"--benchmark_repetitions={calls}", "--benchmark_min_time=0.001"],
                         capture_output=True, text=True, check=True).stdout
    rows = [r for r in json.loads(out)["benchmarks"] if r.get("run_type") == "iteration"]
    return {arg: min(r["real_time"] for r in rows if r["name"].startswith(f"BM_SolveTransfer/{arg}")) for arg in (1, 0)}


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
        out = subprocess.run([f"{build}/robotour", "matrix", job, "--threads", "2", "--progress", "never"], check=True,
                             capture_output=True, text=True).stdout
        cli = time.perf_counter() - t0
        # The CLI's own figure for the matrix stage alone: "transfers: ... (S s)".
        stage = float(re.search(r"^transfers: .*\(([0-9.]+) s\)", out, re.M).group(1))
        robot = robotour.Robot.from_job(job)
        configs = np.array([dict(robot.ik(p))["front_up"] for p in pts])  # the job's task.ik
        t0 = time.perf_counter()
        robotour.solve_matrix(robot, configs, obstacles=robotour.Obstacles.from_job(job), threads=2)
        return cli, stage, time.perf_counter() - t0


def main():
    build = sys.argv[1]
    rounds = int(sys.argv[2]) if len(sys.argv) > 2 else 10
    # Rounds alternate the C++ program and the module, so both see the same machine load; each
    # round keeps its fastest call, the figures are the median of the rounds.
    cpp = {1: [], 0: []}
    py = {1: [], 0: []}
    for _ in range(rounds):
        c = cpp_transfer_ms(build, 20)
        for arg in (1, 0):
            cpp[arg].append(c[arg])
        py[1].append(python_transfer_ms(20))
        py[0].append(python_transfer_ms(20, straight_only=True))
    for arg, label in ((1, "optimised path"), (0, "straight line")):
        p, c = statistics.median(py[arg]), statistics.median(cpp[arg])
        print(f"transfer ({label}, N = 50): Python {p:.4f} ms, C++ {c:.4f} ms (medians of {rounds} rounds' fastest "
              f"calls); extra {1e3 * (p - c):+.1f} us = {100 * (p / c - 1):+.2f} %")
    for n in (20, 40):
        runs = [matrix_seconds(build, n) for _ in range(3)]  # the fastest of three, each
        cli, stage, pyt = (min(r[k] for r in runs) for k in range(3))
        print(f"matrix of {n} points ({n * (n - 1)} transfers, 2 threads, fastest of 3): robotour matrix {cli:.2f} s "
              f"(the process; its matrix stage {stage:.2f} s), solve_matrix {pyt:.2f} s "
              f"({100 * (pyt / stage - 1):+.1f} % against the stage)")


if __name__ == "__main__":
    main()
