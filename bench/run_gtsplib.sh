#!/usr/bin/env bash
# GTSPLIB yardstick of the clustered GA through `robotour tsp`: for every instance of
# tests/data/gtsplib/BEST_KNOWN.tsv, (1) the time to reach the best known length (--target) for
# SEEDS seeds, (2) the gap to the best known after fixed time limits (gap against time).
# Usage: bench/run_gtsplib.sh ROBOTOUR_BINARY [SEEDS=5] [THREADS=2]
set -euo pipefail
bin=${1:?usage: run_gtsplib.sh ROBOTOUR_BINARY [SEEDS] [THREADS]}
seeds=${2:-5}
threads=${3:-2}
dir=$(cd "$(dirname "$0")/../tests/data/gtsplib" && pwd)
field() { printf '%s' "$1" | sed -E "s/.*\"$2\":\"?([0-9A-Za-z_.eE+-]+)\"?.*/\1/"; }
echo "# time to the best known (stop at --target, limit 60 s)"
printf '%-10s %5s %10s %10s %9s %6s  %s\n' instance seed length best seconds gens stop
tail -n +2 "$dir/BEST_KNOWN.tsv" | while read -r name dim sets best; do
  for seed in $(seq 1 "$seeds"); do
    json=$("$bin" tsp "$dir/$name.gtsp" --seed "$seed" --threads "$threads" --time-limit 60 --target "$best" --json)
    printf '%-10s %5s %10s %10s %9.3f %6s  %s\n' "$name" "$seed" "$(field "$json" length)" "$best" \
      "$(field "$json" seconds)" "$(field "$json" generations)" "$(field "$json" stop_reason)"
  done
done
echo "# gap to the best known against the time limit (no target)"
printf '%-10s %5s %8s %10s %8s\n' instance seed limit length gap_pct
tail -n +2 "$dir/BEST_KNOWN.tsv" | while read -r name dim sets best; do
  for seed in $(seq 1 "$seeds"); do
    for limit in 0.1 0.25 0.5 1 2; do
      json=$("$bin" tsp "$dir/$name.gtsp" --seed "$seed" --threads "$threads" --time-limit "$limit" --json)
      length=$(field "$json" length)
      printf '%-10s %5s %8s %10s %8.3f\n' "$name" "$seed" "$limit" "$length" "$(awk -v a="$length" -v b="$best" 'BEGIN{print 100*(a-b)/b}')"
    done
  done
done
