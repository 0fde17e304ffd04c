"""solve_matrix(): every pair bit for bit the CLI's transfer, the cache, and Ctrl-C."""
import textwrap
import threading
import time

import numpy as np
import pytest

import robotour
from conftest import cli_json, interrupted_run, joined

CONFIGS = np.array([[0.3, 0.6, -1.0], [-0.5, 1.1, -0.4], [0.9, 0.2, -1.3]])


def test_every_pair_is_the_clis_transfer():
    m = robotour.solve_matrix(robotour.Robot("elbow3"), CONFIGS, threads=2)
    assert m.shape == (3, 3)
    for a in range(3):
        assert m[a, a] == 0.0
        for b in range(3):
            if a != b:
                j = cli_json("transfer", "--robot", "elbow3", "--qa", joined(CONFIGS[a]), "--qb", joined(CONFIGS[b]),
                             "--json")
                assert m[a, b] == j["time"], (a, b)


def test_thread_count_and_cache_do_not_change_the_matrix(tmp_path):
    robot = robotour.Robot("elbow3")
    one = robotour.solve_matrix(robot, CONFIGS, threads=1)
    cache = str(tmp_path / "cache.h5")
    first = robotour.solve_matrix(robot, CONFIGS, threads=2, cache=cache)
    again = robotour.solve_matrix(robot, CONFIGS, cache=robotour.Cache(cache))
    assert np.array_equal(one, first) and np.array_equal(first, again)
    assert robotour.Cache(cache).entries > 0


def test_clusters_leave_pairs_within_a_point_unsolved():
    m = robotour.solve_matrix(robotour.Robot("elbow3"), CONFIGS, clusters=[0, 0, 1])
    assert m[0, 1] == np.inf and m[1, 0] == np.inf
    assert np.isfinite(m[0, 2]) and np.isfinite(m[2, 1])


# A subprocess: SIGINT arrives while solve_matrix runs with the GIL released; the call ends with
# robotour.Interrupted (a KeyboardInterrupt, code 4) after caching the finished batches.
INTERRUPTED = textwrap.dedent("""
    import os, signal, sys, threading, time
    import numpy as np
    import robotour
    rng = np.random.default_rng(5)
    configs = rng.uniform([-1.5, 0.2, -2.0], [1.5, 1.4, -0.3], size=(int(sys.argv[2]), 3))
    threading.Timer(float(sys.argv[3]), lambda: os.kill(os.getpid(), signal.SIGINT)).start()
    t0 = time.monotonic()
    try:
        robotour.solve_matrix(robotour.Robot("elbow3"), configs, threads=2, cache=sys.argv[1])
        print("completed")
    except robotour.Interrupted as e:
        assert isinstance(e, KeyboardInterrupt) and e.code == 4, e
        print("interrupted", time.monotonic() - t0, str(e))
""")


def test_ctrl_c_stops_the_matrix_and_keeps_the_cache(tmp_path):
    cache = str(tmp_path / "cache.h5")
    n = 60  # 3,540 pairs (1,770 solves, ~3 ms each): far longer than the time before the signal
    interrupted_run(INTERRUPTED, cache, n, 0.5)
    kept = robotour.Cache(cache).entries
    assert 0 < kept < n * (n - 1)
    # The cache is whole: the rerun resumes from it and gives the matrix of an uninterrupted run.
    rng = np.random.default_rng(5)
    configs = rng.uniform([-1.5, 0.2, -2.0], [1.5, 1.4, -0.3], size=(n, 3))
    resumed = robotour.solve_matrix(robotour.Robot("elbow3"), configs, threads=2, cache=cache)
    probe = [(0, 1), (n - 1, 0), (3, 7)]
    for a, b in probe:
        assert resumed[a, b] == robotour.transfer(robotour.Robot("elbow3"), configs[a], configs[b]).time


def test_progress_when_asked(capfd):
    robotour.solve_matrix(robotour.Robot("elbow3"), CONFIGS, progress=True)
    assert "transfers" in capfd.readouterr().err


def test_the_gil_is_released_while_solving():
    # Python code keeps running in another thread while solve_matrix works in C++.
    rng = np.random.default_rng(7)
    configs = rng.uniform([-1.5, 0.2, -2.0], [1.5, 1.4, -0.3], size=(30, 3))
    ticks = []
    done = threading.Event()

    def count():
        while not done.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.005)

    counter = threading.Thread(target=count)
    counter.start()
    t0 = time.monotonic()
    robotour.solve_matrix(robotour.Robot("elbow3"), configs, threads=1)
    t1 = time.monotonic()
    done.set()
    counter.join()
    during = [t for t in ticks if t0 < t < t1]
    assert t1 - t0 > 0.2 and len(during) >= 0.1 * (t1 - t0) / 0.005, (t1 - t0, len(during))


def test_log_level(capfd):
    robot = robotour.Robot("elbow3")
    robotour.solve_matrix(robot, CONFIGS)
    assert "[info] transfers:" in capfd.readouterr().out
    robotour.set_log_level("warn")
    try:
        robotour.solve_matrix(robot, CONFIGS)
        assert "[info]" not in capfd.readouterr().out
    finally:
        robotour.set_log_level("info")
    with pytest.raises(robotour.Error) as e:
        robotour.set_log_level("loud")
    assert e.value.code == 2 and "log_level" in str(e.value)
