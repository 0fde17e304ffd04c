"""Shared helpers of the Python module's tests: the robotour binary they compare against and the
source tree's data. ctest (tests/CMakeLists.txt, python_api) sets ROBOTOUR_BINARY,
ROBOTOUR_SOURCE_DIR and PYTHONPATH (the built module)."""
import json
import os
import subprocess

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


def joined(q):
    return ",".join(repr(float(x)) for x in q)


@pytest.fixture
def source():
    return SOURCE
