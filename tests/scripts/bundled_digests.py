#!/usr/bin/python3
"""Reruns the quick bundled jobs and compares every result they write with its reference digest.

  /usr/bin/python3 tests/scripts/bundled_digests.py check ROBOTOUR SOURCE_DIR   (ctest: script_bundled_digests)
  /usr/bin/python3 tests/scripts/bundled_digests.py write ROBOTOUR SOURCE_DIR   (regenerates the reference)

A change that is meant to change results regenerates the reference with `write` and commits
tests/data/bundled_digests.txt together with the change, saying in the commit which values moved
and why; any other difference is a regression. `write` runs every job twice, with 1 and with 2
threads, and refuses to write a reference that depends on the thread count.

Each job runs with `--cache none` (every transfer is solved again, not read back) and without the
report (the report only draws what results.h5 holds). Every object of its results.h5 and every
key of its summary.json is one reference line: a scalar exactly (floats as hex, so every bit
counts), an array as its type, shape and the SHA-256 of its bytes (a JSON list: of its JSON text,
whose floats round-trip); trajectory.csv is one line, the SHA-256 of the file. Left out, each for
its reason: the wall-clock times (/timing and summary.json's `timing`, every `solve_seconds`, the
GA's `epoch_seconds`, the refinement's `seconds`), the program's version and the thread count (an
input that must not change results: the check runs with 2 threads).
"""
import json
import hashlib
import os
import subprocess
import sys
import tempfile
import time

import h5py
import numpy as np

REFERENCE = os.path.join("tests", "data", "bundled_digests.txt")

# The bundled jobs that run in a few seconds on 2 cores: together about 25 s with 2 threads on a
# machine that two other builds share (task100 10 s, task25_all 5 s, task50 3 s, the rest 1 s or
# less). Left out as too slow for the suite: task50_all (20 s), task100_all, puma560_6dof (the
# sparse matrix; minutes) and jobs/cell_ur5 (the robot cell; minutes).
JOBS = ("paper8", "example_annotated", "task10", "task10_all", "task25", "task25_all", "task50", "task100",
        "tilted20", "puma560_demo")
THREADS = 2

# Wall-clock values: they differ on every run. Paths as h5py names them (no leading slash).
SKIPPED_GROUPS = ("timing",)
SKIPPED_DATASETS = ("solve_seconds", "epoch_seconds")
SKIPPED_ATTRIBUTES = {"": ("version", "threads"), "refinement": ("seconds",)}
SKIPPED_JSON = ("/timing", "/version", "/threads", "/refinement/seconds")
# A dataset's field-table text (its `unit` and `description` attributes) documents the format, it
# is no result.
DOCUMENTATION_ATTRIBUTES = ("unit", "description")
# Longer strings (the robot's fingerprint) are kept as their digest, so that a line stays readable.
LONGEST_STRING = 80


def run_job(binary, source, job, out, threads):
    """Runs jobs/JOB.yaml into OUT/JOB; the report is skipped by pointing robotour at a folder without report.py."""
    no_scripts = os.path.join(out, "no-scripts")
    os.makedirs(no_scripts, exist_ok=True)
    env = dict(os.environ, ROBOTOUR_SCRIPTS_DIR=no_scripts)
    command = [binary, "run", os.path.join(source, "jobs", job + ".yaml"), "--out", os.path.join(out, job),
               "--cache", "none", "--threads", str(threads), "--progress", "never", "--log-level", "error"]
    done = subprocess.run(command, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if done.returncode != 0:
        sys.exit(f"FAIL: {' '.join(command)} exited {done.returncode}:\n{done.stdout}")
    return os.path.join(out, job)


def exact(value):
    """A scalar as text that round-trips every bit: floats in hex (with a decimal for the reader)."""
    if value is None:
        return "null"
    if isinstance(value, (bool, np.bool_)):
        return f"bool {bool(value)}"
    if isinstance(value, bytes):
        value = value.decode()
    if isinstance(value, str):
        return "str " + repr(value) if len(value) <= LONGEST_STRING else array_digest(np.array([value], dtype=object))
    if isinstance(value, (float, np.floating)):
        return f"f64 {float(value).hex()} ({float(value)!r})"
    if isinstance(value, (int, np.integer)):
        return f"int {int(value)}"
    raise TypeError(f"unexpected attribute type {type(value)}")


def array_digest(data):
    """Type, shape and SHA-256 of an array's bytes (strings: UTF-8, NUL-separated)."""
    data = np.asarray(data)
    h = hashlib.sha256()
    if data.dtype.kind in "OSU":
        for item in data.reshape(-1):
            h.update((item.decode() if isinstance(item, bytes) else str(item)).encode() + b"\0")
        kind = "str"
    else:
        little = data.astype(data.dtype.newbyteorder("<"), copy=False)
        h.update(np.ascontiguousarray(little).tobytes())
        kind = little.dtype.str
    return f"{kind}[{','.join(map(str, data.shape))}] sha256:{h.hexdigest()[:32]}"


def digest_file(path):
    """{object name: exact value or digest} of one results.h5, without the wall-clock values."""
    out = {}
    prefix = "results.h5:"

    def attributes(name, obj):
        skipped = SKIPPED_ATTRIBUTES.get(name, ()) + (DOCUMENTATION_ATTRIBUTES if isinstance(obj, h5py.Dataset) else ())
        for key, value in obj.attrs.items():
            if key in skipped:
                continue
            shaped = np.asarray(value)
            out[f"{prefix}/{name}@{key}"] = exact(value) if shaped.ndim == 0 else array_digest(shaped)

    def visit(name, obj):
        parts = name.split("/")
        if parts[0] in SKIPPED_GROUPS or parts[-1] in SKIPPED_DATASETS:
            return
        if isinstance(obj, h5py.Dataset):
            out[f"{prefix}/{name}"] = array_digest(obj[()])
        attributes(name, obj)

    with h5py.File(path, "r") as f:
        attributes("", f)
        f.visititems(visit)
    return out


def digest_summary(path):
    """{key path: exact value or digest} of one summary.json, without the wall-clock values."""
    out = {}

    def walk(name, value):
        if name in SKIPPED_JSON:
            return
        if isinstance(value, dict):
            for key, item in value.items():
                walk(f"{name}/{key}", item)
        elif isinstance(value, list):
            text = json.dumps(value).encode()
            out["summary.json:" + name] = f"list[{len(value)}] sha256:{hashlib.sha256(text).hexdigest()[:32]}"
        else:
            out["summary.json:" + name] = exact(value)

    with open(path, encoding="utf-8") as f:
        walk("", json.load(f))
    return out


def digest_output(folder):
    """Every reference line of one job's output folder."""
    out = digest_file(os.path.join(folder, "results.h5"))
    out.update(digest_summary(os.path.join(folder, "summary.json")))
    with open(os.path.join(folder, "trajectory.csv"), "rb") as f:
        out["trajectory.csv"] = "file sha256:" + hashlib.sha256(f.read()).hexdigest()[:32]
    return out


def digest_jobs(binary, source, threads):
    rows = {}
    with tempfile.TemporaryDirectory() as out:
        for job in JOBS:
            start = time.monotonic()
            digests = digest_output(run_job(binary, source, job, out, threads))
            print(f"{job}: {len(digests)} values, {time.monotonic() - start:.1f} s with {threads} threads", flush=True)
            for name, value in digests.items():
                rows[(job, name)] = value
    return rows


def read_reference(path):
    rows = {}
    with open(path, encoding="utf-8") as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            job, name, value = line.rstrip("\n").split("\t")
            rows[(job, name)] = value
    return rows


def write_reference(path, rows):
    with open(path, "w", encoding="utf-8") as f:
        f.write("# The results of the quick bundled jobs, one line per object of their results.h5 and\n"
                "# summary.json and one for trajectory.csv:\n"
                "# job, object (@ an attribute), exact value or type, shape and SHA-256 (tab-separated).\n"
                "# Checked by tests/scripts/bundled_digests.py; regenerate it with that script's `write` (its header\n"
                "# says when that is right).\n")
        for (job, name), value in sorted(rows.items(), key=lambda r: (JOBS.index(r[0][0]), r[0][1])):
            f.write(f"{job}\t{name}\t{value}\n")


def main():
    if len(sys.argv) != 4 or sys.argv[1] not in ("check", "write"):
        sys.exit(__doc__)
    mode, binary, source = sys.argv[1:]
    reference = os.path.join(source, REFERENCE)
    if mode == "write":
        one, two = digest_jobs(binary, source, 1), digest_jobs(binary, source, 2)
        differ = sorted(k for k in one.keys() | two.keys() if one.get(k) != two.get(k))
        for job, name in differ:
            print(f"{job}: {name} depends on the thread count: {one.get((job, name))} vs {two.get((job, name))}")
        if differ:
            sys.exit("FAIL: not written: results differ between 1 and 2 threads")
        write_reference(reference, two)
        print(f"wrote {len(two)} values of {len(JOBS)} jobs to {reference}")
        return
    want = read_reference(reference)
    got = digest_jobs(binary, source, THREADS)
    problems = [f"{job}: in the reference but not a checked job" for job in sorted({j for j, _ in want} - set(JOBS))]
    for key in sorted(want.keys() | got.keys()):
        job, name = key
        if job not in JOBS:
            continue
        if key not in got:
            problems.append(f"{job}: {name} is no longer written (reference {want[key]})")
        elif key not in want:
            problems.append(f"{job}: {name} is new: {got[key]}")
        elif want[key] != got[key]:
            problems.append(f"{job}: {name} changed: reference {want[key]}, now {got[key]}")
    if problems:
        print("\n".join(problems))
        sys.exit(f"FAIL: {len(problems)} differences from {reference}; if the change of results is "
                 "wanted, regenerate it: /usr/bin/python3 tests/scripts/bundled_digests.py write ROBOTOUR SOURCE_DIR")
    print(f"bundled jobs: all {len(want)} values of {len(JOBS)} jobs bit-identical to the reference")


if __name__ == "__main__":
    main()
