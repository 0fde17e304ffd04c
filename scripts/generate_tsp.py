#!/usr/bin/env python3
"""Writes a random uniform EUC_2D TSPLIB instance (DIMACS-challenge style: integer coordinates
uniform in [0, 10^6)^2) for the large-instance benchmarks, reproducibly from a seed, so that the
10,000-city file need not be committed.

Usage: scripts/generate_tsp.py N SEED OUT.tsp
"""
import random
import sys

SIDE = 1_000_000  # coordinate range; distances stay far below 2^53 and TSPLIB's rounding matters little


def main() -> int:
    if len(sys.argv) != 4:
        print(__doc__, file=sys.stderr)
        return 2
    try:
        n, seed = int(sys.argv[1]), int(sys.argv[2])
    except ValueError:
        print("generate_tsp.py: N and SEED must be integers", file=sys.stderr)
        return 2
    if n < 3:
        print("generate_tsp.py: N must be at least 3", file=sys.stderr)
        return 2
    rng = random.Random(seed)
    name = f"rand{n}s{seed}"
    lines = [f"NAME : {name}", f"COMMENT : uniform random, scripts/generate_tsp.py {n} {seed}", "TYPE : TSP",
             f"DIMENSION : {n}", "EDGE_WEIGHT_TYPE : EUC_2D", "NODE_COORD_SECTION"]
    lines += [f"{i + 1} {rng.randrange(SIDE)} {rng.randrange(SIDE)}" for i in range(n)]
    lines.append("EOF")
    with open(sys.argv[3], "w", encoding="ascii") as out:
        out.write("\n".join(lines) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
