#!/usr/bin/env bash
# Runs `robotour tsp` on every instance of the bundled TSPLIB set (tests/data/tsplib) for a few seeds and compares the
# tour lengths with OPTIMA.tsv (an end-to-end check of the CLI path; bench_tsp measures the
# solver itself). Usage: bench/run_tsplib.sh ROBOTOUR_BINARY [SEEDS=3] [THREADS=2]
set -euo pipefail
bin=${1:?usage: run_tsplib.sh ROBOTOUR_BINARY [SEEDS] [THREADS]}
seeds=${2:-3}
threads=${3:-2}
dir=$(cd "$(dirname "$0")/../tests/data/tsplib" && pwd)
printf '%-10s %6s %10s %10s %8s  %s\n' instance seed length optimum seconds stop
tail -n +2 "$dir/OPTIMA.tsv" | while read -r name type dim optimum; do
  ext=tsp; [ "$type" = ATSP ] && ext=atsp
  for seed in $(seq 1 "$seeds"); do
    json=$("$bin" tsp "$dir/$name.$ext" --seed "$seed" --threads "$threads" --json)
    length=$(printf '%s' "$json" | sed -E 's/.*"length":([0-9.eE+-]+).*/\1/')
    seconds=$(printf '%s' "$json" | sed -E 's/.*"seconds":([0-9.eE+-]+).*/\1/')
    stop=$(printf '%s' "$json" | sed -E 's/.*"stop_reason":"([a-z_]+)".*/\1/')
    mark=""
    awk -v a="$length" -v b="$optimum" 'BEGIN { exit !(a > b) }' && mark="  (above optimum)"
    printf '%-10s %6s %10s %10s %8.3f  %s%s\n' "$name" "$seed" "$length" "$optimum" "$seconds" "$stop" "$mark"
  done
done
