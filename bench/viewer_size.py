#!/usr/bin/python3
"""Measures report.html for a large job: grows a real run's results.h5 (its /cell, robot and
planes) into a synthetic N-point one (default 10,000) whose three tours each have N transfers of
0.3 s sampled at 500 Hz, as a 10,000-point job writes them, then times scripts/report_html.py on it
and prints the page's size (docs/viewer.md: at most 20 MB).

  /usr/bin/python3 bench/viewer_size.py RUN_OUTDIR WORKDIR [--points N]
"""
import argparse
import os
import shutil
import sys
import time

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
import report_html  # noqa: E402

RATE = 500.0
TRANSFER_S = 0.3


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("run")
    ap.add_argument("work")
    ap.add_argument("--points", type=int, default=10000)
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    path = os.path.join(a.work, "results.h5")
    shutil.copy(os.path.join(a.run, "results.h5"), path)
    rng = np.random.default_rng(1)
    n = a.points
    with h5py.File(path, "r+") as f:
        q0 = f["configurations/q"][()]
        dof = q0.shape[1]
        for name in ("points", "configurations", "trajectory", "tours"):
            del f[name]
        pts = np.column_stack([np.ones(n), rng.uniform(-0.6, 0.6, n), rng.uniform(0.1, 1.1, n)])
        f["points"] = pts
        q = q0[rng.integers(0, len(q0), n)] + rng.normal(0, 0.05, (n, dof))
        f["configurations/q"] = q
        f["configurations/point"] = np.arange(n, dtype=np.int32)
        f["configurations/branch"] = np.array(["front_up"] * n, dtype=object)
        per = int(TRANSFER_S * RATE) + 1
        for m in ("min_time", "min_distance", "min_angle"):
            order = rng.permutation(n).astype(np.int32)
            g = f.create_group(f"tours/{m}")
            g["order"] = order
            g["configs"] = order
            g["transfer_times"] = np.full(n, TRANSFER_S)
            g["transfer_lengths"] = np.full(n, 0.2)
            g.attrs.update({"total_time": n * TRANSFER_S, "path_length": n * 0.2, "angular_travel": n * 1.0})
            s = np.linspace(0, 1, per)
            a_q, b_q = q[order], q[np.roll(order, -1)]
            traj_q = (a_q[:, None, :] + s[None, :, None] * (b_q - a_q)[:, None, :]).reshape(-1, dof)
            t = (np.arange(n)[:, None] * TRANSFER_S + s[None, :] * TRANSFER_S).reshape(-1)
            seg = np.repeat(np.arange(n, dtype=np.int32), per)
            tip = pts[order][:, None, :] + s[None, :, None] * (pts[np.roll(order, -1)] - pts[order])[:, None, :]
            tg = f.create_group("trajectory") if m == "min_time" else g.create_group("trajectory")
            tg["t"], tg["segment"], tg["q"], tg["tip"] = t, seg, traj_q, tip.reshape(-1, 3)
            if m == "min_time":
                tg.attrs["rate"] = RATE
    t0 = time.perf_counter()
    page = report_html.write_report_html(a.work)
    dt = time.perf_counter() - t0
    print(f"viewer_size: {n} points, {os.path.getsize(path) / 2**20:.1f} MiB results.h5 -> "
          f"{os.path.getsize(page) / 2**20:.2f} MiB report.html in {dt:.1f} s")


if __name__ == "__main__":
    main()
