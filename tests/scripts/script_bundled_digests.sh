#!/usr/bin/env bash
# ctest case: the quick bundled jobs give bit-identical results, value by value, to the reference
# in tests/data/bundled_digests.txt (tests/scripts/bundled_digests.py says what is compared, which jobs
# and how to regenerate the reference when a change of results is intended).
#   bash tests/scripts/script_bundled_digests.sh <robotour-binary> <source-dir>
set -euo pipefail
exec /usr/bin/python3 "$2/tests/scripts/bundled_digests.py" check "$1" "$2"
