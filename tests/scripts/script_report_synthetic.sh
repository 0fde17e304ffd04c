#!/usr/bin/env bash
# ctest case: the report renderer against synthetic results (no engine needed).
#   bash tests/scripts/script_report_synthetic.sh <robotour-binary> <source-dir>
# Generates synthetic results.h5 + summary.json (scripts/make_synthetic_results.py) for a closed
# single-branch tour, an open multi-branch tour with failed and cached pairs, the paper8 points
# and 40 points; renders each with scripts/report.py and verifies it with scripts/check_report.py.
# Then proves the checks can fail: a changed number in report.md, a truncated PNG, a missing
# results.h5, a results.h5 of another schema and a file that is not HDF5 must all be rejected.
# When the robotour binary has the `report` subcommand, `robotour report DIR` is checked as well.
set -euo pipefail
robotour="$1"
src="$2"
py=/usr/bin/python3  # Debian's interpreter: it has matplotlib, h5py and numpy
scripts="$src/scripts"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

source "$src/tests/scripts/expect_lib.sh"

render_and_check() {
  local dir="$1"
  shift
  "$py" "$scripts/make_synthetic_results.py" "$dir" "$@" >/dev/null
  "$py" "$scripts/report.py" "$dir" >/dev/null
  "$py" "$scripts/check_report.py" "$dir"
}

render_and_check "$work/closed"
render_and_check "$work/open" --tour open --ik all --failed 3 --from-cache 0.3 --seed 3
render_and_check "$work/paper8" --points paper8
render_and_check "$work/forty" --n 40  # beyond exhaustive search: the fixture's 2-opt tours
grep -q '^| min_time | 1-.*-1 |' "$work/closed/report.md" || fail "closed schedule does not return to its start"
grep -q 'front_down' "$work/open/report.md" || fail "multi-branch report names no second branch"
grep -q '^| infeasible | 6 |' "$work/open/report.md" || fail "failed pairs missing from the status table"

# A changed transfer time must be caught.
cp -r "$work/closed" "$work/tampered"
sed -i -E '0,/^\| 1 \| [0-9]+ \| [0-9]+ \|/s/\| ([0-9]+)\.([0-9]{4}) \|/| 9\2 |/' "$work/tampered/report.md"
cmp -s "$work/closed/report.md" "$work/tampered/report.md" && fail "tampering did not change report.md"
expect_exit 1 "$work/log" "$py" "$scripts/check_report.py" "$work/tampered"
grep -q 'transfers/#1/time' "$work/log" || { cat "$work/log"; fail "the changed time was not named"; }

# A truncated figure must be caught.
cp -r "$work/closed" "$work/truncated"
head -c 6000 "$work/closed/tours.png" >"$work/truncated/tours.png"
expect_exit 1 "$work/log" "$py" "$scripts/check_report.py" "$work/truncated"
grep -q 'tours.png' "$work/log" || { cat "$work/log"; fail "the truncated PNG was not named"; }

# report.py refuses missing, foreign-schema and non-HDF5 inputs with a clear message.
mkdir "$work/empty"
expect_exit 2 "$work/log" "$py" "$scripts/report.py" "$work/empty"
grep -q 'results.h5 not found' "$work/log" || { cat "$work/log"; fail "no clear message for a missing file"; }
cp -r "$work/closed" "$work/foreign"
"$py" -c 'import h5py, sys; h5py.File(sys.argv[1], "r+").attrs["schema"] = "robotour.cache/1"' \
  "$work/foreign/results.h5"
expect_exit 2 "$work/log" "$py" "$scripts/report.py" "$work/foreign"
grep -q "schema 'robotour.cache/1'" "$work/log" || { cat "$work/log"; fail "no clear message for a foreign schema"; }
echo "not hdf5" >"$work/foreign/results.h5"
expect_exit 2 "$work/log" "$py" "$scripts/report.py" "$work/foreign"
grep -q 'not a readable HDF5 file' "$work/log" || { cat "$work/log"; fail "no clear message for a non-HDF5 file"; }

# The CLI entry point, once the engine registers it.
if "$robotour" --help 2>/dev/null | grep -qE '^ +report'; then
  rm "$work/open/report.md" "$work/open/"*.png
  "$robotour" report "$work/open"
  "$py" "$scripts/check_report.py" "$work/open"
  # `robotour report` takes exactly the schemas report.py reads (report.py's SCHEMAS): each of them
  # passes robotour's own check (report.py may then refuse the synthetic /1 layout under a newer
  # label: exit 1, never robotour's exit 2), and robotour's refusal of another lists the same ones.
  schemas=$(cd "$scripts" && "$py" -c 'import report; print(", ".join(report.SCHEMAS))')
  relabel() { "$py" -c 'import h5py, sys; h5py.File(sys.argv[1], "r+").attrs["schema"] = sys.argv[2]' "$work/relabelled/results.h5" "$1"; }
  cp -r "$work/closed" "$work/relabelled"
  IFS=', ' read -r -a readable <<<"$schemas"
  for schema in "${readable[@]}"; do
    relabel "$schema"
    rc=0
    "$robotour" report "$work/relabelled" >"$work/log" 2>&1 || rc=$?
    [ "$rc" -ne 2 ] || { cat "$work/log"; fail "robotour report refuses $schema, which report.py reads"; }
  done
  relabel "robotour.results/99"
  expect_exit 2 "$work/log" "$robotour" report "$work/relabelled"
  grep -qF "expected one of $schemas, found robotour.results/99" "$work/log" ||
    { cat "$work/log"; fail "robotour report's schemas differ from report.py's ($schemas)"; }
else
  echo "note: $robotour has no 'report' subcommand yet; rendered with scripts/report.py only"
fi
echo "report synthetic: all checks passed"
