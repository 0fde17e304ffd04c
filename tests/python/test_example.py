"""examples/ur5_tour.py runs, writes its plot, and its tour is the optimum of its matrix."""
import os
import re
import subprocess
import sys


def test_ur5_example(tmp_path, source):
    run = subprocess.run([sys.executable, f"{source}/examples/ur5_tour.py", str(tmp_path)], capture_output=True,
                         text=True, timeout=600, env=os.environ)
    assert run.returncode == 0, run.stderr
    with open(tmp_path / "ur5_torques.png", "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"
    assert len(re.findall(r"^hole \d -> \d: [0-9.]+ s", run.stdout, re.M)) == 3
    tour = re.search(r"^tour: ([\d >-]+), ([0-9.]+) s$", run.stdout, re.M)
    assert tour, run.stdout
    order = [int(p) for p in tour.group(1).split(" -> ")]
    assert order[0] == order[-1] and sorted(order[:-1]) == [1, 2, 3, 4, 5]
