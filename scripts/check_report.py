#!/usr/bin/python3
"""Verifies a rendered report against the run's summary.json.

  /usr/bin/python3 scripts/check_report.py OUTDIR

Checks that OUTDIR/report.md and every figure exist, that each PNG is a complete, valid PNG file
(signature, chunk CRCs, IHDR first, IEND last) with a drawn, non-blank image, that report.md links
them, and that every number report.md prints from summary.json (run facts, schedules, totals,
improvements, phase times, pair counts, every transfer's time and length) equals summary.json's
value to the printed precision. Prints every problem found and exits 1 if there is any, 2 if the
inputs cannot be read, 0 when the report is faithful. The table layout it reads is the one
scripts/report.py writes.
"""
import json
import math
import os
import re
import struct
import sys
import zlib

FIGURES = ("tours.png", "transfer_times.png", "profiles.png", "convergence.png", "gap.png")
METHODS = ("min_time", "min_distance", "min_angle")
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
MIN_PNG_BYTES = 5000  # a figure with axes, text and curves is far larger; a blank one is smaller


def png_problems(path):
    """Structural PNG check without any image library, plus a pixel check with matplotlib."""
    if not os.path.isfile(path):
        return [f"{path}: missing"]
    with open(path, "rb") as f:
        data = f.read()
    if len(data) < MIN_PNG_BYTES:
        return [f"{path}: only {len(data)} bytes"]
    if not data.startswith(PNG_SIGNATURE):
        return [f"{path}: not a PNG (bad signature)"]
    pos, chunks = len(PNG_SIGNATURE), []
    while pos + 12 <= len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if len(body) != length or pos + 12 + length > len(data):
            return [f"{path}: truncated {kind!r} chunk"]
        (crc,) = struct.unpack(">I", data[pos + 8 + length:pos + 12 + length])
        if zlib.crc32(kind + body) & 0xFFFFFFFF != crc:
            return [f"{path}: CRC mismatch in {kind!r} chunk"]
        chunks.append((kind, body))
        pos += 12 + length
    if not chunks or chunks[0][0] != b"IHDR" or chunks[-1][0] != b"IEND" or pos != len(data):
        return [f"{path}: chunk structure broken (IHDR first, IEND last expected)"]
    width, height = struct.unpack(">II", chunks[0][1][:8])
    if width < 200 or height < 200:
        return [f"{path}: image only {width}x{height} pixels"]
    try:
        import matplotlib.image as mpimg
        import numpy as np

        pixels = mpimg.imread(path)
    except Exception as e:  # any decoder failure means the file is unusable
        return [f"{path}: cannot be decoded ({e})"]
    if float(np.ptp(pixels[..., :3])) == 0.0:
        return [f"{path}: image is a single flat colour"]
    return []


def tables_by_heading(markdown):
    """{heading text: [table rows as lists of cell strings]} for each table after a heading (##/###)."""
    tables, heading, in_table = {}, None, False
    for line in markdown.splitlines():
        if line.startswith("#"):
            heading, in_table = line.lstrip("#").strip(), False
            continue
        if line.startswith("|") and heading is not None:
            # Cells are split on unescaped pipes; report.py escapes a pipe inside a value as \|.
            cells = [c.strip().replace("\\|", "|") for c in re.split(r"(?<!\\)\|", line.strip()[1:-1])]
            if not in_table:
                tables.setdefault(heading, [])
                tables[heading].append(("header", cells))
                in_table = True
            elif all(re.fullmatch(r":?-+:?", c) for c in cells):
                continue
            else:
                tables[heading].append(("row", cells))
        else:
            in_table = False
    return tables


def rows_of(tables, heading, problems):
    """Data rows of the first table under `heading`, as dicts keyed by the header cells."""
    if heading not in tables:
        problems.append(f"report.md: no table under heading '{heading}'")
        return []
    header, rows = None, []
    for kind, cells in tables[heading]:
        if kind == "header":
            if header is not None:
                break
            header = cells
        else:
            rows.append(dict(zip(header, cells)))
    return rows


def matches(printed, expected, where, problems, scale=1.0):
    """printed (a decimal string) must equal expected*scale rounded to printed's number of decimals."""
    if expected is None:
        problems.append(f"{where}: summary.json has no value")
        return
    value = float(expected) * scale
    if printed == "inf":
        if not math.isinf(value):
            problems.append(f"{where}: report says inf, summary.json {value}")
        return
    m = re.fullmatch(r"-?\d+(\.(\d+))?", printed or "")
    if not m:
        problems.append(f"{where}: '{printed}' is not a number")
        return
    decimals = len(m.group(2) or "")
    half_ulp = 0.5 * 10.0 ** -decimals
    if abs(float(printed) - value) > half_ulp * (1 + 1e-9) + 1e-12:
        problems.append(f"{where}: report says {printed}, summary.json has {value!r}")


def same(printed, expected, where, problems):
    if str(printed) != str(expected):
        problems.append(f"{where}: report says '{printed}', summary.json has '{expected}'")


def schedule_string(order, closed):
    ids = [int(i) + 1 for i in order]
    if closed and ids:
        ids.append(ids[0])
    return "-".join(map(str, ids))


def check(outdir):
    problems = []
    md_path, summary_path = os.path.join(outdir, "report.md"), os.path.join(outdir, "summary.json")
    for path in (md_path, summary_path):
        if not os.path.isfile(path):
            raise FileNotFoundError(f"{path} not found")
    with open(summary_path, encoding="utf-8") as f:
        s = json.load(f)
    if s.get("schema") != "robotour.summary/1":
        raise ValueError(f"{summary_path}: schema {s.get('schema')!r}, expected 'robotour.summary/1'")
    with open(md_path, encoding="utf-8") as f:
        md = f.read()

    for name in FIGURES:
        problems += png_problems(os.path.join(outdir, name))
        if f"]({name})" not in md:
            problems.append(f"report.md: does not link {name}")

    tables = tables_by_heading(md)
    run = {row.get("Field"): row.get("Value") for row in rows_of(tables, "Run", problems)}
    for field, key in (("Job", "job"), ("Robot", "robot"), ("Points", "points"), ("Configurations", "configs"),
                       ("Threads", "threads"), ("Seed", "seed"), ("GA stop reason", "stop_reason")):
        expected = s.get(key)
        if isinstance(expected, list):  # points/configs may be given as the lists themselves
            expected = len(expected)
        same(run.get(field), expected, f"Run/{field}", problems)

    # The certified gap (summary.json "gap", docs/formats.md): the report's percentage is its own.
    gap = (s.get("gap") or {}).get("gap")
    if "gap" in s:
        printed = (run.get("Gap of min_time to the bound") or "").split(" ")[0]
        if gap is None:
            same(printed, "unknown", "Run/Gap", problems)
        else:
            matches(printed, gap, "Run/Gap", problems, scale=100.0)

    methods = s["methods"]
    # A closed tour has as many transfers as points, an open one one fewer; the engine also states
    # the kind in "tour" (not part of the documented schema, so it is only cross-checked).
    mt = methods["min_time"]
    closed = len(mt["transfer_times"]) == len(mt["order"])
    if s.get("tour", "closed" if closed else "open") != ("closed" if closed else "open"):
        problems.append(f"summary.json: tour '{s['tour']}' but {len(mt['transfer_times'])} transfers "
                        f"for {len(mt['order'])} points")
    same(run.get("Tour"), "closed" if closed else "open", "Run/Tour", problems)

    schedules = {row.get("Method"): row for row in rows_of(tables, "Schedules", problems)}
    for m in METHODS:
        row, data = schedules.get(m), methods[m]
        if row is None:
            problems.append(f"Schedules: no row for {m}")
            continue
        full = schedule_string(data["order"], closed)
        cell = row.get("Schedule") or ""
        csv_name = f"transfers_{m}.csv"
        if cell.endswith(f"full order in {csv_name})"):  # a long tour: its start here, the rest in the CSV
            head = cell.split("-…")[0]
            if not full.startswith(head + "-"):
                problems.append(f"Schedules/{m}/schedule: report.md starts {head!r}, summary.json {full[:len(head)]!r}")
        else:
            same(cell, full, f"Schedules/{m}/schedule", problems)
        for column, key in (("Motion time (s)", "total_time"), ("Path length (m)", "path_length"),
                            ("Angular travel (rad)", "angular_travel")):
            matches(row.get(column), data.get(key), f"Schedules/{m}/{column}", problems)

    improvement = {row.get("Baseline"): row for row in rows_of(tables, "Improvement of min_time", problems)}
    for m in ("min_distance", "min_angle"):
        row = improvement.get(m)
        if row is None:
            problems.append(f"Improvement: no row for {m}")
            continue
        matches(row.get("Baseline motion time (s)"), methods[m]["total_time"], f"Improvement/{m}/time", problems)
        matches(row.get("Improvement (%)"), s.get("improvement", {}).get(f"vs_{m}"),
                f"Improvement/{m}/percent", problems, scale=100.0)
        length_change = (mt["path_length"] - methods[m]["path_length"]) / methods[m]["path_length"]
        matches(row.get("Path length change (%)"), length_change, f"Improvement/{m}/length change",
                problems, scale=100.0)

    timing = {row.get("Phase"): row.get("Wall time (s)") for row in rows_of(tables, "Computation time", problems)}
    for phase, key in (("IK", "ik_s"), ("Transfer matrix", "matrix_s"), ("Sequencing", "sequence_s"),
                       ("Total", "total_s")):
        matches(timing.get(phase), s.get("timing", {}).get(key), f"Computation time/{phase}", problems)

    pair_rows = rows_of(tables, "Transfer pairs", problems)
    if pair_rows:
        for column, key in (("Total", "total"), ("Solved", "solved"), ("From cache", "from_cache"),
                            ("Failed", "failed")):
            same(pair_rows[0].get(column), s.get("pairs", {}).get(key), f"Transfer pairs/{column}", problems)

    for m in METHODS:
        data, heading = methods[m], f"{m} transfers"
        csv_path = os.path.join(outdir, f"transfers_{m}.csv")
        if f"](transfers_{m}.csv)" in md:  # a long tour's table lives in the CSV report.md links
            if not os.path.isfile(csv_path):
                problems.append(f"{heading}: report.md links transfers_{m}.csv, which is missing")
                continue
            import csv
            with open(csv_path, encoding="utf-8", newline="") as f:
                rows = list(csv.DictReader(f))
        else:
            rows = rows_of(tables, heading, problems)
        order = data["order"]
        if len(rows) != len(data["transfer_times"]):
            problems.append(f"{heading}: {len(rows)} rows, "
                            f"summary.json has {len(data['transfer_times'])} transfers")
            continue
        for i, row in enumerate(rows):
            where = f"{heading}/#{i + 1}"
            same(row.get("#"), i + 1, f"{where}/index", problems)
            same(row.get("From"), order[i] + 1, f"{where}/from", problems)
            same(row.get("To"), order[(i + 1) % len(order)] + 1, f"{where}/to", problems)
            if "branches" in data:
                same(row.get("Branches"), f"{data['branches'][i]} → {data['branches'][(i + 1) % len(order)]}",
                     f"{where}/branches", problems)
            matches(row.get("Time (s)"), data["transfer_times"][i], f"{where}/time", problems)
            matches(row.get("Length (m)"), data["transfer_lengths"][i], f"{where}/length", problems)
    return problems


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    try:
        problems = check(argv[1])
    except (OSError, ValueError, KeyError) as e:
        print(f"check_report.py: error: cannot check {argv[1]}: {e!r}", file=sys.stderr)
        return 2
    if problems:
        print(f"check_report.py: {len(problems)} problem(s) in {argv[1]}:", file=sys.stderr)
        for p in problems:
            print("  " + p, file=sys.stderr)
        return 1
    print(f"check_report.py: {argv[1]}: report.md matches summary.json; {len(FIGURES)} figures valid")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
