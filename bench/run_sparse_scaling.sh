#!/usr/bin/env bash
# Large plane tasks through the sparse matrix (docs/sequencer.md): time and peak RSS per phase.
#   bench/run_sparse_scaling.sh [N ...]          (default: 200 1000)
# Environment: THREADS (2), IK (front_up; `all` for the GTSP case), MATRIX (sparse), K (default),
# WORK (/tmp/robotour-sparse-bench), BIN (build/robotour; a copy keeps a long run independent of
# rebuilds). For every N it generates the task
# (scripts/generate_plane_task.sh), then runs with a fresh cache
#   1. `robotour matrix`: IK, candidate estimates and the exact candidate transfers;
#   2. `robotour run` on that cache: sequencing (with on-demand transfers) and outputs,
# each under /usr/bin/time -v, so each phase's peak RSS is its own process's. Phase times come
# from summary.json (candidates_s, matrix_s, on_demand_s, sequence_s). One line per N.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${BIN:-$root/build/robotour}"
threads="${THREADS:-2}"
ik="${IK:-front_up}"
matrix="${MATRIX:-sparse}"
k="${K:-}"
work="${WORK:-/tmp/robotour-sparse-bench}"
sizes=("$@")
[ ${#sizes[@]} -eq 0 ] && sizes=(200 1000)
mkdir -p "$work"
printf "%-6s %-6s %-7s %8s %9s %8s %8s %9s %9s %10s %10s %11s\n" points ik matrix pairs candid_s matrix_s ondem_s \
  sequence_s total_s matrix_MiB run_MiB min_time_s
for n in "${sizes[@]}"; do
  job="$("$root/scripts/generate_plane_task.sh" "$n" "$work" "$ik" "$matrix" "$k")"
  name="$(basename "$job" .yaml)"
  cache="$work/$name.cache.h5"
  rm -f "$cache"
  rm -rf "$cache.segments" "$work/$name.out"
  /usr/bin/time -v "$bin" matrix "$job" --threads "$threads" --cache "$cache" --progress never \
    >"$work/$name.matrix.log" 2>"$work/$name.matrix.time"
  /usr/bin/time -v "$bin" run "$job" --threads "$threads" --cache "$cache" --out "$work/$name.out" --progress never \
    >"$work/$name.run.log" 2>"$work/$name.run.time"
  rss() { awk -F: '/Maximum resident/ {printf "%.0f", $2 / 1024}' "$1"; }
  wall() { awk '/Elapsed \(wall clock\)/ {n = split($NF, p, ":"); s = 0; for (i = 1; i <= n; ++i) s = s * 60 + p[i]; printf "%.1f", s}' "$1"; }
  /usr/bin/python3 - "$work/$name.out/summary.json" "$n" "$ik" "$matrix" "$(wall "$work/$name.matrix.time")" \
    "$(rss "$work/$name.matrix.time")" "$(rss "$work/$name.run.time")" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
n, ik, matrix, matrix_wall, matrix_rss, run_rss = sys.argv[2:]
t = s["timing"]
print(f"{n:<6} {ik:<6} {matrix:<7} {s['matrix']['pairs_held']:>8} {t.get('candidates_s', 0):>9.1f} {float(matrix_wall):>8.1f} "
      f"{t.get('on_demand_s', 0):>8.1f} {t['sequence_s']:>10.1f} {float(matrix_wall) + t['total_s'] - t['matrix_s']:>9.1f} "
      f"{matrix_rss:>10} {run_rss:>10} {s['methods']['min_time']['total_time']:>11.4f}")
PY
done
