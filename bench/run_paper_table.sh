#!/usr/bin/env bash
# Reproduces the source paper's Table 1 (computation time of the 10/25/50/100-point tasks) with
# robotour and writes the comparison into its own section of bench/RESULTS.md.
#
#   bench/run_paper_table.sh [--robotour BIN] [--out DIR] [--results FILE] [--all-branches]
#                            [--refine GRID KNOTS] [SIZE ...]
#
#   SIZE            any of 10 25 50 100 (default: all four), e.g. `bench/run_paper_table.sh 10` in CI
#   --robotour BIN  the robotour binary (default: $ROBOTOUR, else build/robotour in the repository)
#   --out DIR       where the runs' output directories go (default: out/paper_table)
#   --results FILE  the markdown file to update (default: bench/RESULTS.md)
#   --all-branches  run the jobs/task<N>_all.yaml variants (ik: all, generalised TSP) instead
#   --refine GRID KNOTS
#                   run each job with tour refinement (transfer.refine_grid GRID, refine_knots
#                   KNOTS): a copy of the job under DIR named task<N>_refined, its points by
#                   absolute path; its row's min_time is the refined tour (the matrix tour is
#                   summary.json's refinement.matrix_tour_time), and its times include refinement
#
# Each job runs as `robotour run jobs/task<N>.yaml --threads 2 --cache none --progress never`, so
# every transfer is solved from scratch (nothing comes from a cache). Per row the section records
# the paper's time, robotour's wall time per phase (summary.json timing), the process wall time,
# the speed-up, the three tours' motion times and min_time's improvement over both baselines.
# Rows of sizes not run this time are kept, so partial runs accumulate into one table.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
robotour="${ROBOTOUR:-$root/build/robotour}"
outroot="$root/out/paper_table"
results="$root/bench/RESULTS.md"
suffix=""
refine_grid=""
refine_knots=""
sizes=()
while [ $# -gt 0 ]; do
  case "$1" in
    --robotour) robotour="$2"; shift 2 ;;
    --out) outroot="$2"; shift 2 ;;
    --results) results="$2"; shift 2 ;;
    --all-branches) suffix="_all"; shift ;;
    --refine) refine_grid="$2"; refine_knots="$3"; shift 3 ;;
    -h|--help) sed -n '2,24p' "$0"; exit 0 ;;
    10|25|50|100) sizes+=("$1"); shift ;;
    *) echo "run_paper_table: unknown argument '$1' (sizes are 10 25 50 100)" >&2; exit 2 ;;
  esac
done
[ ${#sizes[@]} -gt 0 ] || sizes=(10 25 50 100)
[ -x "$robotour" ] || { echo "run_paper_table: robotour binary '$robotour' not found (build it or pass --robotour)" >&2; exit 2; }
py=/usr/bin/python3  # Debian's interpreter (the default python3 may be another one)
mkdir -p "$outroot"

runs=()
for n in "${sizes[@]}"; do
  job="$root/jobs/task${n}${suffix}.yaml"
  out="$outroot/task${n}${suffix}"
  if [ -n "$refine_grid" ]; then
    # The job as it is, with refinement on: a copy whose name and points path stand on their own.
    copy="$outroot/task${n}${suffix}_refined.yaml"
    "$py" - "$job" "$copy" "$refine_grid" "$refine_knots" <<'PYTHON'
import os
import sys

import yaml

source, copy, grid, knots = sys.argv[1:]
with open(source, encoding="utf-8") as f:
    job = yaml.safe_load(f)
job["name"] = job["name"] + "_refined"
job["task"]["points"] = os.path.join(os.path.dirname(os.path.abspath(source)), job["task"]["points"])
job.setdefault("transfer", {}).update({"refine_grid": int(grid), "refine_knots": int(knots)})
with open(copy, "w", encoding="utf-8") as f:
    yaml.safe_dump(job, f, sort_keys=False)
PYTHON
    job="$copy"
    out="$outroot/task${n}${suffix}_refined"
  fi
  rm -rf "$out"
  echo "run_paper_table: robotour run $(basename "$job") --threads 2 --cache none" >&2
  start=$(date +%s.%N)
  rc=0
  "$robotour" run "$job" --threads 2 --cache none --out "$out" --progress never || rc=$?
  end=$(date +%s.%N)
  if [ "$rc" -ne 0 ]; then
    echo "run_paper_table: robotour run $job failed with exit code $rc; RESULTS.md left unchanged" >&2
    exit 1
  fi
  [ -f "$out/summary.json" ] || { echo "run_paper_table: $out/summary.json missing" >&2; exit 1; }
  runs+=("$n" "$out/summary.json" "$(awk "BEGIN { print $end - $start }")")
done

# The machine line records the load too: on a shared machine the wall times are upper bounds.
machine="$(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores"
machine="$machine, load average $(cut -d' ' -f1-3 /proc/loadavg) at the end"
version="$("$robotour" --version 2>/dev/null | head -1 || echo 'robotour ?')"
machine="$machine; $version, source at commit $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo '?')"
command="bench/run_paper_table.sh ${suffix:+--all-branches }${refine_grid:+--refine $refine_grid $refine_knots }${sizes[*]}"
"$py" - "$results" "$machine" "$command" "${runs[@]}" <<'PYTHON'
"""Merges the new rows into the paper-table section of RESULTS.md (creating file or section)."""
import datetime
import json
import re
import sys

results, machine, command, *runs = sys.argv[1:]
PAPER_SECONDS = {10: 2 * 60 + 34, 25: 15 * 60 + 8, 50: 3600 + 19 * 60 + 23, 100: 2 * 3600 + 52 * 60 + 59}
BEGIN = "<!-- BEGIN paper-table: written by bench/run_paper_table.sh, rows are replaced per job -->"
END = "<!-- END paper-table -->"
HEADER = ["Job", "Points", "Configs", "Paper Table 1 (h:mm:ss)", "IK (s)", "Matrix (s)", "Sequence (s)",
          "Total (s)", "Process wall (s)", "Speed-up vs paper", "min_time (s)", "min_distance (s)",
          "min_angle (s)", "Gain vs min_distance (%)", "Gain vs min_angle (%)", "Pairs solved / cached / failed / total",
          "GA stop", "Recorded (UTC)"]


def hms(seconds):
    return f"{seconds // 3600}:{seconds % 3600 // 60:02d}:{seconds % 60:02d}"


def row_for(n, summary_path, wall):
    with open(summary_path, encoding="utf-8") as f:
        s = json.load(f)
    if s.get("schema") != "robotour.summary/1":
        sys.exit(f"run_paper_table: {summary_path} has schema {s.get('schema')!r}")
    t, m, p, imp = s["timing"], s["methods"], s["pairs"], s["improvement"]
    count = lambda v: len(v) if isinstance(v, list) else v  # noqa: E731
    paper = PAPER_SECONDS[n]
    return [s["job"], str(count(s["points"])), str(count(s["configs"])), hms(paper),
            f"{t['ik_s']:.3f}", f"{t['matrix_s']:.3f}", f"{t['sequence_s']:.3f}", f"{t['total_s']:.3f}",
            f"{float(wall):.2f}", f"{paper / t['total_s']:,.0f}×",
            f"{m['min_time']['total_time']:.4f}", f"{m['min_distance']['total_time']:.4f}",
            f"{m['min_angle']['total_time']:.4f}", f"{100 * imp['vs_min_distance']:.2f}",
            f"{100 * imp['vs_min_angle']:.2f}",
            f"{p['solved']} / {p['from_cache']} / {p['failed']} / {p['total']}",
            str(s.get("stop_reason", "?")).replace("|", "/"),
            datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M")]


new_rows = {}
for i in range(0, len(runs), 3):
    row = row_for(int(runs[i]), runs[i + 1], runs[i + 2])
    new_rows[row[0]] = row

try:
    with open(results, encoding="utf-8") as f:
        text = f.read()
except FileNotFoundError:
    text = "# Benchmark results\n\nEach helper records its measurements in a section of its own.\n"

rows = {}
if BEGIN in text and END in text:
    head, rest = text.split(BEGIN, 1)
    section, tail = rest.split(END, 1)
    for line in section.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if line.startswith("|") and len(cells) == len(HEADER) and cells[0] not in ("Job",) \
                and not re.fullmatch(r"-+", cells[0]):
            rows[cells[0]] = cells
else:
    head, tail = text.rstrip("\n") + "\n\n", "\n"
rows.update(new_rows)


def sort_key(job):
    m = re.match(r"task(\d+)(.*)", job)
    return (int(m.group(1)), m.group(2)) if m else (10 ** 9, job)


lines = [BEGIN, "## Source paper Table 1 vs robotour (report helper)", "",
         "The paper's computation times for its 10/25/50/100-point tasks against robotour's wall time per",
         "phase (summary.json `timing`) with `--threads 2 --cache none` (every transfer solved from",
         "scratch); Process wall includes start-up and writing the outputs. Speed-up = paper time /",
         "robotour total. Gains are min_time's motion-time improvement over each baseline tour, the",
         "paper's \"productivity\" (it reports 8–56 % on these tasks). Points: jobs/points/task<N>.csv.",
         "Rows task<N>_refined ran the same job with tour refinement (`--refine GRID KNOTS`): their",
         "tours are timed with the refined transfers, and their Total includes the refinement.",
         "", f"- Machine (last run): {machine}", f"- Last command: `{command}`", "",
         "| " + " | ".join(HEADER) + " |", "|" + "|".join("---" for _ in HEADER) + "|"]
lines += ["| " + " | ".join(rows[job]) + " |" for job in sorted(rows, key=sort_key)]
lines.append(END)
with open(results, "w", encoding="utf-8") as f:
    f.write(head + "\n".join(lines) + tail)
print(f"run_paper_table: updated {results} ({', '.join(sorted(new_rows, key=sort_key))})")
PYTHON
