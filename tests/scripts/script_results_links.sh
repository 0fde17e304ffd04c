#!/usr/bin/env bash
# ctest case: every quoted reference to a section of the benchmark results names a section that
# exists. bench/RESULTS.md holds the current figures, bench/log/*.md the history; code comments,
# docs and scripts cite them as
#   bench/RESULTS.md, "Title"      bench/log/NAME.md, "Title"      RESULTS.md ("Title")
#   `bench/RESULTS.md`, "Title"    [bench/log/NAME.md](log/NAME.md), "Title"
# (a comma, a colon, a parenthesis or nothing before the quote; further titles may follow, joined
# by commas or "and"; a quote may run over the next line, also in a comment). A quoted title must
# be contained, ignoring case and runs of white space, in a section heading (## to ######) of the
# file it names, and every bench/log/NAME.md named, quoted title or not, must exist.
#   bash tests/scripts/script_results_links.sh <robotour-binary> <source-dir>
# Files: every tracked file (or, outside git, every file) minus the exclusions; text files only.
set -euo pipefail
src="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

source "$src/tests/scripts/expect_lib.sh"

# Excluded, each for its reason:
excluded=(
  bench/log/                      # the log quotes its own time's sections verbatim: history by design
  tests/fuzz/corpus/              # fuzzer inputs: bytes, not prose
  tests/scripts/script_results_links.sh   # this file: its examples and its planted references
)

# scan ROOT: prints "file:line: reference: reason" for every reference that does not resolve.
scan() {
  local root="$1"
  if git -C "$root" rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    (cd "$root" && git ls-files) >"$work/files"
  else
    (cd "$root" && find . -type f | sed 's|^\./||') >"$work/files"
  fi
  python3 - "$root" "$work/files" "${excluded[@]}" <<'PY'
import os, re, sys

root, files, excluded = sys.argv[1], sys.argv[2], sys.argv[3:]
norm = lambda s: " ".join(s.split()).casefold()

headings = {}
def titles(target):
    """The section headings (## and deeper, outside code fences) of a file under root, or None."""
    if target not in headings:
        path = os.path.join(root, target)
        if not os.path.isfile(path):
            headings[target] = None
        else:
            found, fence = [], False
            for line in open(path, encoding="utf-8", errors="replace"):
                if line.lstrip().startswith("```"):
                    fence = not fence
                m = None if fence else re.match(r"#{2,6}\s+(.*)", line)
                if m:
                    found.append(norm(m.group(1)))
            headings[target] = found
    return headings[target]

# A file name, then optionally a markdown link target or a closing backtick, then the first quoted
# title and the rest. A quote right after the name closes a string that holds the name (a path in
# a script), so it starts no title.
title = r'"([^"\n]{1,200})"'
reference = re.compile(
    r'((?:bench/)?RESULTS\.md|(?:bench/)?log/[A-Za-z0-9_.-]+\.md)(?:\]\([^)\s]*\))?`?(?!")'
    r'\s*[,:]?\s*\(?\s*' + title + r'((?:\s*(?:,|and)\s*' + title + r')*)')
further = re.compile(title)
comment = re.compile(r"^\s*(?://+|#+|\*+)?\s?")

bad = checked = 0
for path in open(files, encoding="utf-8").read().split("\n"):
    if not path or any(path == e or path.startswith(e) for e in excluded):
        continue
    try:
        data = open(os.path.join(root, path), "rb").read()
    except OSError:
        continue
    if b"\0" in data:
        continue  # binary
    lines = data.decode("utf-8", "replace").split("\n")
    # One line of text per file, comment markers at line starts removed, so that a quote broken
    # over two comment lines reads as one; starts[i] is where line i begins in it.
    text, starts = "", []
    for line in lines:
        starts.append(len(text))
        text += comment.sub("", line, count=1).rstrip() + " "
    for m in reference.finditer(text):
        name = m.group(1)
        target = "bench/RESULTS.md" if name.endswith("RESULTS.md") else "bench/log/" + name.rsplit("/", 1)[1]
        number = max(i for i, s in enumerate(starts) if s <= m.start()) + 1
        quoted = [m.group(2)] + further.findall(m.group(3))
        checked += len(quoted)
        heads = titles(target)
        for q in quoted:
            if heads is None:
                print(f'{path}:{number}: {name}, "{q}": {target} does not exist')
                bad += 1
            elif not any(norm(q) in h for h in heads):
                print(f'{path}:{number}: {name}, "{q}": no section title of {target} contains it')
                bad += 1
    # A log file named without a quoted title must exist too.
    for m in re.finditer(r"bench/log/([A-Za-z0-9_.-]+\.md)", text):
        if titles("bench/log/" + m.group(1)) is None:
            number = max(i for i, s in enumerate(starts) if s <= m.start()) + 1
            print(f"{path}:{number}: bench/log/{m.group(1)} does not exist")
            bad += 1
print(f"#checked {checked}")
sys.exit(1 if bad else 0)
PY
}

scan "$src" >"$work/scan" || true
grep -v '^#checked ' "$work/scan" >"$work/found" || true
if [ -s "$work/found" ]; then
  cat "$work/found" >&2
  fail "$(wc -l <"$work/found") references name a section or a log file that does not exist (above)"
fi
checked=$(sed -n 's/^#checked //p' "$work/scan")

# The check bites: in a copy with good and broken references each broken one is named and no good
# one is (a quote over two comment lines and a markdown link among the good ones).
mkdir -p "$work/copy/bench/log" "$work/copy/docs" "$work/copy/solvers"
printf '# Results\n\n## Transfer solver: CPU per pair (bench)\n' >"$work/copy/bench/RESULTS.md"
printf '# Log\n\n## Transfer solver: four starts, each run further\n\n### The scan\n' \
  >"$work/copy/bench/log/transfer_solver.md"
q='"'  # (the references are assembled here so that this file does not check itself)
{
  echo "Fine: (bench/RESULTS.md, ${q}transfer solver: CPU per pair${q})."
  echo "Fine: [bench/log/transfer_solver.md](log/transfer_solver.md), ${q}The scan${q}."
  echo "Broken: bench/RESULTS.md ${q}four starts${q}."
  echo "Broken: bench/log/missing.md, ${q}The scan${q}."
} >"$work/copy/docs/notes.md"
{
  echo "// Fine: a reason (bench/log/transfer_solver.md, ${q}Transfer solver: four starts,"
  echo "// each run further${q}, ${q}the scan${q})."
  echo "// Broken: the second of two (bench/RESULTS.md, ${q}CPU per pair${q} and ${q}the worst pairs${q})."
} >"$work/copy/solvers/a.hpp"
expect_exit 1 "$work/scan" scan "$work/copy"
grep -v '^#checked ' "$work/scan" >"$work/log" || true
for expected in 'docs/notes.md:3: bench/RESULTS.md, "four starts"' 'docs/notes.md:4: bench/log/missing.md, "The scan"' \
  'solvers/a.hpp:3: bench/RESULTS.md, "the worst pairs"'; do
  grep -qF "$expected" "$work/log" || { cat "$work/log"; fail "not flagged: $expected"; }
done
if grep -qE 'docs/notes.md:[12]:|solvers/a.hpp:1:|"CPU per pair"' "$work/log"; then
  cat "$work/log"; fail "a good reference was flagged"
fi
[ "$(wc -l <"$work/log")" -eq 4 ] || { cat "$work/log"; fail "expected 4 findings in the copy"; }
echo "results links: all $checked quoted section titles exist"
