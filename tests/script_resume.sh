#!/usr/bin/env bash
# Crash-safety and resume of the transfer matrix (docs/cache.md), end to end through the CLI:
#  1. an uninterrupted reference run;
#  2. `robotour matrix` killed with SIGKILL part-way, at an instant when some batches are on disk;
#  3. the cache still opens, and a rerun solves only the missing pairs and ends with exactly the
#     reference result; a third run solves nothing;
#  4. SIGINT stops a run with exit code 4 and the message says how to resume.
# Invoked by ctest as: bash script_resume.sh <robotour-binary> <source-dir>
set -euo pipefail
bin="$1"; src="$2"
py=/usr/bin/python3
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
job="$tmp/job.yaml"
# 20 points (380 directed pairs, 190 mirrored subproblems = 3 durable batches of <= 64) on one thread.
"$py" - "$src/jobs/points/task50.csv" "$job" <<'PY'
import sys
rows = open(sys.argv[1]).read().split("\n")
pts = [r for r in rows[1:] if r.strip()][:20]
open(sys.argv[2], "w").write(
  "name: resume\nrobot: {model: elbow3}\ntask:\n  points: [" + ", ".join("[" + p + "]" for p in pts) + "]\n"
  "obstacles:\n  - plane: {point: [1.0, 0, 0], normal: [1, 0, 0], clearance: 0}\n"
  "sequence: {generations: 200, stall_generations: 60}\n")
PY
common=(--threads 1 --progress never --log-level warn)

"$bin" run "$job" --out "$tmp/ref" --cache "$tmp/ref.h5" "${common[@]}" > "$tmp/ref.log"

# Kill -9 once at least two batches are durable (segment files appear next to the cache).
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
"$bin" inspect "$tmp/c.h5" > "$tmp/inspect.log" || { echo "cache unreadable after kill -9"; cat "$tmp/inspect.log"; exit 1; }

"$bin" run "$job" --out "$tmp/resumed" --cache "$tmp/c.h5" "${common[@]}" > "$tmp/resumed.log"
"$bin" run "$job" --out "$tmp/again" --cache "$tmp/c.h5" "${common[@]}" > "$tmp/again.log"

"$py" - "$tmp" <<'PY'
import json, sys
d = sys.argv[1]
load = lambda n: json.load(open(f"{d}/{n}/summary.json"))
ref, res, again = load("ref"), load("resumed"), load("again")
strip = lambda s: {k: v for k, v in s.items() if k not in ("timing", "pairs", "threads")}
assert strip(ref) == strip(res), "resumed run differs from the uninterrupted one"
p = res["pairs"]
assert 0 < p["from_cache"] < p["total"], f"kill -9 did not land part-way: {p}"
assert p["solved"] + p["from_cache"] == p["total"], f"resumed run re-solved cached pairs: {p}"
assert again["pairs"]["solved"] == 0 and again["pairs"]["from_cache"] == p["total"], again["pairs"]
assert strip(again) == strip(ref)
print(f"resume ok: {p['from_cache']} pairs survived the kill, {p['solved']} solved on resume")
PY

# SIGINT: exit code 4 and a resumable message.
"$bin" matrix "$job" --cache "$tmp/i.h5" "${common[@]}" > "$tmp/int.log" 2>&1 &
pid=$!
for _ in $(seq 1 6000); do
  [ "$(ls "$tmp" | grep -c '^i\.h5\.seg-' || true)" -ge 1 ] && break
  sleep 0.02
done
kill -INT "$pid"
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
