#!/usr/bin/env bash
# ctest case: the suites of a test file are named after it (docs/testing.md). Each
# tests/{unit,end_to_end,api}/test_<name>.cpp holds only suites called <Name> (its name in
# CamelCase) or <Name><Part> (CollocationCli, GaParts, ToppraSixJoints), compared without case so
# that test_engine_e2e.cpp's EngineE2E counts; a suite of another name goes to a file of its own,
# so that a failing case names the file to open.
#   bash tests/scripts/script_suite_names.sh <robotour-binary> <source-dir>
set -euo pipefail
src="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

source "$src/tests/scripts/expect_lib.sh"

# check ROOT: prints each suite under ROOT/tests that its file's name does not start; exits 1 if one.
check() {
  local root="$1" bad=0 file name camel suite
  for file in "$root"/tests/{unit,end_to_end,api}/test_*.cpp; do
    [ -e "$file" ] || continue
    name="$(basename "$file" .cpp)"
    camel="$(sed -E 's/(^|_)([a-z0-9])/\U\2/g' <<<"${name#test_}")"
    while read -r suite; do
      if [ "${suite,,}" = "${camel,,}" ] || [[ "${suite,,}" == "${camel,,}"* && "${suite:${#camel}:1}" =~ [A-Z0-9] ]]; then
        continue
      fi
      echo "${file#"$root"/}: suite $suite is not $camel or $camel<Part>"
      bad=1
    done < <(grep -oE '^(TEST|TEST_F|TEST_P|TYPED_TEST|TYPED_TEST_P)\([[:space:]]*[A-Za-z0-9_]+' "$file" |
               sed -E 's/.*\([[:space:]]*//' | sort -u)
  done
  return "$bad"
}

# The check can fail: a planted file with a suite of another name, or one that only shares a
# prefix, is refused by name; one whose suites are <Name> and <Name><Part> passes.
mkdir -p "$work/planted/tests/unit"
printf 'TEST(CacheFile, A) {}\nTEST(CacheFileParts, B) {}\n' >"$work/planted/tests/unit/test_cache_file.cpp"
expect_exit 0 "$work/good.log" check "$work/planted"
printf 'TEST(CacheKey, C) {}\nTEST(CacheFiles, D) {}\n' >>"$work/planted/tests/unit/test_cache_file.cpp"
expect_exit 1 "$work/planted.log" check "$work/planted"
for hit in 'suite CacheKey is not CacheFile' 'suite CacheFiles is not CacheFile'; do
  grep -qF "$hit" "$work/planted.log" || { cat "$work/planted.log" >&2; fail "planted suite not reported: $hit"; }
done

check "$src" || fail "a test file holds a suite not named after it (docs/testing.md)"
echo "suite names: every suite is named after its file"
