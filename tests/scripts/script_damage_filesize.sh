#!/usr/bin/env bash
# docs/damage.md, the full-disk rows with an injected write failure, end to end through the CLI.
# A file-size limit (ulimit -f, RLIMIT_FSIZE) makes every write past it fail (EFBIG, "File too
# large") exactly where a full disk would fail with ENOSPC, and needs neither root nor mounts, so
# these rows are checked on every machine (script_damage_disk checks them on a real full tmpfs
# where the machine allows mounts):
#  1. a cache segment cannot be written: exit 1 naming the file and the reason; the main cache
#     file is unchanged, no temporary or partial segment is left, no output folder is written;
#     without the limit the same command finishes with the reference result;
#  2. the outputs cannot be written: exit 1 naming the file; the earlier complete output folder is
#     unchanged and no staging folder is left; without the limit the run completes.
# Invoked by ctest as: bash script_damage_filesize.sh <robotour-binary> <source-dir>
set -euo pipefail
. "$(dirname "$0")/damage_lib.sh"
bin="$1"; src="$2"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
job="$src/jobs/paper8.yaml"
# limited KIB CMD...: CMD with files limited to KIB KiB. SIGXFSZ is ignored (an ignored signal stays
# ignored across exec), so the write fails with EFBIG instead of the signal killing the process.
limited() { local kib="$1"; shift; ( trap '' XFSZ; ulimit -f "$kib"; exec "$@" ); }
# The sealed main file of a fresh cache is about 16 KiB, a segment of paper8's 56 pairs about
# 23 KiB, results.h5 and trajectory.csv over 200 KiB each: 4 KiB stops the first segment, 64 KiB
# the first large output file (neither limit touches a file the run only reads).
segment_limit_kib=4
output_limit_kib=64

"$bin" run "$job" --out "$tmp/ref" --cache "$tmp/seed/transfers.h5" "${common[@]}" > "$tmp/ref.log"
ref="$(min_time "$tmp/ref")"

# 1. A segment write fails (the main file exists already; the run only reads it).
mkdir "$tmp/c1"
cp "$tmp/seed/transfers.h5" "$tmp/c1/transfers.h5"
before="$(md5sum < "$tmp/c1/transfers.h5")"
set +e
limited "$segment_limit_kib" "$bin" run "$job" --out "$tmp/out1" --cache "$tmp/c1/transfers.h5" "${common[@]}" > "$tmp/c1.log" 2>&1
rc=$?
set -e
[ "$rc" -eq 1 ] || { cat "$tmp/c1.log"; fail "a segment write failed: exit $rc, expected 1"; }
grep -q "cannot write $tmp/c1/transfers.h5" "$tmp/c1.log" || { cat "$tmp/c1.log"; fail "the message does not name the cache file"; }
grep -q "File too large" "$tmp/c1.log" || { cat "$tmp/c1.log"; fail "the message does not give the reason"; }
[ "$(md5sum < "$tmp/c1/transfers.h5")" = "$before" ] || fail "the main cache file changed"
! ls "$tmp/c1" | grep -qE '\.(tmp|seg)-' || { ls -la "$tmp/c1"; fail "a temporary or partial segment was left"; }
[ ! -e "$tmp/out1" ] || fail "an output folder was written by the failed run"
"$bin" run "$job" --out "$tmp/out1" --cache "$tmp/c1/transfers.h5" "${common[@]}" > "$tmp/c1b.log"
[ "$(min_time "$tmp/out1")" = "$ref" ] || fail "without the limit: $(min_time "$tmp/out1") != $ref"
echo "ok: a failed segment write"

# 2. An output write fails, with an earlier complete output in place and every transfer cached.
"$bin" run "$job" --out "$tmp/o2" --cache "$tmp/seed/transfers.h5" "${common[@]}" > "$tmp/o2a.log"
earlier="$(sums "$tmp/o2")"
set +e
limited "$output_limit_kib" "$bin" run "$job" --out "$tmp/o2" --cache "$tmp/seed/transfers.h5" --seed 2 "${common[@]}" > "$tmp/o2.log" 2>&1
rc=$?
set -e
[ "$rc" -eq 1 ] || { cat "$tmp/o2.log"; fail "an output write failed: exit $rc, expected 1"; }
grep -q "cannot write $tmp/" "$tmp/o2.log" || { cat "$tmp/o2.log"; fail "the message does not name the file"; }
grep -q "File too large" "$tmp/o2.log" || { cat "$tmp/o2.log"; fail "the message does not give the reason"; }
[ "$(sums "$tmp/o2")" = "$earlier" ] || fail "the earlier output folder changed"
! ls -a "$tmp" | grep -q 'partial' || { ls -la "$tmp"; fail "a staging folder was left"; }
"$bin" run "$job" --out "$tmp/o2" --cache "$tmp/seed/transfers.h5" --seed 2 "${common[@]}" > "$tmp/o2b.log"
[ "$(min_time "$tmp/o2")" = "$ref" ] || fail "without the limit: $(min_time "$tmp/o2") != $ref"
echo "ok: a failed output write"
echo "damage (injected write failures): all rows passed"
