#!/usr/bin/env bash
# Crash-safety and resume of the transfer matrix (docs/cache.md), end to end through the CLI:
#  1. an uninterrupted reference run;
#  2. `robotour matrix` killed with SIGKILL part-way, at an instant when some batches are on disk;
#  3. the cache still opens, and a rerun solves only the missing pairs and ends with exactly the
#     reference result; a third run solves nothing;
#  4. SIGINT stops a run with exit code 4 and the message says how to resume.
# Invoked by ctest as: bash script_resume.sh <robotour-binary> <source-dir>
set -euo pipefail
. "$(dirname "$0")/resume_lib.sh"
resume_setup "$@"
job="$tmp/job.yaml"
# 20 points (380 directed pairs, 190 mirrored subproblems = 3 durable batches of <= 64) on one thread.
write_task_job "$job" resume 20 "sequence: {generations: 200, stall_generations: 60}"
common=(--threads 1 --progress never --log-level warn)

"$bin" run "$job" --out "$tmp/ref" --cache "$tmp/ref.h5" "${common[@]}" > "$tmp/ref.log"
kill_matrix_part_way "$tmp/c.h5" "$tmp/m.log" "$job" "${common[@]}"
"$bin" inspect "$tmp/c.h5" > "$tmp/inspect.log" || { echo "cache unreadable after kill -9"; cat "$tmp/inspect.log"; exit 1; }
"$bin" run "$job" --out "$tmp/resumed" --cache "$tmp/c.h5" "${common[@]}" > "$tmp/resumed.log"
"$bin" run "$job" --out "$tmp/again" --cache "$tmp/c.h5" "${common[@]}" > "$tmp/again.log"
check_resumed "$tmp/ref" "$tmp/resumed" "$tmp/again"

# SIGINT: exit code 4 and a resumable message.
"$bin" matrix "$job" --cache "$tmp/i.h5" "${common[@]}" > "$tmp/int.log" 2>&1 &
pid=$!
wait_for_segments "$tmp/i.h5" 1 "$pid" > /dev/null
kill -INT "$pid" 2>/dev/null || true  # it may have finished already: exit 0 is accepted below
set +e; wait "$pid"; rc=$?; set -e
if [ "$rc" -ne 4 ] && [ "$rc" -ne 0 ]; then echo "SIGINT gave exit code $rc"; cat "$tmp/int.log"; exit 1; fi
if [ "$rc" -eq 4 ]; then grep -q "Rerun the same command to resume" "$tmp/int.log" || { cat "$tmp/int.log"; exit 1; }; fi
echo "interrupt ok (exit $rc)"

# SIGINT during the GA (matrix fully cached, GA set to run for minutes): exit 4 within seconds,
# and no output directory appears.
sed 's/sequence: {generations: 200, stall_generations: 60}/sequence: {generations: 1000000, stall_generations: 1000000, time_limit: 300}/' \
  "$job" > "$tmp/long_ga.yaml"
grep -q 'generations: 1000000' "$tmp/long_ga.yaml"
"$bin" run "$tmp/long_ga.yaml" --out "$tmp/long_ga" --cache "$tmp/c.h5" "${common[@]}" > "$tmp/ga.log" 2>&1 &
pid=$!
sleep 3
start=$(date +%s)
kill -INT "$pid"
set +e; wait "$pid"; rc=$?; set -e
waited=$(( $(date +%s) - start ))
[ "$rc" -eq 4 ] || { echo "SIGINT during the GA gave exit code $rc"; cat "$tmp/ga.log"; exit 1; }
[ "$waited" -le 20 ] || { echo "SIGINT during the GA took ${waited} s to stop"; exit 1; }
[ ! -e "$tmp/long_ga" ] || { echo "an interrupted run left an output directory"; exit 1; }
ls -a "$tmp" | grep -q '\.long_ga\.partial' && { echo "an interrupted run left its staging directory"; exit 1; }
echo "interrupt during sequencing ok (exit 4 after ${waited} s)"
