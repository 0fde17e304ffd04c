#!/usr/bin/env bash
# Resume of a sparse job (sequence.matrix: sparse) after kill -9, end to end through the CLI:
# the candidate transfers are chosen again identically, the cached ones are reused, only the
# rest are solved, and the result equals an uninterrupted run's; a third run solves nothing
# (the on-demand transfers were cached too).
# Invoked by ctest as: bash script_resume_sparse.sh <robotour-binary> <source-dir>
set -euo pipefail
bin="$1"; src="$2"
py=/usr/bin/python3
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
job="$tmp/job.yaml"
# 50 points, K = 6: about 400 candidate pairs, ~200 mirrored subproblems = 4 durable batches,
# so a kill after the second lands part-way.
"$py" - "$src/jobs/points/task50.csv" "$job" <<'PY'
import sys
rows = open(sys.argv[1]).read().split("\n")
pts = [r for r in rows[1:] if r.strip()][:50]
open(sys.argv[2], "w").write(
  "name: resume_sparse\nrobot: {model: elbow3}\ntask:\n  points: [" + ", ".join("[" + p + "]" for p in pts) + "]\n"
  "obstacles:\n  - plane: {point: [1.0, 0, 0], normal: [1, 0, 0], clearance: 0}\n"
  "transfer: {grid: 30, starts: 2}\n"
  "sequence: {matrix: sparse, candidates: 6, generations: 200, stall_generations: 40, islands: 2, population: 16}\n"
  "output: {trajectory_rate: 50}\n")
PY
common=(--threads 1 --progress never --log-level warn)

"$bin" run "$job" --out "$tmp/ref" --cache "$tmp/ref.h5" "${common[@]}" > "$tmp/ref.log"

"$bin" matrix "$job" --cache "$tmp/c.h5" "${common[@]}" > "$tmp/m.log" 2>&1 &
pid=$!
n=0
for _ in $(seq 1 6000); do
  n=$(ls "$tmp" | grep -c '^c\.h5\.seg-' || true)
  [ "$n" -ge 2 ] && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.02
done
kill -9 "$pid" 2>/dev/null || true
[ "$n" -ge 2 ] || { echo "matrix never wrote two batches before the kill:"; cat "$tmp/m.log"; exit 1; }
wait "$pid" 2>/dev/null || true

"$bin" run "$job" --out "$tmp/resumed" --cache "$tmp/c.h5" "${common[@]}" > "$tmp/resumed.log"
"$bin" run "$job" --out "$tmp/again" --cache "$tmp/c.h5" "${common[@]}" > "$tmp/again.log"

"$py" - "$tmp" <<'PY'
import json, sys
d = sys.argv[1]
load = lambda n: json.load(open(f"{d}/{n}/summary.json"))
ref, res, again = load("ref"), load("resumed"), load("again")
assert ref["matrix"]["layout"] == "sparse", ref["matrix"]
strip = lambda s: {k: v for k, v in s.items() if k not in ("timing", "pairs", "threads")}
assert strip(ref) == strip(res), "resumed sparse run differs from the uninterrupted one"
p = res["pairs"]
assert 0 < p["from_cache"] < p["total"], f"kill -9 did not land part-way: {p}"
assert p["solved"] + p["from_cache"] == p["total"], f"resumed run re-solved cached pairs: {p}"
assert again["pairs"]["solved"] == 0 and again["pairs"]["from_cache"] == p["total"], again["pairs"]
assert strip(again) == strip(ref)
print(f"sparse resume ok: {p['from_cache']} of {p['total']} pairs survived the kill, {p['solved']} solved on resume")
PY
