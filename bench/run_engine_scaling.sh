#!/usr/bin/env bash
# Engine benchmark: the 100-point elbow3 task end to end with --threads 1 and
# --threads 2 back to back in one invocation, no cache. Prints phase times (summary.json), pairs
# per second, the 2-thread speed-up and peak memory (GNU time's maximum RSS), as a markdown table.
#   bench/run_engine_scaling.sh [ROBOTOUR_BINARY] [JOB]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${1:-$root/build/robotour}"
job="${2:-$root/jobs/task100.yaml}"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
for t in 1 2; do
  /usr/bin/time -f "%e %M" -o "$tmp/time$t" "$bin" run "$job" --threads "$t" --cache none --out "$tmp/out$t" \
    --progress never --log-level warn > /dev/null
done
/usr/bin/python3 - "$tmp" "$job" <<'PY'
import json, sys
d, job = sys.argv[1], sys.argv[2]
rows = []
for t in (1, 2):
    s = json.load(open(f"{d}/out{t}/summary.json"))
    wall, rss_kb = open(f"{d}/time{t}").read().split()
    rows.append((t, s, float(wall), int(rss_kb) / 1024))
print(f"job: {job}, {rows[0][1]['points']} points, {rows[0][1]['pairs']['total']} directed pairs\n")
print("| threads | ik s | matrix s | sequence s | total s (summary) | process wall s | pairs/s | peak RSS MiB |")
print("|---|---|---|---|---|---|---|---|")
for t, s, wall, rss in rows:
    tm = s["timing"]
    print(f"| {t} | {tm['ik_s']:.3f} | {tm['matrix_s']:.3f} | {tm['sequence_s']:.3f} | {tm['total_s']:.3f} | "
          f"{wall:.2f} | {s['pairs']['total'] / tm['matrix_s']:.0f} | {rss:.0f} |")
m1, m2 = rows[0][1]["timing"]["matrix_s"], rows[1][1]["timing"]["matrix_s"]
w1, w2 = rows[0][2], rows[1][2]
print(f"\nspeed-up 1 → 2 threads: matrix {m1 / m2:.2f}×, whole run {w1 / w2:.2f}×")
same = rows[0][1]["methods"] == rows[1][1]["methods"]
print(f"identical tours and times for 1 and 2 threads: {same}")
PY
