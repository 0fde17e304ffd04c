# Shared by the damage scripts (script_damage_files.sh, script_damage_disk.sh,
# script_damage_filesize.sh; docs/damage.md). Sourced, not run; ctest's script glob
# (script_*.sh) does not list it.

fail() { echo "FAIL: $*"; exit 1; }
common=(--threads 2 --progress never --log-level warn)
# The min_time tour and its motion time (repr: every digit), the result a damaged run must reproduce.
min_time() { /usr/bin/python3 -c 'import json,sys; m=json.load(open(sys.argv[1]))["methods"]["min_time"]; print(m["order"], repr(m["total_time"]))' "$1/summary.json"; }
# A checksum of every file in a folder, to prove a failed run left an earlier output unchanged.
sums() { (cd "$1" && find . -type f -print0 | sort -z | xargs -0 md5sum); }
