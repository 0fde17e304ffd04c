#!/usr/bin/env bash
# ctest case: the documentation names what the binary does.
#   bash tests/scripts/script_cli_docs.sh <robotour-binary> <source-dir>
# 1. The usage block of docs/cli.md ("## Usage", the one copy of the usage) names the same
#    commands as `robotour --help`, and for every command exactly the options of its `--help`
#    (--help itself aside, which every command takes).
# 2. The schema strings the code writes (summary.json, results.h5, the transfer cache), read from
#    the files of a small run, are the ones docs/formats.md names in its headings, and README.md
#    names no other version of them.
# Then proves the checks bite: a usage block with an option dropped, one with an option added, and
# a formats page naming another schema must each be refused.
set -euo pipefail
robotour="$1"
src="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

source "$src/tests/scripts/expect_lib.sh"

# ---- 1. docs/cli.md's usage block against --help ----
"$robotour" --help >"$work/help.txt"
commands=$(sed -n '/^Subcommands:/,/^$/p' "$work/help.txt" | awk 'NR > 1 && NF { print $1 }')
[ -n "$commands" ] || fail "robotour --help lists no subcommands"
for c in $commands; do "$robotour" "$c" --help >"$work/help_$c.txt"; done

# check_usage CLI_MD: compares the usage block of CLI_MD with the --help texts in $work.
check_usage() {
  python3 - "$1" "$work" $commands <<'PY'
import re, sys

cli_md, work, commands = sys.argv[1], sys.argv[2], sys.argv[3:]
OPTION = re.compile(r"(?<![\w-])--[a-z][a-z0-9-]*")

def help_options(path):
    """Options of a CLI11 --help text: the names at the start of its option lines."""
    found = set()
    for line in open(path, encoding="utf-8"):
        m = re.match(r"^  (?:-\w,)?(--[a-z][a-z0-9-]*)", line)
        if m:
            found.add(m.group(1))
    return found - {"--help"}

# The usage block: the 4-space-indented lines after "## Usage" (blank lines inside are allowed),
# up to the next line that is neither. A line "robotour NAME[|NAME...] ..." starts the entry of
# those commands; deeper-indented lines continue it. "robotour --..." names top-level options.
lines = open(cli_md, encoding="utf-8").read().split("\n")
try:
    start = lines.index("## Usage")
except ValueError:
    sys.exit(f"FAIL: {cli_md} has no '## Usage' section")
documented, current, in_block = {}, None, False
for line in lines[start + 1:]:
    if line.startswith("    "):
        in_block = True
        m = re.match(r"^    robotour (\S+)", line)
        if m:
            current = [""] if m.group(1).startswith("--") else m.group(1).split("|")
            for c in current:
                documented.setdefault(c, set())
        if current is None:
            sys.exit(f"FAIL: {cli_md}: the usage block starts with '{line.strip()}', not 'robotour ...'")
        for c in current:
            documented[c] |= set(OPTION.findall(line))
    elif line.strip() and in_block:
        break
if not documented:
    sys.exit(f"FAIL: {cli_md}: the '## Usage' section has no usage block")

errors = []
expected = {"": help_options(f"{work}/help.txt")}
for c in commands:
    expected[c] = help_options(f"{work}/help_{c}.txt")
for c in sorted(set(expected) | set(documented)):
    name = f"robotour {c}".strip()
    if c not in documented:
        errors.append(f"{name} is a command of --help but not in the usage block")
    elif c not in expected:
        errors.append(f"{name} is in the usage block but not a command of --help")
    else:
        for o in sorted(expected[c] - documented[c] - {"--help"}):
            errors.append(f"{name}: {o} is in --help but not in the usage block")
        for o in sorted(documented[c] - expected[c] - {"--help"}):
            errors.append(f"{name}: {o} is in the usage block but not in --help")
if errors:
    sys.exit("\n".join(f"FAIL: {cli_md}: {e}" for e in errors))
PY
}
check_usage "$src/docs/cli.md" || fail "docs/cli.md's usage differs from --help (above)"

# The check bites: an option dropped from, and one added to, a copy of the usage block.
sed 's/ \[--stall-generations G\]//' "$src/docs/cli.md" >"$work/dropped.md"
cmp -s "$src/docs/cli.md" "$work/dropped.md" && fail "could not drop an option from the copy"
expect_exit 1 "$work/log" check_usage "$work/dropped.md"
grep -q "robotour tsp: --stall-generations is in --help but not in the usage block" "$work/log" ||
  { cat "$work/log"; fail "a dropped option was not named"; }
sed 's/^    robotour inspect CACHE.h5 \[--json\]/& [--verbose]/' "$src/docs/cli.md" >"$work/added.md"
expect_exit 1 "$work/log" check_usage "$work/added.md"
grep -q "robotour inspect: --verbose is in the usage block but not in --help" "$work/log" ||
  { cat "$work/log"; fail "an added option was not named"; }

# ---- 2. schema strings: written by a small run, named by docs/formats.md ----
cat >"$work/job.yaml" <<'YAML'
name: schemas
robot:
  model: elbow3
task:
  points: [[1.0, -0.55, 0.20], [1.0, -0.05, 0.15], [1.0, 0.50, 0.25]]
transfer:
  grid: 20
YAML
"$robotour" run "$work/job.yaml" --out "$work/out" --cache "$work/cache.h5" --threads 1 --progress never \
  >"$work/run.log" 2>&1 || { cat "$work/run.log"; fail "the small run failed"; }
summary=$(grep -o '"schema": *"robotour\.summary/[0-9]*"' "$work/out/summary.json" | grep -o 'robotour\.summary/[0-9]*')
results=$(h5dump -a schema "$work/out/results.h5" | grep -o 'robotour\.results/[0-9]*' | head -1)
cache=$("$robotour" inspect "$work/cache.h5" --json | grep -o '"schema": *"robotour\.cache/[0-9]*"' |
  grep -o 'robotour\.cache/[0-9]*')
[ -n "$summary" ] && [ -n "$results" ] && [ -n "$cache" ] ||
  fail "could not read the written schemas (summary '$summary', results '$results', cache '$cache')"
grep -qx "$summary $results" "$work/out/.robotour-output" || fail "the output marker names other schemas"

# check_schemas FORMATS_MD README_MD: each family's schema in FORMATS_MD's headings is the written
# one (and only it), and README_MD names no other version of a family.
check_schemas() {
  local formats="$1" readme="$2" ok=0 written family named
  for written in "$summary" "$results" "$cache"; do
    family=${written%/*}
    named=$(grep '^#' "$formats" | grep -o "${family//./\\.}/[0-9]*" | sort -u | tr '\n' ' ')
    if [ "$named" != "$written " ]; then
      echo "FAIL: $formats: the headings name '${named% }' for ${family}, the code writes $written" >&2
      ok=1
    fi
    named=$(grep -o "${family//./\\.}/[0-9]*" "$readme" | sort -u | grep -vx "$written" | tr '\n' ' ' || true)
    if [ -n "$named" ]; then
      echo "FAIL: $readme names ${named% } where the code writes $written" >&2
      ok=1
    fi
  done
  return $ok
}
check_schemas "$src/docs/formats.md" "$src/README.md" || fail "the schema names in the docs differ from the code's (above)"

# The check bites: a formats page and a README naming another results schema.
sed "s|^\(#.*\)${results}|\1robotour.results/0|" "$src/docs/formats.md" >"$work/formats.md"
cmp -s "$src/docs/formats.md" "$work/formats.md" && fail "could not change the results schema in the copy"
expect_exit 1 "$work/log" check_schemas "$work/formats.md" "$src/README.md"
grep -q "robotour.results/0" "$work/log" || { cat "$work/log"; fail "a stale results schema in formats.md was not named"; }
printf 'results.h5 (schema robotour.results/0)\n' >"$work/README.md"
expect_exit 1 "$work/log" check_schemas "$src/docs/formats.md" "$work/README.md"
grep -q "names robotour.results/0" "$work/log" || { cat "$work/log"; fail "a stale results schema in the README was not named"; }
echo "cli docs: usage of $(echo $commands | wc -w) commands and schemas $summary, $results, $cache match"
