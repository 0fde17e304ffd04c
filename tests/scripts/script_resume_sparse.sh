#!/usr/bin/env bash
# Resume of a sparse job (sequence.matrix: sparse) after kill -9, end to end through the CLI:
# the candidate transfers are chosen again identically, the cached ones are reused, only the
# rest are solved, and the result equals an uninterrupted run's; a third run solves nothing
# (the on-demand transfers were cached too).
# Invoked by ctest as: bash script_resume_sparse.sh <robotour-binary> <source-dir>
set -euo pipefail
. "$(dirname "$0")/resume_lib.sh"
resume_setup "$@"
job="$tmp/job.yaml"
# 50 points, K = 6: about 400 candidate pairs, ~200 mirrored subproblems = 4 durable batches,
# so a kill after the second lands part-way.
write_task_job "$job" resume_sparse 50 "transfer: {grid: 30, starts: 2}" \
  "sequence: {matrix: sparse, candidates: 6, generations: 200, stall_generations: 40, islands: 2, population: 16}" \
  "output: {trajectory_rate: 50}"
common=(--threads 1 --progress never --log-level warn)

"$bin" run "$job" --out "$tmp/ref" --cache "$tmp/ref.h5" "${common[@]}" > "$tmp/ref.log"
kill_matrix_part_way "$tmp/c.h5" "$tmp/m.log" "$job" "${common[@]}"
"$bin" run "$job" --out "$tmp/resumed" --cache "$tmp/c.h5" "${common[@]}" > "$tmp/resumed.log"
"$bin" run "$job" --out "$tmp/again" --cache "$tmp/c.h5" "${common[@]}" > "$tmp/again.log"
check_resumed "$tmp/ref" "$tmp/resumed" "$tmp/again" sparse
