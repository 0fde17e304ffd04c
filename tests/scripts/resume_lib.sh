# Shared by the kill-and-resume scripts (script_resume.sh, script_resume_sparse.sh,
# script_mpi.sh): the job they write, the wait for durable batches before a kill, and the check
# that a resumed run equals the uninterrupted one. Sourced, not run; ctest's script glob
# (script_*.sh) does not list it.
# The sourcing script calls `resume_setup "$@"` first: it sets bin (the robotour binary), src (the
# source folder), py and tmp (a temporary folder removed on exit).

resume_setup() {  # resume_setup ROBOTOUR SOURCE_DIR
  bin="$1"; src="$2"
  py=/usr/bin/python3
  tmp="$(mktemp -d)"
  trap 'rm -rf "$tmp"' EXIT
}

# write_task_job FILE NAME N [YAML_LINE ...]: a job on the first N points of jobs/points/task50.csv
# (elbow3 behind the plane x = 1) followed by the given top-level YAML lines.
write_task_job() {
  "$py" - "$src/jobs/points/task50.csv" "$@" <<'PY'
import sys
points_csv, out, name, n, *lines = sys.argv[1:]
rows = open(points_csv).read().split("\n")
pts = [r for r in rows[1:] if r.strip()][:int(n)]
assert len(pts) == int(n), f"{points_csv} has fewer than {n} points"
open(out, "w").write(
  f"name: {name}\nrobot: {{model: elbow3}}\ntask:\n  points: [" + ", ".join("[" + p + "]" for p in pts) + "]\n"
  "obstacles:\n  - plane: {point: [1.0, 0, 0], normal: [1, 0, 0], clearance: 0}\n"
  + "".join(line + "\n" for line in lines))
PY
}

# wait_for_segments CACHE N PID [POLL_SECONDS]: waits until N segment files (durable batches) of
# CACHE exist or PID has exited, and prints how many there are. Waiting for files on disk rather
# than for a fixed time keeps the kill part-way whatever the build's speed (sanitizer builds).
# The 10-min bound only ends a wait on a run that hangs.
wait_for_segments() {
  local cache="$1" want="$2" pid="$3" poll="${4:-0.02}" n=0 deadline=$((SECONDS + 600))
  local dir base
  dir="$(dirname "$cache")"; base="$(basename "$cache")"
  while [ $SECONDS -lt $deadline ]; do
    n=$(ls "$dir" | grep -cF "$base.seg-" || true)
    [ "$n" -ge "$want" ] && break
    kill -0 "$pid" 2>/dev/null || break
    sleep "$poll"
  done
  echo "$n"
}

# kill_matrix_part_way CACHE LOG ARGS...: runs `robotour matrix ARGS --cache CACHE` and kills it
# with SIGKILL once two batches are durable; fails if it finished or failed before that.
kill_matrix_part_way() {
  local cache="$1" log="$2" pid n
  shift 2
  "$bin" matrix "$@" --cache "$cache" > "$log" 2>&1 &
  pid=$!
  n=$(wait_for_segments "$cache" 2 "$pid")
  kill -9 "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
  [ "$n" -ge 2 ] || { echo "matrix never wrote two batches before the kill:"; cat "$log"; exit 1; }
}

# check_resumed REF RESUMED AGAIN [LAYOUT]: the three runs' summary.json agree (timing, pair
# counts and thread count aside); the resumed run took some but not all pairs from the cache and
# solved only the rest; the third run solved nothing. LAYOUT, if given, is the expected matrix layout.
check_resumed() {
  "$py" - "$@" <<'PY'
import json, sys
ref_dir, res_dir, again_dir, *layout = sys.argv[1:]
load = lambda d: json.load(open(f"{d}/summary.json"))
ref, res, again = load(ref_dir), load(res_dir), load(again_dir)
if layout:
    assert ref["matrix"]["layout"] == layout[0], ref["matrix"]
strip = lambda s: {k: v for k, v in s.items() if k not in ("timing", "pairs", "threads")}
assert strip(ref) == strip(res), f"{res_dir}: the resumed run differs from the uninterrupted one"
p = res["pairs"]
assert 0 < p["from_cache"] < p["total"], f"kill -9 did not land part-way: {p}"
assert p["solved"] + p["from_cache"] == p["total"], f"the resumed run re-solved cached pairs: {p}"
assert again["pairs"]["solved"] == 0 and again["pairs"]["from_cache"] == p["total"], again["pairs"]
assert strip(again) == strip(ref), f"{again_dir}: the third run differs from the uninterrupted one"
print(f"resume ok: {p['from_cache']} of {p['total']} pairs survived the kill, {p['solved']} solved on resume")
PY
}
