#!/usr/bin/python3
"""Renders a robotour run's report: OUTDIR/report.md and PNG figures, from OUTDIR/results.h5.

  /usr/bin/python3 scripts/report.py OUTDIR        (what `robotour report OUTDIR` runs)

results.h5 (schema "robotour.results/4", /3, /2 or /1, docs/formats.md) is the only source of the numbers;
its matrix is dense ([k, k] per field) or sparse (CSR: from/to arrays, one [nnz] array per field);
summary.json, when present, is compared with it and a disagreement is reported as a warning
(it means the two files come from different runs). Figures:
  tours.png           the three tours in the work plane, numbered points (the paper's figure 2)
  transfer_times.png  each transfer's time, per method
  profiles.png        joint angle, velocity and torque of the longest min_time transfer, bounds dashed
  convergence.png     GA best tour time per generation and island
  gap.png             the best min_time tour's certified gap to the lower bound (%) over the GA's seconds
and report.html, the 3D viewer of the robot, the cell and the tours (scripts/report_html.py).
Schedules are written the paper's way: 1-based point numbers, a closed tour repeats its first
point at the end (7-6-5-3-2-1-4-8-7). A tour of more than MAX_TABLE_ROWS transfers gets its
per-transfer table in OUTDIR/transfers_<method>.csv instead of report.md, and figures switch to
plain lines and small markers. The markdown tables are also read back by
scripts/check_report.py, so keep their headings and columns in step with it.
Exit codes: 0 ok, 2 missing or unusable results.h5 (the message says why).
"""
import itertools
import json
import math
import os
import sys

import numpy as np

SCHEMA = "robotour.results/4"
# /4: the /cell group, each tour's transfers and the baselines' motion (report.html draws them);
# /3: joint arrays one column per joint (3 to 7); /2 and /1 (3 joints; /1 dense only) by earlier versions
SCHEMAS = (SCHEMA, "robotour.results/3", "robotour.results/2", "robotour.results/1")
# Above this many transfers per tour, report.md links a CSV instead of listing them (a 10,000-row
# markdown table is unreadable), and the schedule cell shows its start only.
MAX_TABLE_ROWS = 200
SCHEDULE_HEAD = 12  # points of a long schedule shown in report.md
METHODS = ("min_time", "min_distance", "min_angle")
METHOD_TITLES = {"min_time": "minimum motion time", "min_distance": "minimum distance (baseline)",
                 "min_angle": "minimum angular travel (baseline)"}
FIGURES = ("tours.png", "transfer_times.png", "profiles.png", "convergence.png", "gap.png")
# The gap levels drawn on gap.png: the ones a user weighs another hour of GA against.
GAP_LEVELS_PERCENT = (1.0, 0.5, 0.1)
REQUIRED = ("points", "configurations/q", "configurations/point", "configurations/branch",
            "matrix/time", "matrix/straight_time", "matrix/status", "trajectory/t",
            "trajectory/segment", "trajectory/q", "trajectory/qd", "trajectory/tau", "robot",
            "ga/convergence", "timing", "pairs") + tuple(
    f"tours/{m}/{d}" for m in METHODS for d in ("order", "configs", "transfer_times", "transfer_lengths"))


class ReportError(Exception):
    """results.h5 is missing, unreadable or of another schema."""


def text(value):
    """HDF5 strings arrive as str, bytes or numpy arrays of either, depending on how they were written."""
    if isinstance(value, np.ndarray):
        if value.shape == ():
            return text(value[()])
        return np.vectorize(text, otypes=[object])(value)
    if isinstance(value, (bytes, np.bytes_)):
        return value.decode("utf-8")
    return str(value)


def scalar(value):
    return np.asarray(value).reshape(-1)[0].item()


def schedule_string(order, closed):
    """The paper's notation: 1-based point numbers, closed tours back to the start."""
    ids = [int(i) + 1 for i in order]
    if closed and ids:
        ids.append(ids[0])
    return "-".join(str(i) for i in ids)


def load_results(outdir):
    import h5py  # imported here so a missing h5py is reported like any other load failure

    path = os.path.join(outdir, "results.h5")
    if not os.path.isfile(path):
        raise ReportError(f"{path} not found (run `robotour run JOB.yaml --out {outdir}` first)")
    try:
        f = h5py.File(path, "r")
    except OSError as e:
        raise ReportError(f"{path} is not a readable HDF5 file ({e})") from e
    with f:
        schema = text(f.attrs["schema"]) if "schema" in f.attrs else None
        if schema not in SCHEMAS:
            raise ReportError(f"{path} has schema {schema!r}, expected {SCHEMA!r}")
        missing = [name for name in REQUIRED if name not in f]
        if missing:
            raise ReportError(f"{path} lacks {', '.join(missing)} (schema {SCHEMA})")
        r = {"path": path}
        attrs = f.attrs
        for key in ("job", "robot", "stop_reason", "tour_kind", "version"):
            r[key] = text(attrs[key]) if key in attrs else "?"
        for key in ("seed", "threads"):
            r[key] = int(scalar(attrs[key])) if key in attrs else None
        r["closed"] = r["tour_kind"] != "open"
        r["points"] = f["points"][()]
        r["q"] = f["configurations/q"][()]
        r["config_point"] = f["configurations/point"][()].astype(int)
        r["branch"] = text(f["configurations/branch"][()])
        r["schema"] = schema
        mat = f["matrix"]
        r["layout"] = text(mat.attrs["layout"]) if "layout" in mat.attrs else "dense"
        r["time"] = mat["time"][()]
        r["straight_time"] = mat["straight_time"][()]
        r["status"] = text(mat["status"][()])
        if r["layout"] == "sparse":
            for d in ("from", "to", "on_demand"):
                if d not in mat:
                    raise ReportError(f"{path} lacks matrix/{d} (sparse layout, schema {SCHEMA})")
            r["pair_from"] = mat["from"][()].astype(int)
            r["pair_to"] = mat["to"][()].astype(int)
            r["on_demand"] = mat["on_demand"][()].astype(bool)
            r["candidates"] = int(scalar(mat.attrs["candidates"])) if "candidates" in mat.attrs else None
            r["pair_index"] = {(a, b): i for i, (a, b) in enumerate(zip(r["pair_from"], r["pair_to"]))}
        r["tours"] = {}
        for m in METHODS:
            g = f[f"tours/{m}"]
            tour = {d: g[d][()] for d in ("order", "configs", "transfer_times", "transfer_lengths")}
            for key in ("total_time", "path_length", "angular_travel"):
                tour[key] = float(scalar(g.attrs[key]))
            if "matrix_total_time" in g.attrs:  # tour refinement: the time on the matrix transfers
                tour["matrix_total_time"] = float(scalar(g.attrs["matrix_total_time"]))
            r["tours"][m] = tour
        # Tour refinement (docs/tour_refinement.md), when the run refined its tours.
        r["refinement"] = ({k: float(scalar(v)) for k, v in f["refinement"].attrs.items()}
                           if "refinement" in f else None)
        # The min_time tour against its lower bound (absent in files written before the gap existed).
        r["gap"] = None
        if "gap" in f:
            g = f["gap"].attrs
            r["gap"] = {k: (text(g[k]) if k == "bound_method" else float(scalar(g[k]))) for k in g}
        traj = f["trajectory"]
        r["rate"] = float(scalar(traj.attrs["rate"])) if "rate" in traj.attrs else None
        r["traj"] = {d: traj[d][()] for d in ("t", "segment", "q", "qd", "tau") if d in traj}
        if "tip" in traj:
            r["traj"]["tip"] = traj["tip"][()]
        robot = f["robot"].attrs
        r["limits"] = {k: np.asarray(robot[k], dtype=float)
                       for k in ("torque_limits", "velocity_limits", "lower", "upper") if k in robot}
        r["planes"] = f["obstacles/planes"][()] if "obstacles/planes" in f else np.zeros((0, 7))
        r["convergence"] = np.atleast_2d(f["ga/convergence"][()])
        # The GA's clock at its epoch boundaries (absent in files written before it was recorded).
        r["epochs"] = None
        if "ga/epoch_generation" in f and "ga/epoch_seconds" in f:
            r["epochs"] = (np.asarray(f["ga/epoch_generation"][()], dtype=int),
                           np.asarray(f["ga/epoch_seconds"][()], dtype=float))
        r["timing"] = {k: float(scalar(v)) for k, v in f["timing"].attrs.items()}
        r["pairs"] = {k: int(scalar(v)) for k, v in f["pairs"].attrs.items()}
    return r


def compare_with_summary(outdir, r):
    """Warnings for every value where summary.json disagrees with results.h5."""
    path = os.path.join(outdir, "summary.json")
    if not os.path.isfile(path):
        return []
    try:
        with open(path, encoding="utf-8") as f:
            s = json.load(f)
    except (OSError, ValueError) as e:
        return [f"{path} unreadable: {e}"]
    warnings = []
    if s.get("job") != r["job"]:
        warnings.append(f"summary.json is for job {s.get('job')!r}, results.h5 for {r['job']!r}")
    for m in METHODS:
        got = s.get("methods", {}).get(m, {}).get("total_time")
        if got is None or not math.isclose(got, r["tours"][m]["total_time"], rel_tol=1e-9):
            warnings.append(f"{m} total_time: summary.json {got}, results.h5 {r['tours'][m]['total_time']}")
    return warnings


# ----------------------------------------------------------------------------- markdown
def fmt(x, digits):
    return "inf" if not math.isfinite(x) else f"{x:.{digits}f}"


def table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    # A pipe inside a value (a stop reason, say) would split the cell; check_report.py unescapes it.
    lines += ["| " + " | ".join(str(c).replace("|", "\\|") for c in row) + " |" for row in rows]
    return lines


def legs_of(tour, closed):
    c = [int(x) for x in tour["configs"]]
    legs = list(zip(c[:-1], c[1:]))
    return legs + [(c[-1], c[0])] if closed and len(c) > 1 else legs


def percent(new, base):
    return 100.0 * (base - new) / base if base else float("nan")


def pair_value(r, key, a, b):
    """matrix/<key> of the transfer a → b in either layout (a sparse matrix holds every tour's pairs)."""
    if r["layout"] == "sparse":
        return r[key][r["pair_index"][(a, b)]]
    return r[key][a, b]


def between_points(r):
    """Mask of the matrix entries that join two different points (every entry of a sparse one)."""
    if r["layout"] == "sparse":
        return np.ones(len(r["time"]), dtype=bool)
    return np.not_equal.outer(r["config_point"], r["config_point"])


def path_gain_summary(r):
    """Median and range of the path-shape gain over the straight joint line, solved pairs only."""
    t, st = r["time"], r["straight_time"]
    ok = between_points(r) & np.isfinite(t) & np.isfinite(st) & (st > 0)
    if not ok.any():
        return None
    gain = 100.0 * (st[ok] - t[ok]) / st[ok]
    return float(np.median(gain)), float(gain.min()), float(gain.max())


def long_tour(r):
    return len(r["tours"]["min_time"]["transfer_times"]) > MAX_TABLE_ROWS


def schedule_cell(r, m):
    """The full schedule, or for a long tour its first points and where the rest is."""
    order, closed = r["tours"][m]["order"], r["closed"]
    if not long_tour(r):
        return schedule_string(order, closed)
    return f"{schedule_string(order[:SCHEDULE_HEAD], False)}-… ({len(order)} points; full order in transfers_{m}.csv)"


TRANSFER_COLUMNS = ["#", "From", "To", "Branches", "Time (s)", "Length (m)", "Status", "Gain vs straight (%)"]


def transfer_rows(r, m):
    tour = r["tours"][m]
    rows = []
    for i, (a, b) in enumerate(legs_of(tour, r["closed"])):
        st = pair_value(r, "straight_time", a, b)
        tt = float(tour["transfer_times"][i])
        shape_gain = percent(tt, st) if math.isfinite(st) and st > 0 else float("nan")
        rows.append([i + 1, r["config_point"][a] + 1, r["config_point"][b] + 1,
                     f"{r['branch'][a]} → {r['branch'][b]}", fmt(tt, 4),
                     fmt(float(tour["transfer_lengths"][i]), 4), pair_value(r, "status", a, b),
                     "–" if math.isnan(shape_gain) else f"{shape_gain:.1f}"])
    return rows


def write_transfer_csvs(r, outdir):
    """transfers_<method>.csv for a long tour: the table report.md would hold, one row per transfer."""
    import csv
    if not long_tour(r):
        return
    for m in METHODS:
        with open(os.path.join(outdir, f"transfers_{m}.csv"), "w", encoding="utf-8", newline="") as f:
            w = csv.writer(f)
            w.writerow(TRANSFER_COLUMNS)
            w.writerows(transfer_rows(r, m))


def gap_rows(r):
    """The min_time tour's certified gap: its cost, the lower bound of the min_time problem, the gap."""
    g = r["gap"]
    if g is None:
        return []
    bound, gap = g.get("lower_bound", float("nan")), g.get("gap", float("nan"))
    rows = [["Lower bound of min_time (s)",
             f"{bound:.6g} ({g.get('bound_method', '?')}, {int(g.get('bound_iterations', 0))} iterations)"
             if math.isfinite(bound) else f"none ({g.get('bound_method', '?')})"]]
    rows.append(["Gap of min_time to the bound",
                 f"{100 * gap:.3f} % (the tour is at most this far above the optimum)" if math.isfinite(gap) else "unknown"])
    cbound, cgap = g.get("candidate_bound", bound), g.get("candidate_gap", float("nan"))
    if cbound != bound and math.isfinite(cgap):
        rows.append(["Gap on the held pairs only",
                     f"{100 * cgap:.3f} % (bound {cbound:.6g} s on the tours over the sparse matrix's pairs; "
                     "not a bound on every tour)"])
    return rows


def markdown(r):
    tours, closed = r["tours"], r["closed"]
    n, k = len(r["points"]), len(r["q"])
    out = [f"# robotour report: {r['job']}", "",
           f"Rendered by scripts/report.py from `{os.path.basename(r['path'])}` "
           f"(schema {r['schema']}, robotour {r['version']}).", "", "## Run", ""]
    out += table(["Field", "Value"], [
        ["Job", r["job"]], ["Robot", r["robot"]], ["Points", n], ["Configurations", k],
        ["Tour", "closed" if closed else "open"], ["Threads", r["threads"]], ["Seed", r["seed"]],
        ["GA stop reason", r["stop_reason"]]] + gap_rows(r))
    if len(r["planes"]):
        out += ["", "Obstacle planes (the tool tip stays on the side opposite the normal):", ""]
        out += table(["Point (m)", "Normal", "Clearance (m)"], [
            [", ".join(f"{v:g}" for v in p[:3]), ", ".join(f"{v:g}" for v in p[3:6]), f"{p[6]:g}"]
            for p in r["planes"]])

    out += ["", "## Schedules", "",
            "Point numbers are 1-based" + (", and the closed tour returns to its first point." if closed else ".")
            + " Motion time is the sum of the verified minimum transfer times.", ""]
    out += table(["Method", "Schedule", "Motion time (s)", "Path length (m)", "Angular travel (rad)"], [
        [m, schedule_cell(r, m), fmt(tours[m]["total_time"], 4),
         fmt(tours[m]["path_length"], 4), fmt(tours[m]["angular_travel"], 4)] for m in METHODS])

    ref = r.get("refinement")
    if ref:
        out += ["", "## Tour refinement", "",
                f"The tours' transfers were re-timed on the sharp grid ({int(ref['grid'])} intervals, the same "
                f"certified paths, verified as every transfer) and min_time re-sequenced on the refined times "
                f"({int(ref['rounds'])} round(s), {'settled' if ref['converged'] else 'stopped at the round cap'}"
                f"{'' if ref['resequenced'] else '; sparse matrix: re-timed only'}); {int(ref['faster'])} of "
                f"{int(ref['transfers'])} re-timed transfers got faster, in {fmt(ref['seconds'], 2)} s. The "
                "schedules above and below use the refined times.", ""]
        out += table(["Method", "Matrix motion time (s)", "Refined motion time (s)", "Gain (%)"], [
            [m, fmt(tours[m]["matrix_total_time"], 4), fmt(tours[m]["total_time"], 4),
             fmt(percent(tours[m]["total_time"], tours[m]["matrix_total_time"]), 3)]
            for m in METHODS if "matrix_total_time" in tours[m]])

    mt = tours["min_time"]
    out += ["", "## Improvement of min_time", "",
            "Improvement = (baseline − min_time) / baseline motion time; path length change > 0 means the "
            "minimum-time tour is longer in the task space.", ""]
    out += table(["Baseline", "Baseline motion time (s)", "Improvement (%)", "Path length change (%)"], [
        [m, fmt(tours[m]["total_time"], 4), fmt(percent(mt["total_time"], tours[m]["total_time"]), 2),
         fmt(-percent(mt["path_length"], tours[m]["path_length"]), 2)] for m in ("min_distance", "min_angle")])

    timing = r["timing"]
    out += ["", "## Computation time", ""]
    out += table(["Phase", "Wall time (s)"], [
        [label, fmt(timing[key], 3)] for key, label in
        (("ik_s", "IK"), ("candidates_s", "Choosing candidates (part of the matrix)"),
         ("matrix_s", "Transfer matrix"), ("on_demand_s", "On-demand transfers"), ("sequence_s", "Sequencing"),
         ("total_s", "Total"))
        if key in timing and (r["layout"] == "sparse" or key not in ("candidates_s", "on_demand_s"))])

    p = r["pairs"]
    out += ["", "## Transfer pairs", ""]
    out += table(["Total", "Solved", "From cache", "Failed"],
                 [[p.get("total", "?"), p.get("solved", "?"), p.get("from_cache", "?"), p.get("failed", "?")]])
    if r["layout"] == "sparse":
        held = len(r["time"])
        out += ["", f"Sparse matrix (sequence.matrix: sparse, K = {r['candidates']} candidate successors per "
                    f"configuration): {held} directed pairs held of {k * k - k} between configurations, "
                    f"{int(r['on_demand'].sum())} of them solved on demand because a tour needed them. Every "
                    "transfer of every tour is an exact, verified solve."]
    statuses, counts = np.unique(r["status"][between_points(r)].astype(str), return_counts=True)
    out += ["", "Matrix entries between different points by solver status:", ""]
    out += table(["Status", "Entries"], [[s, int(c)] for s, c in zip(statuses, counts)])
    gain = path_gain_summary(r)
    if gain:
        out += ["", f"Path-shape gain over the straight joint line: median {gain[0]:.1f} %, "
                    f"range {gain[1]:.1f} to {gain[2]:.1f} % over the solved pairs."]

    for m in METHODS:
        tour = tours[m]
        out += ["", f"### {m} transfers", ""]
        if long_tour(r):
            out += [f"Tour of {METHOD_TITLES[m]}: {len(tour['transfer_times'])} transfers, listed in "
                    f"[transfers_{m}.csv](transfers_{m}.csv) (columns as below for short tours: "
                    + ", ".join(TRANSFER_COLUMNS) + ")."]
            continue
        out += [f"Tour of {METHOD_TITLES[m]}: {schedule_string(tour['order'], closed)}.", ""]
        out += table(TRANSFER_COLUMNS, transfer_rows(r, m))

    out += ["", "## Figures", ""]
    captions = {"tours.png": "Tours in the work plane", "transfer_times.png": "Transfer times per method",
                "profiles.png": "Longest min_time transfer: joint angle, velocity and torque with bounds",
                "convergence.png": "GA convergence per island",
                "gap.png": "Certified gap of the best min_time tour over the GA's time"}
    for name in FIGURES:
        out += [f"![{captions[name]}]({name})", ""]
    return "\n".join(out)


# ----------------------------------------------------------------------------- figures
def plane_projection(points):
    """2-D coordinates of the points in their best-fit plane, with axis labels and the plane's name.
    A plane normal to a world axis (the usual work plane x = const) keeps the two other world
    axes, so the plot reads in the robot's coordinates."""
    centroid = points.mean(axis=0)
    if len(points) >= 3:
        # The reduced SVD: the full one also forms U, n × n (0.8 GB at 10,000 points, 1.6 GB peak).
        normal = np.linalg.svd(points - centroid, full_matrices=False)[2][2]
    else:
        normal = np.array([1.0, 0.0, 0.0])
    axis = int(np.argmax(np.abs(normal)))
    names = "xyz"
    if abs(normal[axis]) > 0.999:
        keep = [i for i in range(3) if i != axis]
        return (lambda p: np.asarray(p)[..., keep]), (f"{names[keep[0]]} (m)", f"{names[keep[1]]} (m)"), \
            f"{names[axis]} = {centroid[axis]:.3g} m"
    # A tilted plane: v is the in-plane direction closest to world up, so "up" stays up.
    v = np.array([0.0, 0.0, 1.0]) - normal[2] * normal
    v /= np.linalg.norm(v)
    u = np.cross(v, normal)
    fmt_axis = lambda a: "(" + ", ".join(f"{c:.2f}" for c in a) + ")"  # noqa: E731
    return (lambda p: np.stack([(np.asarray(p) - centroid) @ u, (np.asarray(p) - centroid) @ v], axis=-1)), \
        (f"u (m) along {fmt_axis(u)}", f"v (m) along {fmt_axis(v)}"), "best-fit plane"


def branch_name(configuration_name):
    """The IK branch of a configuration name: front_up_flip@30 -> front_up_flip."""
    return configuration_name.split("@", 1)[0]


def plot_tours(r, plt, path):
    project, labels, plane_name = plane_projection(r["points"])
    xy = project(r["points"])
    # One marker per IK branch; a six-axis configuration's rotation tag (front_up_flip@30) is left
    # out, so the (at most 8) branches each keep one marker however many rotations are sampled.
    branch_of = lambda c: branch_name(r["branch"][int(c)])  # noqa: E731
    branches = sorted(set(branch_of(c) for m in METHODS for c in r["tours"][m]["configs"]))
    markers = dict(zip(branches, itertools.cycle("osD^vP*X")))
    # Shared axes need explicit limits for an equal aspect: the points' box plus a margin. The
    # figure height follows the box's aspect so that titles, labels and legends all fit.
    lo, hi = xy.min(axis=0), xy.max(axis=0)
    pad = 0.08 * max(float((hi - lo).max()), 1e-3)
    aspect = (hi[1] - lo[1] + 2 * pad) / (hi[0] - lo[0] + 2 * pad)
    fig, axes = plt.subplots(1, 3, figsize=(16, min(10.0, max(4.0, 4.6 * aspect + 2.0))),
                             sharex=True, sharey=True)
    for ax, m in zip(axes, METHODS):
        tour = r["tours"][m]
        order = [int(i) for i in tour["order"]]
        seq = order + ([order[0]] if r["closed"] and len(order) > 1 else [])
        if len(xy) > MAX_TABLE_ROWS:  # thousands of arrows are a blur: one thin polyline instead
            ax.plot(xy[seq, 0], xy[seq, 1], color="tab:blue", lw=0.4, zorder=2)
        else:
            for a, b in zip(seq[:-1], seq[1:]):
                ax.annotate("", xy=xy[b], xytext=xy[a],
                            arrowprops=dict(arrowstyle="-|>", color="tab:blue", lw=1.4 if len(xy) <= 30 else 0.9,
                                            shrinkA=5, shrinkB=5, mutation_scale=12 if len(xy) <= 30 else 7))
        if m == "min_time" and "tip" in r["traj"] and len(r["traj"]["tip"]) and len(xy) <= MAX_TABLE_ROWS:
            tip = project(r["traj"]["tip"])
            ax.plot(tip[:, 0], tip[:, 1], color="0.6", lw=0.8, ls="--", label="tool-tip path", zorder=1)
        for branch in branches:
            sel = [p for p, c in zip(order, tour["configs"]) if branch_of(c) == branch]
            if sel:
                ax.scatter(xy[sel, 0], xy[sel, 1], s=60 if len(xy) <= 30 else 25 if len(xy) <= MAX_TABLE_ROWS else 3,
                           marker=markers[branch], linewidths=None if len(xy) <= MAX_TABLE_ROWS else 0,
                           color="tab:orange", edgecolor="k", zorder=3, label=branch if len(branches) > 1 else None)
        ax.scatter(*xy[order[0]], s=220 if len(xy) <= 30 else 110, facecolor="none", edgecolor="tab:red", lw=2, zorder=4, label="start")
        # Numbered as in the paper's figure; the labels shrink with the point count to stay legible.
        label_size = 9 if len(xy) <= 30 else 6 if len(xy) <= 120 else 0
        for i in range(len(xy) if label_size else 0):
            ax.annotate(str(i + 1), xy[i], xytext=(4, 4), textcoords="offset points", fontsize=label_size,
                        fontweight="bold", zorder=5)
        ax.set_title(f"{m}: {METHOD_TITLES[m]}\nT = {tour['total_time']:.3f} s, "
                     f"L = {tour['path_length']:.3f} m", fontsize=11)
        ax.set_xlabel(labels[0])
        ax.set_xlim(lo[0] - pad, hi[0] + pad)
        ax.set_ylim(lo[1] - pad, hi[1] + pad)
        ax.set_aspect("equal", adjustable="box")
        ax.grid(alpha=0.3)
        # Below the panel, so it never hides a point.
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.09), ncol=4, fontsize=8, frameon=False)
    axes[0].set_ylabel(labels[1])
    fig.suptitle(f"{r['job']}: tours in the work plane ({plane_name}), {'closed' if r['closed'] else 'open'}",
                 fontsize=13)
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    fig.savefig(path, dpi=110, bbox_inches="tight")  # keeps the legends below the panels
    plt.close(fig)


def plot_transfer_times(r, plt, path):
    fig, axes = plt.subplots(3, 1, figsize=(12, 8.5), sharey=True)
    for ax, m in zip(axes, METHODS):
        tour = r["tours"][m]
        times = np.asarray(tour["transfer_times"], dtype=float)
        legs = legs_of(tour, r["closed"])
        names = [f"{r['config_point'][a] + 1}→{r['config_point'][b] + 1}" for a, b in legs]
        x = np.arange(len(times))
        color = {"min_time": "tab:blue", "min_distance": "tab:green", "min_angle": "tab:purple"}[m]
        if len(times) > MAX_TABLE_ROWS:  # bars thinner than a pixel: a line of the same values
            ax.plot(x, times, color=color, lw=0.5)
        else:
            ax.bar(x, times, color=color)
        ax.axhline(times.mean() if len(times) else 0.0, color="k", lw=0.8, ls=":", label="mean")
        step = max(1, int(math.ceil(len(x) / 30)))
        ax.set_xticks(x[::step])
        ax.set_xticklabels(names[::step], fontsize=8, rotation=0 if len(x) <= 15 else 90)
        ax.set_xlim(-0.6, len(x) - 0.4)
        ax.set_ylabel("transfer time (s)")
        ax.set_title(f"{m}: {METHOD_TITLES[m]} (total {tour['total_time']:.3f} s)", fontsize=11)
        ax.grid(axis="y", alpha=0.3)
        ax.legend(loc="upper right", fontsize=8)
    axes[-1].set_xlabel("transfer (from point → to point, in visiting order)")
    fig.suptitle(f"{r['job']}: transfer times", fontsize=13)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_profiles(r, plt, path):
    traj, tour = r["traj"], r["tours"]["min_time"]
    dof = int(np.asarray(r["q"]).shape[1]) if np.asarray(r["q"]).ndim == 2 else 3
    fig, axes = plt.subplots(3, dof, figsize=(4.4 * dof, 9), sharex=True, squeeze=False)
    times = np.asarray(tour["transfer_times"], dtype=float)
    finite = np.where(np.isfinite(times))[0]
    if len(finite) == 0 or len(traj["t"]) == 0:
        fig.text(0.5, 0.5, "no min_time transfer to show", ha="center", fontsize=14)
        fig.savefig(path, dpi=110)
        plt.close(fig)
        return
    seg = int(finite[np.argmax(times[finite])])
    a, b = legs_of(tour, r["closed"])[seg]
    sel = traj["segment"] == seg
    t = traj["t"][sel] - traj["t"][sel][0]
    lim = r["limits"]
    rows = (("q", "joint angle (rad)", [lim.get("lower"), lim.get("upper")]),
            ("qd", "velocity (rad/s)", [None if lim.get("velocity_limits") is None else -lim["velocity_limits"],
                                        lim.get("velocity_limits")]),
            ("tau", "torque (N·m)", [None if lim.get("torque_limits") is None else -lim["torque_limits"],
                                     lim.get("torque_limits")]))
    colors = ("tab:blue", "tab:orange", "tab:green", "tab:purple", "tab:brown", "tab:olive", "tab:cyan")
    for i, (key, label, bounds) in enumerate(rows):
        values = traj[key][sel]
        for j in range(dof):
            ax = axes[i, j]
            ax.plot(t, values[:, j], color=colors[j % len(colors)], lw=1.6)
            for bound in bounds:
                # Unbounded joints carry huge sentinel limits; drawing those would flatten the curve.
                if bound is not None and np.isfinite(bound[j]) and abs(bound[j]) < 1e6:
                    ax.axhline(bound[j], color="tab:red", ls="--", lw=1.1)
            ax.grid(alpha=0.3)
            if i == 0:
                ax.set_title(f"joint {j + 1}", fontsize=11)
            if j == 0:
                ax.set_ylabel(label)
            if i == 2:
                ax.set_xlabel("time in transfer (s)")
    fig.suptitle(f"{r['job']}: longest min_time transfer #{seg + 1}, point {r['config_point'][a] + 1} → "
                 f"{r['config_point'][b] + 1} ({r['branch'][a]} → {r['branch'][b]}), T = {times[seg]:.3f} s\n"
                 "dashed red: joint position, velocity and torque bounds", fontsize=12)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_convergence(r, plt, path):
    curves = np.where(np.isfinite(r["convergence"]), r["convergence"], np.nan)
    fig, ax = plt.subplots(figsize=(10, 5.5))
    generations = np.arange(curves.shape[1])
    # A run the sequencer solved exactly (small n) records one generation: show it as markers.
    few = curves.shape[1] <= 2
    for i, curve in enumerate(curves):
        ax.plot(generations, curve, lw=1.4, marker="o" if few else None, label=f"island {i + 1}")
    if few:
        ax.set_xlim(-0.5, max(curves.shape[1] - 0.5, 1.5))
        ax.set_xticks(generations)
        ax.text(0.02, 0.04, f"{curves.shape[1]} generation(s) recorded: the sequencer stopped at once "
                f"({r['stop_reason']})", transform=ax.transAxes, fontsize=10, color="0.3")
    styles = {"min_distance": ("tab:green", "--"), "min_angle": ("tab:purple", "-.")}
    for m, (color, ls) in styles.items():
        ax.axhline(r["tours"][m]["total_time"], color=color, ls=ls, lw=1.1,
                   label=f"{m} baseline ({r['tours'][m]['total_time']:.3f} s)")
    ax.axhline(r["tours"]["min_time"]["total_time"], color="k", ls=":", lw=1.1,
               label=f"final min_time ({r['tours']['min_time']['total_time']:.3f} s)")
    g = r["gap"]
    if g is not None and math.isfinite(g.get("lower_bound", float("nan"))) and g["lower_bound"] > 0:
        ax.axhline(g["lower_bound"], color="tab:red", ls="--", lw=1.1,
                   label=f"lower bound ({g['lower_bound']:.3f} s, gap {100 * g['gap']:.2f} %)")
    ax.set_xlabel("generation")
    ax.set_ylabel("best tour motion time (s)")
    ax.set_title(f"{r['job']}: GA convergence per island (stop: {r['stop_reason']})", fontsize=12)
    ax.grid(alpha=0.3)
    ax.legend(loc="upper right", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def gap_over_time(r):
    """(x, gap %, x label, what a point is) of the GA's best min_time tour against the lower bound;
    None without a positive bound. x is the GA's seconds at each epoch boundary, or every
    generation in a file that holds no GA times."""
    g = r["gap"]
    bound = g.get("lower_bound", float("nan")) if g is not None else float("nan")
    if not (math.isfinite(bound) and bound > 0):
        return None
    curves = np.where(np.isfinite(r["convergence"]), r["convergence"], np.inf)
    best = curves.min(axis=0)  # the best over the islands after each generation
    if r["epochs"] is not None and len(r["epochs"][0]):
        generations, seconds = r["epochs"]
        generations = np.clip(generations, 0, len(best) - 1)
        x, label, point = seconds, "GA time (s)", "at each epoch boundary"
    else:
        generations = np.arange(len(best))
        x, label, point = generations.astype(float), "generation (this results.h5 holds no GA times)", "per generation"
    return x, 100.0 * (best[generations] - bound) / bound, label, point


def plot_gap(r, plt, path):
    fig, ax = plt.subplots(figsize=(10, 5.5))
    series = gap_over_time(r)
    if series is None:
        method = r["gap"]["bound_method"] if r["gap"] is not None else "no bound in this results.h5"
        ax.text(0.5, 0.5, f"gap unknown: no positive lower bound ({method})", transform=ax.transAxes,
                ha="center", va="center", fontsize=13, color="0.3")
        ax.set_xlabel("GA time (s)")
        ax.set_ylabel("gap to the lower bound (%)")
    else:
        x, gap, label, point = series
        finite = np.isfinite(gap)
        # Steps: between two recorded points the best tour is known to be at most the last one's.
        ax.plot(x[finite], gap[finite], marker="o", ms=4, lw=1.4, color="tab:red", drawstyle="steps-post",
                label=f"best min_time tour ({point})")
        positive = gap[finite]
        # A log axis where the gap spans a decade or more (a long run falls from percents to
        # hundredths); never with a zero gap (the tour at the bound), which a log axis cannot show.
        if len(positive) and positive.min() > 0 and positive.max() / positive.min() >= 10:
            ax.set_yscale("log")
            ax.yaxis.set_major_formatter(plt.FuncFormatter(lambda v, _: f"{v:g}"))
        if len(x) > 2 and x[finite].min() > 0 and x[finite].max() / x[finite].min() > 100:
            ax.set_xscale("log")
        low, high = (positive.min(), positive.max()) if len(positive) else (0.0, 0.0)
        for level in GAP_LEVELS_PERCENT:
            if low * 0.5 <= level <= high * 2:
                ax.axhline(level, color="0.5", ls=":", lw=1.0)
                ax.text(1.0, level, f" {level:g} %", transform=ax.get_yaxis_transform(), va="center", fontsize=9,
                        color="0.4")
        ax.set_xlabel(label)
        ax.set_ylabel("gap to the lower bound (%)")
        ax.legend(loc="upper right", fontsize=9)
    g = r["gap"]
    final = (f"final gap {100 * g['gap']:.3f} %, bound {g['lower_bound']:.6g} s ({g['bound_method']})"
             if g is not None and math.isfinite(g.get("gap", float("nan"))) else "gap unknown")
    ax.set_title(f"{r['job']}: certified gap over time ({final})", fontsize=12)
    ax.grid(alpha=0.3, which="both")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def render(outdir):
    r = load_results(outdir)
    for w in compare_with_summary(outdir, r):
        print(f"report.py: warning: {w}", file=sys.stderr)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    for name, plot in zip(FIGURES, (plot_tours, plot_transfer_times, plot_profiles, plot_convergence, plot_gap)):
        plot(r, plt, os.path.join(outdir, name))
    write_transfer_csvs(r, outdir)
    with open(os.path.join(outdir, "report.md"), "w", encoding="utf-8") as f:
        f.write(markdown(r) + "\n")
    import report_html  # beside this file: the 3D viewer, report.html

    report_html.write_report_html(outdir)


def main(argv):
    if len(argv) != 2 or argv[1] in ("-h", "--help"):
        print(__doc__, file=sys.stderr)
        return 0 if len(argv) == 2 else 2
    try:
        render(argv[1])
    except ReportError as e:
        print(f"report.py: error: {e}", file=sys.stderr)
        return 2
    print(f"report.py: wrote {os.path.join(argv[1], 'report.md')}, report.html and {len(FIGURES)} figures")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
