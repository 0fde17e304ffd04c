#!/usr/bin/env bash
# Every row of the damage table in docs/damage.md is backed by a test that exists: each row names
# at least one, and every name in its tests column is a GoogleTest case (Suite.Name, or Suite.*
# and Suite.Prefix… for several) defined in tests/*/test_*.cpp, a scripted test tests/scripts/NAME.sh, or a
# fuzz harness tests/fuzz/NAME.cpp. A renamed or deleted test then fails here, not silently in the docs.
# Invoked by ctest as: bash script_damage_table.sh <robotour-binary> <source-dir>
set -euo pipefail
src="$2"
/usr/bin/python3 - "$src" <<'PY'
import glob, os, re, sys
src = sys.argv[1]
table = os.path.join(src, "docs", "damage.md")
cases = set()
for f in glob.glob(os.path.join(src, "tests", "*", "test_*.cpp")):
    for m in re.finditer(r"\bTEST(?:_F|_P)?\(\s*(\w+)\s*,\s*(\w+)\s*\)", open(f).read()):
        cases.add(f"{m[1]}.{m[2]}")
scripts = {os.path.basename(f)[:-3] for f in glob.glob(os.path.join(src, "tests", "scripts", "script_*.sh"))}
harnesses = {os.path.basename(f)[:-4] for f in glob.glob(os.path.join(src, "tests", "fuzz", "fuzz_*.cpp"))}

def exists(name):
    if name.endswith(".*") or name.endswith("…"):
        prefix = name[:-1]
        return any(c.startswith(prefix) for c in cases)
    return name in cases or name in scripts or name in harnesses

rows = problems = 0
header_seen = False
for number, line in enumerate(open(table), 1):
    cells = [c.strip() for c in line.strip().split("|")[1:-1]]
    if len(cells) != 3:
        continue
    if not header_seen:  # the header row, then the separator row
        header_seen = cells[2] == "tests"
        continue
    if set(cells[2]) <= set("- "):
        continue
    rows += 1
    names = [n for n in re.findall(r"`([^`]+)`", cells[2]) if re.fullmatch(r"[\w.*…]+", n)]
    if not names:
        print(f"{table}:{number}: the row '{cells[0]}' names no test"); problems += 1
    for n in names:
        if not exists(n):
            print(f"{table}:{number}: '{n}' is not a test in tests/"); problems += 1
assert rows >= 10, f"{table}: only {rows} table rows found; has the table's layout changed?"
if problems:
    sys.exit(1)
print(f"damage table: {rows} rows, every named test exists")
PY
