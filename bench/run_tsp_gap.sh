#!/usr/bin/env bash
# The certified gap of `robotour tsp` at its default time limit on the large TSPLIB instances of
# bench/data/tsplib_large (copies of pcb1173, pcb3038, fnl4461 with their proven optima): the
# tour length, the Held–Karp lower bound the run reports, the reported gap (tour vs bound) and
# the parts of it: the tour's excess over the proven optimum and the bound's shortfall below it.
# Usage: bench/run_tsp_gap.sh ROBOTOUR_BINARY [THREADS=2] [EXTRA tsp OPTIONS...]
set -euo pipefail
bin=${1:?usage: run_tsp_gap.sh ROBOTOUR_BINARY [THREADS] [OPTIONS...]}
threads=${2:-2}
shift $(( $# >= 2 ? 2 : 1 ))
dir=$(cd "$(dirname "$0")/data/tsplib_large" && pwd)
printf '%-8s %9s %9s %12s %8s %8s %8s %7s %7s  %s\n' instance optimum length bound gap tour+ bound- bound_s seconds stop
tail -n +2 "$dir/OPTIMA.tsv" | while read -r name type dim optimum; do
  "$bin" tsp "$dir/$name.tsp" --threads "$threads" --json "$@" | /usr/bin/python3 -c '
import json, sys
j, name, opt = json.load(sys.stdin), sys.argv[1], float(sys.argv[2])
L, B, gap, bs, s, stop = j["length"], j["lower_bound"], j["gap"], j["bound_seconds"], j["seconds"], j["stop_reason"]
print(f"{name:<8} {opt:9.0f} {L:9.0f} {B:12.1f} {100 * gap:7.3f}% {100 * (L - opt) / opt:7.3f}% "
      f"{100 * (opt - B) / B:7.3f}% {bs:7.2f} {s:7.1f}  {stop}")' "$name" "$optimum"
done
