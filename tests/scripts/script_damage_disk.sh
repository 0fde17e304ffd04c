#!/usr/bin/env bash
# docs/damage.md, the disk rows, end to end through the CLI on small tmpfs mounts:
#  1. the disk fills while a cache segment is written: exit 1 naming the file and the reason; the
#     main cache file is unchanged, no temporary or partial segment is left; once there is space
#     again the same command finishes with the reference result;
#  2. the disk fills while the outputs are written: exit 1; the earlier complete output folder is
#     unchanged and no staging folder is left; with space again the run completes;
#  3. a read-only cache folder: `run` is refused with exit 2 naming the cache; `sequence` and
#     `inspect` (read-only users) work and give the reference tour.
# Needs root and tmpfs mounts; exits 77 (ctest: skipped) where the machine does not allow them.
# Invoked by ctest as: bash script_damage_disk.sh <robotour-binary> <source-dir>
set -euo pipefail
. "$(dirname "$0")/damage_lib.sh"
bin="$1"; src="$2"
tmp="$(mktemp -d)"
mounts=()
cleanup() { for m in "${mounts[@]}"; do umount "$m" 2>/dev/null || true; done; rm -rf "$tmp"; }
trap cleanup EXIT
small_disk() {  # small_disk DIR SIZE: a fresh tmpfs at DIR
  mkdir -p "$1"
  mount -t tmpfs -o "size=$2" tmpfs "$1" 2>/dev/null || return 1
  mounts+=("$1")
}
if [ "$(id -u)" -ne 0 ] || ! small_disk "$tmp/probe" 64k; then
  echo "SKIP: needs root and tmpfs mounts"; exit 77
fi
# Leaves about $2 KiB free on the tmpfs at $1.
fill_to() {
  local avail; avail=$(df --output=avail -k "$1" | tail -1)
  [ "$avail" -gt "$2" ] && dd if=/dev/zero of="$1/filler" bs=1K count=$((avail - $2)) status=none 2>/dev/null || true
}
job="$src/jobs/paper8.yaml"

"$bin" run "$job" --out "$tmp/ref" --cache "$tmp/seed/transfers.h5" "${common[@]}" > "$tmp/ref.log"
ref="$(min_time "$tmp/ref")"

# 1. Full disk while a segment is written (an empty main file fits, the 56-pair segment does not).
small_disk "$tmp/d1" 256k || fail "mount"
cp "$tmp/seed/transfers.h5" "$tmp/d1/transfers.h5"   # the main file: sealed, no records yet
before="$(md5sum < "$tmp/d1/transfers.h5")"
fill_to "$tmp/d1" 8
set +e; "$bin" run "$job" --out "$tmp/out1" --cache "$tmp/d1/transfers.h5" "${common[@]}" > "$tmp/d1.log" 2>&1; rc=$?; set -e
[ "$rc" -eq 1 ] || { cat "$tmp/d1.log"; fail "full disk while writing a segment: exit $rc, expected 1"; }
grep -q "$tmp/d1/transfers.h5" "$tmp/d1.log" || { cat "$tmp/d1.log"; fail "the message does not name the cache file"; }
grep -q "No space left on device" "$tmp/d1.log" || { cat "$tmp/d1.log"; fail "the message does not say the disk is full"; }
[ "$(md5sum < "$tmp/d1/transfers.h5")" = "$before" ] || fail "the main cache file changed"
! ls "$tmp/d1" | grep -qE '\.(tmp|seg)-' || { ls -la "$tmp/d1"; fail "a temporary or partial segment was left"; }
[ ! -e "$tmp/out1" ] || fail "an output folder was written by the failed run"
rm "$tmp/d1/filler"
"$bin" run "$job" --out "$tmp/out1" --cache "$tmp/d1/transfers.h5" "${common[@]}" > "$tmp/d1b.log"
[ "$(min_time "$tmp/out1")" = "$ref" ] || fail "after freeing space: $(min_time "$tmp/out1") != $ref"
echo "ok: full disk while writing a segment"

# 2. Full disk while the outputs are written, with an earlier complete output in place.
# Room for one complete output (report.html inlines the viewer: about 2.4 MB) but not two.
small_disk "$tmp/d2" 8m || fail "mount"
"$bin" run "$job" --out "$tmp/d2/out" --cache "$tmp/seed/transfers.h5" "${common[@]}" > "$tmp/d2a.log"
earlier="$(sums "$tmp/d2/out")"
fill_to "$tmp/d2" 64
set +e; "$bin" run "$job" --out "$tmp/d2/out" --cache "$tmp/seed/transfers.h5" --seed 2 "${common[@]}" > "$tmp/d2.log" 2>&1; rc=$?; set -e
[ "$rc" -eq 1 ] || { cat "$tmp/d2.log"; fail "full disk while writing the outputs: exit $rc, expected 1"; }
grep -q "$tmp/d2/" "$tmp/d2.log" || { cat "$tmp/d2.log"; fail "the message does not name the file"; }
[ "$(sums "$tmp/d2/out")" = "$earlier" ] || fail "the earlier output folder changed"
! ls -a "$tmp/d2" | grep -q 'partial' || { ls -la "$tmp/d2"; fail "a staging folder was left"; }
rm "$tmp/d2/filler"
"$bin" run "$job" --out "$tmp/d2/out" --cache "$tmp/seed/transfers.h5" --seed 2 "${common[@]}" > "$tmp/d2b.log"
[ "$(min_time "$tmp/d2/out")" = "$ref" ] || fail "after freeing space: $(min_time "$tmp/d2/out") != $ref"
echo "ok: full disk while writing the outputs"

# 3. A read-only cache folder holding a complete cache.
small_disk "$tmp/d3" 1m || fail "mount"
cp "$tmp/seed/"transfers.h5* "$tmp/d3/"
mount -o remount,ro "$tmp/d3"
set +e; "$bin" run "$job" --out "$tmp/out3" --cache "$tmp/d3/transfers.h5" "${common[@]}" > "$tmp/d3.log" 2>&1; rc=$?; set -e
[ "$rc" -eq 2 ] || { cat "$tmp/d3.log"; fail "run with a read-only cache folder: exit $rc, expected 2"; }
grep -q "$tmp/d3/transfers.h5" "$tmp/d3.log" || { cat "$tmp/d3.log"; fail "the message does not name the cache"; }
grep -q "Read-only file system" "$tmp/d3.log" || { cat "$tmp/d3.log"; fail "the message does not give the reason"; }
"$bin" sequence "$job" --out "$tmp/out3" --cache "$tmp/d3/transfers.h5" "${common[@]}" > "$tmp/d3b.log"
[ "$(min_time "$tmp/out3")" = "$ref" ] || fail "sequence from a read-only cache: $(min_time "$tmp/out3") != $ref"
"$bin" inspect "$tmp/d3/transfers.h5" > "$tmp/d3c.log" || fail "inspect of a read-only cache"
grep -q "entries    56" "$tmp/d3c.log" || { cat "$tmp/d3c.log"; fail "inspect does not see the 56 entries"; }
echo "ok: read-only cache folder"
echo "damage (disk): all rows passed"
