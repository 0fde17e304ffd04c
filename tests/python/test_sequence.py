"""sequence(): the CLI's `robotour tsp` on the same instance, and a TSPLIB optimum."""
import os
import subprocess
import sys

import numpy as np
import pytest

import robotour
from conftest import cli_error_line, cli_json


def optimum(source, name):
    # tests/data/tsplib/OPTIMA.tsv: name, type, dimension, optimal_length (tests/support/tsplib_optima.hpp)
    with open(f"{source}/tests/data/tsplib/OPTIMA.tsv") as f:
        for line in f.read().splitlines()[1:]:
            row = line.split()
            if row and row[0] == name:
                return float(row[3])
    raise KeyError(name)


@pytest.mark.parametrize("name", ["eil51.tsp", "br17.atsp"])
def test_tsplib_instance_matches_the_cli_and_reaches_its_optimum(source, name):
    path = f"{source}/tests/data/tsplib/{name}"
    problem = robotour.read_tsplib(path)
    r = robotour.sequence(problem["cost"], seed=3, threads=2)
    j = cli_json("tsp", path, "--seed", 3, "--threads", 2, "--json")
    assert r["cost"] == j["length"]
    assert [v + 1 for v in r["nodes"]] == j["tour"]
    assert r["cost"] == optimum(source, name.split(".")[0])
    n = problem["cost"].shape[0]
    assert sorted(r["order"]) == list(range(n))
    assert r["cost"] == sum(problem["cost"][r["nodes"][k], r["nodes"][(k + 1) % n]] for k in range(n))


def test_gtsp_clusters_match_the_cli(source):
    path = f"{source}/tests/data/gtsplib/39rat195.gtsp"
    problem = robotour.read_tsplib(path)
    r = robotour.sequence(problem["cost"], clusters=problem["clusters"], seed=1, threads=2)
    j = cli_json("tsp", path, "--seed", 1, "--threads", 2, "--json")
    assert r["cost"] == j["length"] and [v + 1 for v in r["nodes"]] == j["tour"]
    assert len(r["order"]) == len(set(problem["clusters"]))


def test_sparse_arcs_give_the_dense_optimum(source):
    problem = robotour.read_tsplib(f"{source}/tests/data/tsplib/eil51.tsp")
    cost = problem["cost"]
    n = cost.shape[0]
    # Each city's 8 nearest neighbours (both directions; the engine's default candidate count):
    # the optimal tour uses only such arcs.
    arcs = set()
    for a in range(n):
        for b in np.argsort(cost[a], kind="stable")[1:9]:
            arcs.add((a, int(b)))
            arcs.add((int(b), a))
    r = robotour.sequence(n, [(a, b, float(cost[a, b])) for a, b in sorted(arcs)], seed=3, threads=2)
    assert r["cost"] == optimum(source, "eil51")


def test_open_tour_with_a_fixed_start():
    cost = np.array([[0, 1, 9, 9], [1, 0, 1, 9], [9, 1, 0, 1], [9, 9, 1, 0]], dtype=float)
    r = robotour.sequence(cost, closed=False, start=3)
    assert r["order"] == [3, 2, 1, 0] and r["cost"] == 3.0


def test_bad_matrices_are_input_errors():
    with pytest.raises(robotour.Error) as e:
        robotour.sequence(np.zeros((3, 4)))
    assert e.value.code == 2 and "square" in str(e.value)
    with pytest.raises(robotour.Error) as e:
        robotour.sequence(np.full((3, 3), np.inf))
    assert e.value.code == 3


def test_missing_tsplib_file_has_the_clis_message(tmp_path):
    path = str(tmp_path / "none.tsp")
    code, line = cli_error_line("tsp", path)
    with pytest.raises(robotour.Error) as e:
        robotour.read_tsplib(path)
    assert (e.value.code, str(e.value)) == (code, line)


def test_progress_when_asked(source, capfd):
    cost = robotour.read_tsplib(f"{source}/tests/data/tsplib/st70.tsp")["cost"]
    robotour.sequence(cost, seed=1, threads=2)
    assert "generation" not in capfd.readouterr().err
    robotour.sequence(cost, seed=1, threads=2, progress=True)
    lines = [l for l in capfd.readouterr().err.splitlines() if l.startswith("sequence: generation ")]
    assert len(lines) >= 2 and lines[0].startswith("sequence: generation 0 ")


# SIGINT during the GA ends the call at the GA's next epoch with robotour.Interrupted. Only the
# time limit may end the GA otherwise: a280 stalls within about a second on a quiet machine, so the
# generation and stall limits are out of reach.
INTERRUPTED = """
import os, signal, sys, threading, time
import robotour
cost = robotour.read_tsplib(sys.argv[1])["cost"]
threading.Timer(1.0, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
t0 = time.monotonic()
try:
    robotour.sequence(cost, seed=1, threads=2, time_limit=120, generations=10**8, stall_generations=10**8)
    print("completed")
except robotour.Interrupted as e:
    print("interrupted", e.code, round(time.monotonic() - t0))
"""


def test_ctrl_c_stops_the_sequencer(source):
    run = subprocess.run([sys.executable, "-c", INTERRUPTED, f"{source}/tests/data/tsplib/a280.tsp"],
                         capture_output=True, text=True, timeout=300, env=os.environ)
    assert run.returncode == 0, run.stderr
    words = run.stdout.split()
    assert words[:2] == ["interrupted", "4"], run.stdout
    assert int(words[2]) < 30
