#!/usr/bin/python3
"""Compares two builds' certified transfer times pair by pair (bench_cell's TIMES.tsv files).

    bench/compare_pair_times.py BEFORE.tsv AFTER.tsv

Each line of a file is `from<TAB>to<TAB>time` (inf: infeasible). Prints, over the pairs feasible in
both, the median and geometric mean of after/before, the worst and best pair, and the pairs whose
feasibility changed.
"""
import math
import statistics
import sys


def read(path):
    times = {}
    with open(path) as f:
        for number, line in enumerate(f, 1):
            fields = line.split()
            if len(fields) != 3:
                sys.exit(f"{path}:{number}: expected 'from to time', got {line.rstrip()!r}")
            times[(fields[0], fields[1])] = float(fields[2])
    return times


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    before, after = read(sys.argv[1]), read(sys.argv[2])
    common = [k for k in before if k in after]
    both = [k for k in common if math.isfinite(before[k]) and math.isfinite(after[k])]
    ratios = sorted((after[k] / before[k], k) for k in both)
    if not ratios:
        sys.exit("no pair is feasible in both files")
    values = [r for r, _ in ratios]
    print(f"pairs in both files: {len(common)}, feasible in both: {len(both)}")
    print(f"after / before: median {statistics.median(values):.4f}, geometric mean "
          f"{math.exp(statistics.fmean(math.log(v) for v in values)):.4f}")
    print(f"best pair {ratios[0][1]} {values[0]:.4f}, worst pair {ratios[-1][1]} {values[-1]:.4f}")
    print(f"faster: {sum(v < 1 for v in values)}, slower: {sum(v > 1 for v in values)}, "
          f"the same: {sum(v == 1 for v in values)}")
    print(f"sum of the times: before {sum(before[k] for k in both):.6f} s, after {sum(after[k] for k in both):.6f} s")
    for k in common:
        if math.isfinite(before[k]) != math.isfinite(after[k]):
            print(f"feasibility changed: {k} before {before[k]} after {after[k]}")


if __name__ == "__main__":
    main()
