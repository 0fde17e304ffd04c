#!/usr/bin/python3
"""Checks robotour's controller exports (docs/exports.md) against the run they came from.

  check_exports.py OUTDIR ros2 FILE               the JointTrajectory YAML of the min_time tour
  check_exports.py OUTDIR csv FILE TOUR RATE      a CSV export of TOUR at RATE Hz
  check_exports.py OUTDIR urscript FILE CSV       a URScript program, CSV: the same tour and rate as csv

Every check reads the files back with a parser (PyYAML; a line parser for URScript) and compares
with OUTDIR/trajectory.csv and OUTDIR/results.h5: times and joint values to 1e-9, velocities and
torques within the robot's bounds (relative 1e-9), every transfer starting and ending at rest.
Exit 1 with the failed check on stdout.
"""
import math
import re
import sys

import h5py
import numpy as np
import yaml

TOL = 1e-9          # times and joint values (the files hold 12 significant digits)
BOUND = 1 + 1e-9    # bounds after resampling, relative


def fail(msg):
    print(f"check_exports: FAIL: {msg}")
    sys.exit(1)


def close(a, b, what):
    a, b = np.asarray(a, float), np.asarray(b, float)
    err = np.max(np.abs(a - b) / np.maximum(1.0, np.abs(b))) if a.size else 0.0
    if a.shape != b.shape or err > TOL:
        fail(f"{what}: differs by {err:.3e} (shapes {a.shape}, {b.shape})")


def load_csv(path, dof):
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {"t": data[:, 0], "segment": data[:, 1].astype(int), "q": data[:, 2:2 + dof],
            "qd": data[:, 2 + dof:2 + 2 * dof], "qdd": data[:, 2 + 2 * dof:2 + 3 * dof],
            "tau": data[:, 2 + 3 * dof:2 + 4 * dof]}


def run_info(outdir, tour="min_time"):
    with h5py.File(f"{outdir}/results.h5", "r") as f:
        joints = f["cell/joints"]
        return {"names": [n.decode() if isinstance(n, bytes) else str(n) for n in joints["name"][()]],
                "vmax": joints["velocity_limit"][()], "taumax": joints["torque_limit"][()],
                "times": f[f"tours/{tour}/transfer_times"][()],
                "q": f["configurations/q"][()], "configs": f[f"tours/{tour}/configs"][()]}


def check_bounds(c, info, what):
    if np.any(np.abs(c["qd"]) > info["vmax"] * BOUND):
        fail(f"{what}: a velocity beyond its bound")
    if np.any(np.abs(c["tau"]) > info["taumax"] * BOUND):
        fail(f"{what}: a torque beyond its bound")


def check_rest(c, info, what):
    """Each transfer's first and last sample: at rest, on its configurations."""
    n = len(info["times"])
    for i in range(n):
        rows = np.flatnonzero(c["segment"] == i)
        if rows.size == 0:
            fail(f"{what}: transfer {i + 1} has no samples")
        a, b = info["configs"][i], info["configs"][(i + 1) % len(info["configs"])]
        for row, cfg, end in ((rows[0], a, "start"), (rows[-1], b, "end")):
            if np.any(c["qd"][row] != 0.0):
                fail(f"{what}: transfer {i + 1} does not {end} at rest")
            close(c["q"][row], info["q"][cfg], f"{what}: transfer {i + 1} {end} configuration")


def check_csv(outdir, path, tour, rate):
    info = run_info(outdir, tour)
    c = load_csv(path, len(info["names"]))
    check_rest(c, info, path)
    check_bounds(c, info, path)
    start = np.concatenate([[0.0], np.cumsum(info["times"])])
    for i, total in enumerate(info["times"]):
        t = c["t"][c["segment"] == i] - start[i]
        want = np.append(np.arange(0, math.ceil(total * rate - 1e-9)) / rate, total)
        close(t, want, f"{path}: sample times of transfer {i + 1} (k / {rate:g} Hz, then its end)")
    print(f"check_exports: {path}: {len(c['t'])} samples, timing, rest and bounds ok")


def check_ros2(outdir, path):
    info = run_info(outdir)
    with open(path, encoding="utf-8") as f:
        msg = yaml.safe_load(f)
    if set(msg) != {"header", "joint_names", "points"}:
        fail(f"{path}: top-level keys {sorted(msg)}")
    if msg["header"] != {"stamp": {"sec": 0, "nanosec": 0}, "frame_id": ""}:
        fail(f"{path}: header {msg['header']}")
    if msg["joint_names"] != info["names"]:
        fail(f"{path}: joint_names {msg['joint_names']}, expected {info['names']}")
    pts = msg["points"]
    keys = {"positions", "velocities", "accelerations", "effort", "time_from_start"}
    if any(set(p) != keys for p in pts):
        fail(f"{path}: a point without exactly the fields {sorted(keys)}")
    for p in pts:
        d = p["time_from_start"]
        if set(d) != {"sec", "nanosec"} or not (isinstance(d["sec"], int) and 0 <= d["nanosec"] < 10**9):
            fail(f"{path}: time_from_start {d}")
    t = np.array([p["time_from_start"]["sec"] + p["time_from_start"]["nanosec"] * 1e-9 for p in pts])
    if np.any(np.diff(t) <= 0):
        fail(f"{path}: time_from_start is not strictly increasing")
    # trajectory.csv with the next transfer's start (same time, same configuration) dropped.
    c = load_csv(f"{outdir}/trajectory.csv", len(info["names"]))
    keep = np.append(True, np.diff(c["t"]) > 5e-10)
    close(t, c["t"][keep], f"{path}: time_from_start vs trajectory.csv")
    for field, col in (("positions", "q"), ("velocities", "qd"), ("accelerations", "qdd"), ("effort", "tau")):
        close([p[field] for p in pts], c[col][keep], f"{path}: {field} vs trajectory.csv")
    ends = np.concatenate([[0.0], np.cumsum(info["times"])])
    for e in ends:
        k = int(np.argmin(np.abs(t - e)))
        if abs(t[k] - e) > TOL or any(v != 0 for v in pts[k]["velocities"]):
            fail(f"{path}: no point at rest at a transfer's start or end, t = {e:.9f} s")
    print(f"check_exports: {path}: {len(pts)} points match trajectory.csv; rest at every transfer's ends")


SERVOJ = re.compile(r"^  servoj\(\[([^\]]*)\], t=([0-9.e-]+), lookahead_time=([0-9.e-]+), gain=([0-9.e]+)\)$")
MOVEJ = re.compile(r"^  movej\(\[([^\]]*)\], a=([0-9.e]+), v=([0-9.e]+)\)$")
TRANSFER = re.compile(r"^  # transfer (\d+): .*, ([0-9.]+) s$")


def parse_urscript(path):
    """The program's lines: def, movej, per transfer a comment and its servoj targets, stopj, end, call."""
    with open(path, encoding="utf-8") as f:
        lines = [l.rstrip("\n") for l in f]
    body = [l for l in lines if not l.startswith("#")]
    m = re.fullmatch(r"def (robotour_\w+)\(\):", body[0])
    if not m or body[-2:] != ["end", f"{m.group(1)}()"] or body[-3] != "  stopj(2)":
        fail(f"{path}: not a def ... end program calling itself")
    start = MOVEJ.match(body[1])
    if not start:
        fail(f"{path}: second line is not movej: {body[1]}")
    transfers, period = [], None
    for line in body[2:-3]:
        if (t := TRANSFER.match(line)):
            transfers.append({"time": float(t.group(2)), "q": []})
            continue
        s = SERVOJ.match(line)
        if not s or not transfers:
            fail(f"{path}: unexpected line {line!r}")
        period = float(s.group(2)) if period is None else period
        if float(s.group(2)) != period:
            fail(f"{path}: servoj periods differ")
        transfers[-1]["q"].append([float(x) for x in s.group(1).split(",")])
    return [float(x) for x in start.group(1).split(",")], transfers, period


def check_urscript(outdir, path, csv_path):
    info = run_info(outdir)
    start, transfers, period = parse_urscript(path)
    c = load_csv(csv_path, len(info["names"]))
    if len(info["names"]) != 6 or len(start) != 6:
        fail(f"{path}: not six joints")
    close(start, info["q"][info["configs"][0]], f"{path}: movej target vs the tour's first configuration")
    if len(transfers) != len(info["times"]):
        fail(f"{path}: {len(transfers)} transfers, results.h5 has {len(info['times'])}")
    previous = np.array(start)
    for i, tr in enumerate(transfers):
        q = np.array(tr["q"])
        rows = np.flatnonzero(c["segment"] == i)
        if abs(tr["time"] - info["times"][i]) > 5e-7:
            fail(f"{path}: transfer {i + 1} time {tr['time']} vs {info['times'][i]}")
        steps = math.ceil(info["times"][i] / period - 1e-9) if info["times"][i] > 0 else 0
        if len(q) != steps:
            fail(f"{path}: transfer {i + 1} has {len(q)} servoj steps, expected ceil(T / period) = {steps}")
        if steps:
            # The samples k·period (k >= 1) and then the end: the CSV's rows of the transfer after its first.
            close(q, c["q"][rows[1:]], f"{path}: transfer {i + 1} servoj targets vs the CSV at the same rate")
            cfg = info["q"][info["configs"][(i + 1) % len(info["configs"])]]
            close(q[-1], cfg, f"{path}: transfer {i + 1} does not end on its configuration")
            # Mean-value bound: the exact motion keeps |qd| <= vmax, so no step can move farther.
            steps_q = np.diff(np.vstack([previous, q]), axis=0)
            if np.any(np.abs(steps_q) > info["vmax"] * period * BOUND):
                fail(f"{path}: transfer {i + 1}: a servoj step faster than the velocity bound")
            previous = q[-1]
    print(f"check_exports: {path}: {sum(len(t['q']) for t in transfers)} servoj steps at {1 / period:g} Hz ok")


def main(argv):
    if len(argv) < 4:
        print(__doc__)
        return 2
    outdir, kind, path = argv[1:4]
    if kind == "ros2":
        check_ros2(outdir, path)
    elif kind == "csv":
        check_csv(outdir, path, argv[4], float(argv[5]))
    elif kind == "urscript":
        check_urscript(outdir, path, argv[4])
    else:
        print(__doc__)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
