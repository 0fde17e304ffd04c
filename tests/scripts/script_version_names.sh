#!/usr/bin/env bash
# ctest case: code, tests, jobs, scripts and docs name behaviour, not history. Fails on
#   - solver-version names: "transfer/" followed by a number (the transfer solver's releases), and
#     "solver v" followed by one;
#   - issue references: "issue" or "issues" followed by a number, with or without '#';
#   - branch names of this repository written as branches: "branch NAME", "branch `NAME`",
#     "'NAME' branch", for the names below and, in a git checkout, those of the local and remote
#     branches and of the merge commits. (An IK branch such as front_up is no git branch.)
#   bash tests/scripts/script_version_names.sh <robotour-binary> <source-dir>
# Files: every tracked file (or, outside git, every file) under the roots below, minus the
# exclusions; text files only. Old results and their history live in bench/log/ and in git.
set -euo pipefail
src="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

source "$src/tests/scripts/expect_lib.sh"

roots=(.ci CMakeLists.txt README.md api bench cmake docs engine examples include io jobs python scripts solvers tests)
# Excluded, each for its reason:
excluded=(
  bench/log/          # the chronological log: history by design
  docs/history.md     # how the figures moved from one solver version to the next: history by design
  tests/fuzz/corpus/  # fuzzer inputs: bytes, not prose
)
# Allowed lines (file, then an exact substring of the line), each for its reason:
allowed=(
  # The transfer solver's identity is part of every cache key: renaming it would orphan every
  # cache and change the keys of existing jobs.
  'solvers/transfer/transfer_types.hpp|inline constexpr const char* kTransferSolverVersion = "transfer/'
)
# The repository's branch names (as merged so far); git adds the current ones below.
branches=(basin carry cellio fastpath fieldtable fk gap grad harden harden2 harden3 harden4 ik6 integ kernels
  large limit main measure mpi ndof optim orient pyapi refine reverse scale sparse speed speed7 speed8 speed9
  standalone tune viewer)

# scan ROOT: prints "file:line: text" for every flagged line of the files under ROOT.
scan() {
  local root="$1"
  local names="${branches[*]}"
  if git -C "$root" rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    names+=" $(git -C "$root" for-each-ref --format='%(refname:lstrip=-1)' refs/heads refs/remotes | tr '\n' ' ')"
    names+=" $(git -C "$root" log --merges --format=%s 2>/dev/null | sed -nE "s/^Merge branch '([^']+)'.*/\1/p" | tr '\n' ' ')"
    (cd "$root" && git ls-files -- "${roots[@]}") >"$work/files"
  else
    (cd "$root" && find "${roots[@]}" -type f 2>/dev/null || true) >"$work/files"
  fi
  python3 - "$root" "$work/files" "$names" "${excluded[@]}" -- "${allowed[@]}" <<'PY'
import re, sys

root, files, names = sys.argv[1], sys.argv[2], sys.argv[3].split()
rest = sys.argv[4:]
split = rest.index("--")
excluded, allowed = rest[:split], [a.split("|", 1) for a in rest[split + 1:]]
names = sorted({n for n in names if re.fullmatch(r"[A-Za-z0-9_.-]+", n) and n != "HEAD"}, key=len, reverse=True)
alt = "|".join(re.escape(n) for n in names)
patterns = [
    ("a solver-version name", re.compile(r"\btransfer/[0-9]+")),
    ("a solver-version name", re.compile(r"\b[Ss]olver v[0-9]+\b")),
    ("an issue number", re.compile(r"\bissues? #?[0-9]+", re.IGNORECASE)),
    ("a branch name", re.compile(rf"\bbranch [`'\"]?(?:{alt})[`'\"]?(?![\w-])")),
    ("a branch name", re.compile(rf"[`'\"](?:{alt})[`'\"] branch\b")),
]
found = 0
for path in open(files, encoding="utf-8").read().split("\n"):
    if not path or any(path == e or path.startswith(e) for e in excluded):
        continue
    try:
        data = open(f"{root}/{path}", "rb").read()
    except OSError:
        continue
    if b"\0" in data:
        continue  # binary
    for number, line in enumerate(data.decode("utf-8", "replace").split("\n"), 1):
        for what, pattern in patterns:
            m = pattern.search(line)
            if m and not any(path == f and s in line for f, s in allowed):
                print(f"{path}:{number}: {what} ('{m.group(0)}'): {line.strip()}")
                found += 1
                break
sys.exit(1 if found else 0)
PY
}

scan "$src" >"$work/found" || true
checked=$(wc -l <"$work/files")
if [ -s "$work/found" ]; then
  cat "$work/found" >&2
  fail "$(wc -l <"$work/found") lines name versions, issues or branches (above): name the behaviour instead"
fi

# The check bites: a copy of a few files with one name of each kind added is refused, each named.
mkdir -p "$work/copy/docs" "$work/copy/solvers"
# (The names are assembled here so that this file does not flag itself.)
printf '# Notes\n\nThe fold start came with transfer/%s.\nSee issue #%s.\nMeasured on branch `%s`.\n' 8 13 basin \
  >"$work/copy/docs/notes.md"
printf '// Fine: each IK branch carries its own name.\nconstexpr int kStarts = 4;  // as in issue %s\n' 9 \
  >"$work/copy/solvers/a.hpp"
expect_exit 1 "$work/log" scan "$work/copy"
for expected in "docs/notes.md:3: a solver-version name" "docs/notes.md:4: an issue number" \
  "docs/notes.md:5: a branch name" "solvers/a.hpp:2: an issue number"; do
  grep -qF "$expected" "$work/log" || { cat "$work/log"; fail "not flagged: $expected"; }
done
if grep -q "solvers/a.hpp:1:" "$work/log"; then cat "$work/log"; fail "an IK branch was taken for a git branch"; fi
echo "version names: none in $checked files"
