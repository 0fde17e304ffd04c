#!/usr/bin/env bash
# ctest case: the bundled 8-point job end to end through `robotour run`, then the
# rendered report checked against summary.json (files, figures, every table value), the paper's
# claim that min_time is never slower than either baseline, and `robotour report` re-rendering.
#   bash tests/scripts/script_report_paper8.sh <robotour-binary> <source-dir>
set -euo pipefail
bin="$1"; src="$2"
py=/usr/bin/python3
out="$(mktemp -d)"; trap 'rm -rf "$out"' EXIT
"$bin" run "$src/jobs/paper8.yaml" --out "$out/paper8" --cache none --progress never --log-level warn
"$py" "$src/scripts/check_report.py" "$out/paper8"
"$py" - "$out/paper8/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
m = s["methods"]
assert s["points"] == 8 and s["pairs"]["total"] == 56 and s["pairs"]["failed"] == 0, s["pairs"]
for base in ("min_distance", "min_angle"):
    assert m["min_time"]["total_time"] <= m[base]["total_time"] + 1e-12, base
print("paper8: min_time %.4f s, %.2f %% faster than min_distance, %.2f %% faster than min_angle" % (
    m["min_time"]["total_time"], 100 * s["improvement"]["vs_min_distance"], 100 * s["improvement"]["vs_min_angle"]))
PY
rm "$out/paper8/report.md" "$out/paper8/"*.png
"$bin" report "$out/paper8"
"$py" "$src/scripts/check_report.py" "$out/paper8"
echo "paper8 report: all checks passed"
