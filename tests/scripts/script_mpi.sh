#!/usr/bin/env bash
# Cluster runs under Open MPI's mpirun (docs/mpi.md), end to end through the CLI:
#  1. `run` on 1 (no mpirun), 2 and 3 ranks: identical summary.json (timing aside) and an
#     identical results.h5 matrix; the GA runs (20 clusters, 5 islands spread over the ranks);
#  2. kill -9 of a worker rank mid-matrix: mpirun exits non-zero with a message naming the dead
#     rank, the batches rank 0 received are cached, and a rerun without MPI gives the reference;
#  3. SIGTERM to scripts/robotour.sbatch, i.e. SIGUSR1 to mpirun (which it forwards to every rank),
#     stops with exit 4 and a rerun of the same command resumes to the reference;
#  4. `tsp` on 2 ranks matches its 1-rank result;
#  5. a robot cell (four holes of the example cell) on 2 ranks matches its 1-rank result.
# Invoked by ctest as: bash script_mpi.sh <robotour-binary> <source-dir>
set -euo pipefail
. "$(dirname "$0")/resume_lib.sh"
resume_setup "$@"
# CI runs as root; --oversubscribe: more ranks than the machine's cores; no binding, so that
# oversubscribed ranks are not pinned to one core.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mpi=(mpirun --oversubscribe --bind-to none)
# In an ASan build (scripts/sanitize.sh), allocations are unwound with the slow unwinder here: Open MPI
# is built without frame pointers, so the fast one stops inside it and LeakSanitizer could not match
# its at-exit allocations to the MPI_Init_thread / MPI_Finalize entries of tests/sanitizers/lsan.supp.
if [ -n "${ASAN_OPTIONS:-}" ]; then export ASAN_OPTIONS="$ASAN_OPTIONS:fast_unwind_on_malloc=0"; fi
# No report rendering (matplotlib takes longer than the runs): this test reads summary.json and results.h5.
export ROBOTOUR_SCRIPTS_DIR="$tmp/no-report-scripts"
job="$tmp/job.yaml"
# 20 points (380 directed pairs, 190 mirrored subproblems): enough clusters for the GA (Held-Karp
# takes <= 12), few enough for about a second of matrix per run on one thread a rank.
write_task_job "$job" mpi 20 "sequence: {generations: 150, stall_generations: 60, migration_interval: 10, islands: 5}"
common=(--threads 1 --progress never --log-level error)

"$bin" run "$job" --out "$tmp/r1" --cache "$tmp/c1.h5" "${common[@]}" > "$tmp/r1.log"
"${mpi[@]}" -n 2 "$bin" run "$job" --out "$tmp/r2" --cache "$tmp/c2.h5" "${common[@]}" > "$tmp/r2.log"
"${mpi[@]}" -n 3 "$bin" run "$job" --out "$tmp/r3" --cache "$tmp/c3.h5" "${common[@]}" > "$tmp/r3.log"

# Same summaries (timing aside) and the same matrix, field by field (solve_seconds is wall time).
compare() {
  "$py" - "$@" <<'PY'
import re, sys, h5py, numpy as np
ref, *others = sys.argv[1:]
def summary(d):  # the file's bytes with the timing block blanked
    text = open(f"{d}/summary.json").read()
    blanked, n = re.subn(r'"timing": \{[^}]*\}', '"timing": {}', text)
    assert n == 1, f"{d}/summary.json: no timing block"
    return re.sub(r'"seconds": [^,\n}]*', '"seconds": 0', blanked)  # the refinement's wall time
def matrix(d):
    with h5py.File(f"{d}/results.h5", "r") as f:
        g = f["matrix"]
        return {k: g[k][()] for k in g if k != "solve_seconds"}
s0, m0 = summary(ref), matrix(ref)
for d in others:
    assert summary(d) == s0, f"{d}/summary.json differs from {ref}"
    m = matrix(d)
    assert m.keys() == m0.keys(), (m.keys(), m0.keys())
    for k in m0:
        a, b = m0[k], m[k]
        same = np.array_equal(a, b, equal_nan=True) if a.dtype.kind == "f" else np.array_equal(a, b)
        assert same, f"{d}/results.h5 matrix/{k} differs from {ref}"
print("identical:", ref, "and", " ".join(others))
PY
}
compare "$tmp/r1" "$tmp/r2" "$tmp/r3"
"$py" - "$tmp/r1/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
assert s["stop_reason"] in ("stall", "generations"), f"the GA did not run ({s['stop_reason']}): the island spread is untested"
PY

# Tour refinement: its re-sequencing GA spreads over the ranks like the sequencing one, the
# re-timing stays on rank 0; the refined tours are the same on 1 and 2 ranks.
refined="$tmp/refined.yaml"
write_task_job "$refined" mpi 20 "sequence: {generations: 150, stall_generations: 60, migration_interval: 10, islands: 5}" \
  "transfer: {refine_grid: 200}"
"$bin" run "$refined" --out "$tmp/f1" --cache "$tmp/c1.h5" "${common[@]}" > "$tmp/f1.log"
"${mpi[@]}" -n 2 "$bin" run "$refined" --out "$tmp/f2" --cache "$tmp/c2.h5" "${common[@]}" > "$tmp/f2.log"
compare "$tmp/f1" "$tmp/f2"
"$py" - "$tmp/f1/summary.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))["refinement"]
assert r["resequenced"] and r["rounds"] >= 1 and r["refined_tour_time"] <= r["matrix_tour_time"], r
PY

# kill -9 of rank 1 once rank 0 has written two batches.
"${mpi[@]}" -n 3 "$bin" matrix "$job" --cache "$tmp/k.h5" "${common[@]}" > "$tmp/k.log" 2>&1 &
launcher=$!
n=$(wait_for_segments "$tmp/k.h5" 2 "$launcher" 0.01)
victim=""
for p in $(pgrep -P "$launcher" || true); do
  tr '\0' '\n' < "/proc/$p/environ" 2>/dev/null | grep -qx 'OMPI_COMM_WORLD_RANK=1' && victim=$p
done
[ -n "$victim" ] && [ "$n" -ge 2 ] || { echo "no worker to kill mid-matrix (segments: $n)"; cat "$tmp/k.log"; exit 1; }
kill -9 "$victim"
set +e; wait "$launcher"; rc=$?; set -e
[ "$rc" -ne 0 ] || { echo "mpirun exited 0 after a rank was killed"; cat "$tmp/k.log"; exit 1; }
grep -qi "rank 1" "$tmp/k.log" && grep -qi "signal 9\|killed" "$tmp/k.log" ||
  { echo "no clear message about the killed rank:"; cat "$tmp/k.log"; exit 1; }
"$bin" inspect "$tmp/k.h5" > /dev/null || { echo "cache unreadable after a rank was killed"; exit 1; }
"$bin" run "$job" --out "$tmp/k" --cache "$tmp/k.h5" "${common[@]}" > "$tmp/k2.log"
"$py" - "$tmp/k/summary.json" <<'PY'
import json, sys
p = json.load(open(sys.argv[1]))["pairs"]
assert 0 < p["from_cache"] < p["total"], f"the kill did not land mid-matrix, or nothing was kept: {p}"
print(f"kill -9 of rank 1: mpirun failed, {p['from_cache']} pairs survived in the cache, {p['solved']} solved on the rerun")
PY
strip_pairs() { "$py" -c "
import json, sys
for f in sys.argv[1:]:
    s = json.load(open(f)); [s.pop(k) for k in ('timing', 'pairs')]
    json.dump(s, open(f + '.cmp', 'w'), sort_keys=True)" "$@"; }
strip_pairs "$tmp/r1/summary.json" "$tmp/k/summary.json"
cmp -s "$tmp/r1/summary.json.cmp" "$tmp/k/summary.json.cmp" || { echo "the rerun after the kill differs from the reference"; exit 1; }

# SIGTERM to scripts/robotour.sbatch (outside Slurm: 2 ranks here), which turns it into SIGUSR1
# for mpirun (mpirun forwards SIGUSR1 to every rank, whereas it kills them on SIGTERM): exit 4,
# resumable; the same command then completes to the reference.
sbatch_run=(env ROBOTOUR="$bin" ROBOTOUR_RANKS=2 bash "$src/scripts/robotour.sbatch" "$job" --out "$tmp/u" --cache "$tmp/u.h5"
            --log-level error)
"${sbatch_run[@]}" > "$tmp/u.log" 2>&1 &
launcher=$!
wait_for_segments "$tmp/u.h5" 1 "$launcher" 0.01 > /dev/null
kill -TERM "$launcher"
set +e; wait "$launcher"; rc=$?; set -e
[ "$rc" -eq 4 ] || { echo "SIGTERM to the sbatch script gave exit code $rc"; cat "$tmp/u.log"; exit 1; }
grep -q "Rerun the same command to resume" "$tmp/u.log" || { cat "$tmp/u.log"; exit 1; }
[ ! -e "$tmp/u" ] || { echo "an interrupted run left an output directory"; exit 1; }
"${sbatch_run[@]}" > "$tmp/u2.log" 2>&1
strip_pairs "$tmp/u/summary.json"
cmp -s "$tmp/r1/summary.json.cmp" "$tmp/u/summary.json.cmp" || { echo "the resumed MPI run differs from the reference"; exit 1; }
echo "SIGTERM to the sbatch script (SIGUSR1 to mpirun): exit 4, resumed to the reference"

# tsp: 2 ranks = 1 rank (random 60-city Euclidean instance, 4 islands over 2 ranks).
"$py" - "$tmp/r60.tsp" <<'PY'
import random, sys
rng = random.Random(12)
with open(sys.argv[1], "w") as f:
    f.write("NAME: r60\nTYPE: TSP\nDIMENSION: 60\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n")
    for i in range(60):
        f.write(f"{i + 1} {rng.randint(0, 1000)} {rng.randint(0, 1000)}\n")
    f.write("EOF\n")
PY
"$bin" tsp "$tmp/r60.tsp" --seed 5 --threads 1 --json > "$tmp/t1.json"
"${mpi[@]}" -n 2 "$bin" tsp "$tmp/r60.tsp" --seed 5 --threads 1 --json > "$tmp/t2.json"
"$py" - "$tmp/t1.json" "$tmp/t2.json" <<'PY'
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:])
for k in ("seconds", "bound_seconds"):  # wall times
    a.pop(k); b.pop(k)
assert a == b, f"tsp on 2 ranks differs from 1 rank:\n{a}\n{b}"
assert a["stop_reason"] in ("stall", "generations"), a["stop_reason"]
print(f"tsp: 2 ranks = 1 rank (length {a['length']}, {a['generations']} generations)")
PY

# A robot cell (the example cell's first four holes, one drill rotation): the cell travels to
# every rank whole (the panel mesh, the clamp, the link shapes, the allowed pairs, the detour
# settings), so 2 ranks give the results of 1.
cell="$tmp/cell"
mkdir -p "$cell"
head -n 6 "$src/jobs/cell_ur5/holes.csv" > "$cell/holes.csv"  # a comment, the header, 4 holes
sed -e "s|model: ../robots/ur5.urdf|model: $src/jobs/robots/ur5.urdf|" \
    -e "s|file: panel.stl|file: $src/jobs/cell_ur5/panel.stl|" \
    -e "s|tool_rotation: {angles_deg: \[0, 180\]}|tool_rotation: {angles_deg: [0]}|" \
    -e "s|candidates: 6|candidates: 2|" "$src/jobs/cell_ur5/cell_ur5.yaml" > "$cell/cell.yaml"
grep -q "angles_deg: \[0\]}" "$cell/cell.yaml" && grep -q "candidates: 2" "$cell/cell.yaml" ||
  { echo "the example cell's job changed: update the substitutions above"; exit 1; }
"$bin" run "$cell/cell.yaml" --out "$tmp/cell1" --cache "$tmp/cell1.h5" "${common[@]}" > "$tmp/cell1.log"
"${mpi[@]}" -n 2 "$bin" run "$cell/cell.yaml" --out "$tmp/cell2" --cache "$tmp/cell2.h5" "${common[@]}" > "$tmp/cell2.log"
compare "$tmp/cell1" "$tmp/cell2"
"$py" - "$tmp/cell1/summary.json" <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))["collision"]
assert c["pairs_checked"] > 0 and c["solid_obstacles"] == 2, c
print(f"robot cell on 2 ranks = 1 rank ({c['pairs_checked']} pairs checked per path)")
PY

echo "mpi ok"
