#!/usr/bin/env bash
# `robotour tsp` past 10,000 cities: the gap against time and the peak RSS of one run.
#   bench/run_tsp_at_scale.sh grid      a 100 x 100 lattice (scripts/generate_tsp.py --grid), whose
#                                       optimum is known exactly (1,000,000; the proof is in the
#                                       generator): gaps are against the OPTIMUM, and the run stops
#                                       when it reaches it (--target). Its nodes are numbered in a
#                                       random order (SHUFFLE seed, default 1): numbered row by row
#                                       (SHUFFLE=none) the start heuristic alone is optimal.
#   bench/run_tsp_at_scale.sh random    rand10000s1 (uniform random, no known optimum): gaps are
#                                       against REF (default 71,686,352, the best of a 40-min run,
#                                       bench/RESULTS.md "tsp at scale")
# Environment: THREADS (2), TIME_LIMIT (900 s), SEED (1), ROWS and COLS (100, 100), SHUFFLE, REF,
# WORK (/tmp/robotour-tsp-scale), BIN (build/robotour; a copy keeps a long run independent of
# rebuilds). Only the time limit (or the target) stops the GA: generation and stall limits are
# set out of reach. The run's `--progress` lines go to WORK/NAME.progress, /usr/bin/time -v to
# WORK/NAME.time; the table reads the best length at the last epoch boundary before each time.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${BIN:-$root/build/robotour}"
threads="${THREADS:-2}"
limit="${TIME_LIMIT:-900}"
seed="${SEED:-1}"
work="${WORK:-/tmp/robotour-tsp-scale}"
kind="${1:-grid}"
mkdir -p "$work"
target=()
case "$kind" in
  grid)
    rows="${ROWS:-100}" cols="${COLS:-100}" shuffle="${SHUFFLE:-1}"
    name="grid${rows}x${cols}"
    order=()
    [ "$shuffle" = "none" ] || { name="${name}s$shuffle"; order=(--shuffle "$shuffle"); }
    /usr/bin/python3 "$root/scripts/generate_tsp.py" --grid "$rows" "$cols" "${order[@]}" --tour-out "$work/$name.opt.tour" "$work/$name.tsp"
    ref="$(sed -n 's/.*optimum \([0-9]*\).*/\1/p' "$work/$name.tsp")"
    target=(--target "$ref")
    what="optimum" ;;
  random)
    name="rand10000s1"
    /usr/bin/python3 "$root/scripts/generate_tsp.py" 10000 1 "$work/$name.tsp"
    ref="${REF:-71686352}"
    what="reference" ;;
  *) echo "usage: $0 grid|random" >&2; exit 2 ;;
esac
echo "$name: $what $ref, $threads threads, time limit $limit s, seed $seed"
/usr/bin/time -v "$bin" tsp "$work/$name.tsp" --threads "$threads" --time-limit "$limit" --seed "$seed" \
  --generations 100000000 --stall-generations 100000000 --progress --json --tour-out "$work/$name.tour" "${target[@]}" \
  >"$work/$name.json" 2>"$work/$name.stderr" || { echo "robotour tsp failed (exit $?): see $work/$name.stderr" >&2; exit 1; }
grep '^tsp: generation' "$work/$name.stderr" >"$work/$name.progress" || true
sed '/^tsp: generation/d' "$work/$name.stderr" >"$work/$name.time"
/usr/bin/python3 - "$work/$name.json" "$work/$name.progress" "$work/$name.time" "$ref" "$what" <<'PY'
import json, re, sys
result, progress, timefile, ref, what = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4]), sys.argv[5]
r = json.load(open(result))
epochs = []  # (seconds, generation, best)
for line in open(progress):
    m = re.match(r"tsp: generation (\d+)\s+([\d.]+) s\s+best (\S+)", line)
    if m:
        epochs.append((float(m.group(2)), int(m.group(1)), float(m.group(3))))
rss = next((int(l.split(":")[1]) for l in open(timefile) if "Maximum resident" in l), 0)
gap = lambda best: 100.0 * (best - ref) / ref
print(f"final {r['length']:.0f} after {r['seconds']:.1f} s, {r['generations']} generations, stop {r['stop_reason']}; "
      f"gap to {what} {gap(r['length']):.3f} %; peak RSS {rss / 1024:.0f} MiB")
print(f"| time | generations | at | best | gap to {what} |\n|---|---|---|---|---|")
for t in (10, 30, 60, 120, 300, 600, 900, 1200, 1800, 2400):
    before = [e for e in epochs if e[0] <= t]
    if before and t < r["seconds"]:
        s, g, b = before[-1]
        print(f"| {t} s | {g:,} | {s:.0f} s | {b:,.0f} | {gap(b):.3f} % |")
print(f"| end | {r['generations']:,} | {r['seconds']:.0f} s | {r['length']:,.0f} | {gap(r['length']):.3f} % |")
for limit in (1.0, 0.1, 0.01):
    first = next((e for e in epochs if gap(e[2]) <= limit), None)
    print(f"first within {limit} %: " + (f"{first[0]:.0f} s (generation {first[1]})" if first else "not reached"))
PY
