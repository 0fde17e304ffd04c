#!/usr/bin/env bash
# docs/damage.md, the file rows that need no special disk, end to end through the CLI:
#  - a missing points file, and one that cannot be read (a folder in its place; for a non-root
#    user also a file without read permission): exit 2 naming the file, nothing written;
#  - a truncated, garbage or bit-flipped cache segment: the run warns that it ignores the segment,
#    solves those pairs again, and ends with the reference result;
#  - a truncated, garbage or bit-flipped main cache file: exit 2 naming it, the file unchanged.
# Invoked by ctest as: bash script_damage_files.sh <robotour-binary> <source-dir>
set -euo pipefail
. "$(dirname "$0")/damage_lib.sh"
bin="$1"; src="$2"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
expect_bad_input() {  # expect_bad_input LOG NAME CMD...: exit 2 and NAME in the message
  local log="$1" name="$2"; shift 2
  set +e; "$@" > "$log" 2>&1; local rc=$?; set -e
  [ "$rc" -eq 2 ] || { cat "$log"; fail "$*: exit $rc, expected 2"; }
  grep -qF "$name" "$log" || { cat "$log"; fail "the message does not name $name"; }
}

# Points files.
sed -e "s#points/paper8.csv#$tmp/points.csv#" "$src/jobs/paper8.yaml" > "$tmp/job.yaml"
expect_bad_input "$tmp/missing.log" "$tmp/points.csv" "$bin" run "$tmp/job.yaml" --out "$tmp/o" --cache none "${common[@]}"
mkdir "$tmp/points.csv"
expect_bad_input "$tmp/folder.log" "$tmp/points.csv" "$bin" run "$tmp/job.yaml" --out "$tmp/o" --cache none "${common[@]}"
rmdir "$tmp/points.csv"
if [ "$(id -u)" -ne 0 ]; then  # root reads any file whatever its mode
  cp "$src/jobs/points/paper8.csv" "$tmp/points.csv"; chmod 000 "$tmp/points.csv"
  expect_bad_input "$tmp/mode.log" "$tmp/points.csv" "$bin" run "$tmp/job.yaml" --out "$tmp/o" --cache none "${common[@]}"
  rm -f "$tmp/points.csv"
fi
[ ! -e "$tmp/o" ] || fail "a failed run wrote an output folder"
echo "ok: missing and unreadable points files"

# The reference run; its records are in one segment next to an empty main file.
job="$src/jobs/paper8.yaml"
"$bin" run "$job" --out "$tmp/ref" --cache "$tmp/seed/transfers.h5" "${common[@]}" > "$tmp/ref.log"
ref="$(min_time "$tmp/ref")"
segment="$(ls "$tmp/seed/" | grep '\.seg-')"
[ -n "$segment" ] || fail "the reference run left no segment"
damage() {  # damage KIND IN OUT
  /usr/bin/python3 - "$@" <<'PY'
import sys, random
kind, src, dst = sys.argv[1:]
data = bytearray(open(src, "rb").read())
if kind == "truncated":
    data = data[: len(data) // 2]
elif kind == "garbage":
    rnd = random.Random(5)
    data = data[:8] + bytearray(rnd.getrandbits(8) for _ in range(len(data) - 8))
elif kind == "bitflip":
    data[len(data) * 2 // 3] ^= 0x10
open(dst, "wb").write(bytes(data))
PY
}
for kind in truncated garbage bitflip; do
  rm -rf "$tmp/c"; mkdir "$tmp/c"
  cp "$tmp/seed/transfers.h5" "$tmp/c/"
  damage "$kind" "$tmp/seed/$segment" "$tmp/c/$segment"
  "$bin" run "$job" --out "$tmp/o-$kind" --cache "$tmp/c/transfers.h5" "${common[@]}" > "$tmp/seg-$kind.log" 2>&1 ||
    { cat "$tmp/seg-$kind.log"; fail "$kind segment: the run failed"; }
  grep -q "unreadable segment ignored" "$tmp/seg-$kind.log" || { cat "$tmp/seg-$kind.log"; fail "$kind segment: no warning"; }
  grep -q "56 solved, 0 from cache" "$tmp/seg-$kind.log" || { cat "$tmp/seg-$kind.log"; fail "$kind segment: pairs not solved again"; }
  [ "$(min_time "$tmp/o-$kind")" = "$ref" ] || fail "$kind segment: $(min_time "$tmp/o-$kind") != $ref"
done
echo "ok: truncated, garbage and bit-flipped segments"

# Main files: refused, named, unchanged.
for kind in truncated garbage bitflip; do
  rm -rf "$tmp/c"; mkdir "$tmp/c"
  damage "$kind" "$tmp/seed/transfers.h5" "$tmp/c/transfers.h5"
  before="$(md5sum < "$tmp/c/transfers.h5")"
  expect_bad_input "$tmp/main-$kind.log" "$tmp/c/transfers.h5" \
    "$bin" run "$job" --out "$tmp/o" --cache "$tmp/c/transfers.h5" "${common[@]}"
  [ "$(md5sum < "$tmp/c/transfers.h5")" = "$before" ] || fail "$kind main file: it was modified"
done
echo "ok: truncated, garbage and bit-flipped main files"
echo "damage (files): all rows passed"
