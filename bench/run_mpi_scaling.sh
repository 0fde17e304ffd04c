#!/usr/bin/env bash
# Cluster benchmark (docs/mpi.md): the same job as 1 rank × 2 threads (no mpirun) and as 2 ranks ×
# 1 thread (mpirun), alternated `reps` times in one invocation, no cache, no report rendering.
# Prints wall and phase times, the MPI overhead (2 ranks × 1 thread against 1 rank × 2 threads,
# same cores), the messages and bytes per subproblem rank 0 counted, and whether the results match.
#   bench/run_mpi_scaling.sh [ROBOTOUR_BINARY] [JOB] [REPS]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${1:-$root/build/robotour}"
job="${2:-$root/jobs/task100.yaml}"
reps="${3:-2}"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export ROBOTOUR_SCRIPTS_DIR="$tmp/no-report"
for r in $(seq 1 "$reps"); do
  /usr/bin/time -f "%e" -o "$tmp/wall.local.$r" "$bin" run "$job" --threads 2 --cache none --out "$tmp/local.$r" \
    --progress never --log-level info > "$tmp/local.$r.log" 2>&1
  /usr/bin/time -f "%e" -o "$tmp/wall.mpi.$r" mpirun --oversubscribe --bind-to none -n 2 "$bin" run "$job" --threads 1 \
    --cache none --out "$tmp/mpi.$r" --progress never --log-level info > "$tmp/mpi.$r.log" 2>&1
done
/usr/bin/python3 - "$tmp" "$job" "$reps" <<'PY'
import json, re, statistics, sys
d, job, reps = sys.argv[1], sys.argv[2], int(sys.argv[3])
def run(kind, r):
    s = json.load(open(f"{d}/{kind}.{r}/summary.json"))
    return s, float(open(f"{d}/wall.{kind}.{r}").read())
print(f"job: {job}, {reps} alternated repetitions\n")
print("| layout | rep | matrix s | sequence s | total s (summary) | process wall s |")
print("|---|---|---|---|---|---|")
ratios, walls = [], {"local": [], "mpi": []}
for r in range(1, reps + 1):
    for kind, label in (("local", "1 rank × 2 threads"), ("mpi", "2 ranks × 1 thread")):
        s, wall = run(kind, r)
        t = s["timing"]
        walls[kind].append(wall)
        print(f"| {label} | {r} | {t['matrix_s']:.2f} | {t['sequence_s']:.2f} | {t['total_s']:.2f} | {wall:.2f} |")
    ratios.append(walls["mpi"][-1] / walls["local"][-1])
print(f"\nMPI overhead (wall, 2 ranks × 1 thread vs 1 rank × 2 threads, per repetition): "
      + ", ".join(f"{100 * (x - 1):+.1f} %" for x in ratios) + f"; median {100 * (statistics.median(ratios) - 1):+.1f} %")
m = re.search(r"over 2 ranks: (\d+) subproblems, (\d+) solved by other ranks; (\d+) messages, (\d+) bytes",
              open(f"{d}/mpi.1.log").read())
pairs, remote, msgs, nbytes = map(int, m.groups())
print(f"messages: {msgs} for {remote} of {pairs} subproblems solved on rank 1 ({msgs / remote:.4f} per subproblem sent "
      f"out), {nbytes} bytes ({nbytes / remote:.1f} per subproblem sent out, both directions)")
a, b = (json.load(open(f"{d}/{k}.1/summary.json")) for k in ("local", "mpi"))
for s in (a, b):
    s.pop("timing"); s.pop("threads")
print(f"identical summary.json (timing and thread count aside): {a == b}")
PY
