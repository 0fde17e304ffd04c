#!/usr/bin/env bash
# ctest case: report.py's work-plane projection stays linear in memory for thousands of points.
# It once took a full SVD of the n × 3 point matrix, which also forms the n × n matrix U: 1.65 GiB
# of report.py's peak at 10,000 points (bench/log/large_jobs.md, "10,000 points with exact
# transfers").
# Here 5,000 points on a tilted plane and on the plane x = const: numpy's allocations, traced by
# tracemalloc, must stay below 20 MB (the full SVD's U alone is 200 MB), and the projection must
# be the plane's own coordinates (distances between points kept).
#   bash tests/scripts/script_report_memory.sh <robotour-binary> <source-dir>
set -euo pipefail
src="$2"
/usr/bin/python3 - "$src/scripts" <<'PY'
import sys, tracemalloc
import numpy as np
sys.path.insert(0, sys.argv[1])
import report

N = 5000
LIMIT = 20e6  # bytes: linear costs here are a few 100 kB; the full SVD's U is 200 MB
rng = np.random.default_rng(5)
uv = rng.uniform(-0.5, 0.5, size=(N, 2))
tilt = np.radians(20.0)
u_axis, v_axis = np.array([0.0, 1.0, 0.0]), np.array([np.sin(tilt), 0.0, np.cos(tilt)])
planes = {"tilted": 0.45 + uv[:, :1] * u_axis + uv[:, 1:] * v_axis,
          "x = 1": np.column_stack([np.ones(N), uv])}
for name, points in planes.items():
    tracemalloc.start()
    project, labels, plane_name = report.plane_projection(points)
    xy = project(points)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    assert peak < LIMIT, f"{name}: plane_projection traced {peak / 1e6:.1f} MB for {N} points (limit {LIMIT / 1e6:.0f} MB)"
    i, j = rng.integers(0, N, 200), rng.integers(0, N, 200)
    err = np.abs(np.linalg.norm(xy[i] - xy[j], axis=1) - np.linalg.norm(points[i] - points[j], axis=1)).max()
    assert err < 1e-9, f"{name}: the projection changes distances by {err}"
    print(f"{name}: {plane_name}, {labels}; peak {peak / 1e6:.2f} MB for {N} points")
print("report.py plane_projection: linear memory, distances kept")
PY
