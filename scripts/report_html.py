#!/usr/bin/python3
"""Writes OUTDIR/report.html: a self-contained 3D viewer of a run (docs/viewer.md).

  /usr/bin/python3 scripts/report_html.py OUTDIR      (report.py calls write_report_html too)

The page draws the robot (its link shapes from results.h5's /cell, else cylinders between
successive joint origins and to the tip), the planes as translucent quads, the solid obstacles
(boxes, cylinders, spheres, triangle meshes), the task points with their surface normals and each
tour as a tool-tip polyline coloured by transfer time, and animates the arm along the tour (play,
pause, scrub bar, speed; the current transfer highlighted; a table of transfers that jumps to one
when clicked; the min_time, min_distance and min_angle tours switchable). three.js is vendored in
scripts/vendor/three/ and inlined, so the file opens from disk with no network.

URL hash (for tests and links): #t=0.3 pauses at 30 % of the tour, &tour=min_distance picks a tour.
Large tours are decimated to MAX_SAMPLES animation samples per tour (every transfer keeps its first
and last sample), which keeps a 10,000-point report under 20 MB.
"""
import base64
import json
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
VENDOR = os.path.join(HERE, "vendor", "three")
METHODS = ("min_time", "min_distance", "min_angle")
# Animation samples per tour: 3 tours × 60,000 samples × (d + 3) float32 stay below ~10 MB of
# base64 for 6 joints, with three.js (2.2 MB) and the tables well under the 20 MB the page allows.
MAX_SAMPLES = 60000
ON_PLANE = 1e-6  # m: a task point this close to a plane lies on it (its surface normal is the plane's)


def finite_or_null(v):
    """The scene with every non-finite number (an infeasible transfer's time) as null: JSON has
    no infinity, and the viewer shows null as "∞"."""
    if isinstance(v, float):
        return v if np.isfinite(v) else None
    if isinstance(v, dict):
        return {k: finite_or_null(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [finite_or_null(x) for x in v]
    return v


def text(v):
    if isinstance(v, np.ndarray):
        return [text(x) for x in v.tolist()] if v.shape else text(v[()])
    if isinstance(v, (bytes, np.bytes_)):
        return v.decode("utf-8")
    return str(v)


def f32(a):
    """A float array as base64 of little-endian float32 (4 bytes a number, decoded by the page)."""
    return base64.b64encode(np.ascontiguousarray(a, dtype="<f4").tobytes()).decode("ascii")


def decimate(segment, budget):
    """Indices of the samples kept: every transfer's first and last, and an even stride between."""
    n = len(segment)
    if n <= budget:
        return np.arange(n)
    ends = np.flatnonzero(np.diff(segment) != 0)
    keep = np.zeros(n, dtype=bool)
    keep[0] = keep[-1] = True
    keep[ends] = keep[ends + 1] = True
    stride = max(1, int(np.ceil(n / max(1, budget - int(keep.sum())))))
    keep[::stride] = True
    return np.flatnonzero(keep)


def shapes(g):
    """A /cell shape table (obstacles or links) as a list of dicts."""
    if g is None or "kind" not in g or len(g["kind"]) == 0:
        return []
    out = []
    meshes = g["meshes"] if "meshes" in g else {}
    for i, kind in enumerate(text(g["kind"][()])):
        s = {"name": text(g["name"][i]), "kind": kind, "parameters": g["parameters"][i].tolist(),
             "rotation": g["rotation"][i].tolist(), "translation": g["translation"][i].tolist(),
             "body": int(g["body"][i])}
        m = int(g["mesh"][i])
        if m >= 0:
            s["vertices"] = f32(meshes[str(m)]["vertices"][()])
            s["triangles"] = base64.b64encode(
                np.ascontiguousarray(meshes[str(m)]["triangles"][()], dtype="<u4").tobytes()).decode("ascii")
        out.append(s)
    return out


def tour_motion(f, method):
    if method == "min_time":
        g = f["trajectory"]
    elif f"tours/{method}/trajectory" in f:
        g = f[f"tours/{method}/trajectory"]
    else:
        return None
    seg = g["segment"][()]
    keep = decimate(seg, MAX_SAMPLES)
    return {"t": f32(g["t"][()][keep]), "segment": base64.b64encode(
        np.ascontiguousarray(seg[keep], dtype="<i4").tobytes()).decode("ascii"),
        "q": f32(g["q"][()][keep]), "tip": f32(g["tip"][()][keep]), "samples": int(len(keep)),
        "decimated_from": int(len(seg))}


def scene_data(outdir):
    import h5py

    with h5py.File(os.path.join(outdir, "results.h5"), "r") as f:
        points = f["points"][()]
        d = {"job": text(f.attrs.get("job", "?")), "robot": text(f.attrs.get("robot", "?")),
             "closed": text(f.attrs.get("tour_kind", "closed")) != "open",
             "points": points.tolist(), "configurations": f["configurations/q"][()].tolist(),
             "config_point": f["configurations/point"][()].astype(int).tolist(),
             "branch": text(f["configurations/branch"][()])}
        cell = f["cell"] if "cell" in f else None
        if cell is not None:
            j = cell["joints"]
            d["joints"] = {"name": text(j["name"][()]), "origin": j["origin"][()].tolist(),
                           "rotation": j["rotation"][()].tolist(), "axis": j["axis"][()].tolist()}
            d["tip"] = cell["tip"][()].tolist()
            d["guarded"] = cell["guarded_points"][()].tolist()
            p = cell["planes"]
            planes = np.hstack([p["point"][()].reshape(-1, 3), p["normal"][()].reshape(-1, 3),
                                p["clearance"][()].reshape(-1, 1)])
            d["obstacles"] = shapes(cell["obstacles"])
            d["links"] = shapes(cell["links"])
        else:  # written before /cell: no arm, the planes of /obstacles
            d["joints"], d["obstacles"], d["links"] = None, [], []
            planes = f["obstacles/planes"][()].reshape(-1, 7) if "obstacles/planes" in f else np.zeros((0, 7))
        d["planes"] = [{"point": r[:3].tolist(), "normal": r[3:6].tolist(), "clearance": float(r[6])} for r in planes]
        # A point on a plane has the surface normal −n of that plane (docs/six_axis.md).
        normals = []
        for x in points:
            n = None
            for r in planes:
                if abs(float(np.dot(x - r[:3], r[3:6]))) < ON_PLANE:
                    n = (-r[3:6]).tolist()
                    break
            normals.append(n)
        d["normals"] = normals
        d["tours"] = {}
        for m in METHODS:
            g = f[f"tours/{m}"]
            d["tours"][m] = {"order": g["order"][()].astype(int).tolist(),
                             "configs": g["configs"][()].astype(int).tolist(),
                             "transfer_times": [float(x) for x in g["transfer_times"][()]],
                             "transfer_lengths": [float(x) for x in g["transfer_lengths"][()]],
                             "total_time": float(g.attrs["total_time"]),
                             "path_length": float(g.attrs["path_length"]),
                             "motion": tour_motion(f, m)}
    return d


def vendored(name):
    with open(os.path.join(VENDOR, name), encoding="utf-8") as fh:
        return fh.read()


def script_block(element_id, source):
    # Inert text the page turns into module blobs; no vendored file contains "</script".
    if "</script" in source:
        raise ValueError(f"{element_id}: source contains </script")
    return f'<script type="text/plain" id="{element_id}">{source}</script>\n'


def write_report_html(outdir):
    data = json.dumps(finite_or_null(scene_data(outdir)), separators=(",", ":"), allow_nan=False).replace("</", "<\\/")
    with open(os.path.join(HERE, "report_viewer.js"), encoding="utf-8") as fh:
        app = fh.read()
    with open(os.path.join(HERE, "report_viewer.html"), encoding="utf-8") as fh:
        page = fh.read()
    modules = (script_block("src-three-core", vendored("three.core.js")) +
               script_block("src-three", vendored("three.module.js")) +
               script_block("src-orbit", vendored("OrbitControls.js")) +
               script_block("src-app", app))
    page = page.replace("@DATA@", data).replace("@MODULES@", modules)
    path = os.path.join(outdir, "report.html")
    with open(path, "w", encoding="utf-8") as fh:
        fh.write(page)
    return path


def main(argv):
    if len(argv) != 2 or argv[1] in ("-h", "--help"):
        print(__doc__, file=sys.stderr)
        return 0 if len(argv) == 2 else 2
    print(f"report_html.py: wrote {write_report_html(argv[1])}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
