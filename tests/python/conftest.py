"""Shared helpers of the Python module's tests: the robotour binary they compare against and the
source tree's data. ctest (tests/CMakeLists.txt, python_api) sets ROBOTOUR_BINARY,
ROBOTOUR_SOURCE_DIR and PYTHONPATH (the built module)."""
import json
import os
import subprocess
import sys

import pytest

BINARY = os.environ["ROBOTOUR_BINARY"]
SOURCE = os.environ["ROBOTOUR_SOURCE_DIR"]


def cli(*args, check=True):
    """Runs `robotour ARGS`; returns the CompletedProcess (text)."""
    run = subprocess.run([BINARY, *map(str, args)], capture_output=True, text=True, timeout=600)
    if check and run.returncode != 0:
        raise AssertionError(f"robotour {' '.join(map(str, args))} exited {run.returncode}: {run.stderr}")
    return run


def cli_json(*args):
    return json.loads(cli(*args).stdout)


def cli_error_line(*args):
    """The exit code and the last stderr line of a failing command."""
    run = cli(*args, check=False)
    assert run.returncode != 0, f"robotour {' '.join(map(str, args))} succeeded"
    return run.returncode, run.stderr.strip().splitlines()[-1]


def interrupted_run(script, cache, n, seconds):
    """Runs `script` (Python source that sends itself SIGINT after `seconds`) in a subprocess with
    the arguments cache, n and seconds; returns its last stdout line, after the engine's log lines,
    which must say that the finished transfers are cached and that the call (not a command, as the
    command line's message says) resumes."""
    run = subprocess.run([sys.executable, "-c", script, cache, str(n), str(seconds)], capture_output=True,
                         text=True, timeout=600, env=os.environ)
    assert run.returncode == 0, run.stderr
    last = run.stdout.strip().splitlines()[-1]
    assert last.startswith("interrupted ") and "they are cached. Rerun the same call to resume." in last, run.stdout
    return last


def joined(q):
    return ",".join(repr(float(x)) for x in q)


@pytest.fixture
def source():
    return SOURCE
