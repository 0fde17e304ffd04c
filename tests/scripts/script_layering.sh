#!/usr/bin/env bash
# ctest case: the layers of docs/architecture.md include only downwards. Each rule below names a
# folder, the include prefix its .cpp/.hpp files must not use, and why; a quoted include
# ("prefix/...") that breaks a rule fails the test with its file and line. The link graph
# (robotour_engine → robotour_io → robotour_solvers) already stops a lower library from calling
# a higher one; this also keeps the headers and the engine's own folders in order.
#   bash tests/scripts/script_layering.sh <robotour-binary> <source-dir>
set -euo pipefail
src="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

source "$src/tests/scripts/expect_lib.sh"

# folder|forbidden include prefix|why
rules=(
  'solvers|io/|the numerical core does no file or network I/O'
  'solvers|engine/|the numerical core knows no job, cache or run'
  'solvers|api/|the library API is built on the solvers, not the reverse'
  'io|engine/|file formats describe data; the engine uses them'
  'io|api/|the library API is built on io, not the reverse'
  'engine/pipeline|api/|the library API is built on the engine, not the reverse'
  'engine/output|api/|the library API is built on the engine, not the reverse'
  'engine/mpi|api/|the library API is built on the engine, not the reverse'
  'api|engine/cli/|the command line is a front end on the library API, not the reverse'
  'engine/pipeline|engine/cli/|the stages run for the command line, the library and the cluster ranks alike'
  'engine/output|engine/cli/|the writers serve the command line and the library alike'
  'engine/mpi|engine/cli/|the cluster ranks never parse the command line (engine/pipeline/cluster.hpp)'
  'engine/pipeline|engine/mpi/|the stages reach the other ranks through engine/pipeline/cluster.hpp only'
  'engine/output|engine/mpi/|the writers run on rank 0 alone'
  'engine/cli|engine/mpi/|the command line reaches the other ranks through engine/pipeline/cluster.hpp only'
)

# check ROOT: prints each broken rule under ROOT; exits 1 if there is one.
check() {
  local root="$1" bad=0 rule folder prefix why hits
  for rule in "${rules[@]}"; do
    IFS='|' read -r folder prefix why <<<"$rule"
    [ -d "$root/$folder" ] || { echo "$root/$folder: no such folder (rule '$rule')"; bad=1; continue; }
    hits="$(cd "$root" && grep -rnE "^[[:space:]]*#[[:space:]]*include[[:space:]]+\"$prefix" "$folder" \
              --include='*.cpp' --include='*.hpp' || true)"
    if [ -n "$hits" ]; then
      echo "$folder must not include $prefix ($why):"
      echo "$hits"
      bad=1
    fi
  done
  return "$bad"
}

# The check can fail: a planted tree with one broken rule per layer is refused, line by line.
planted="$work/planted"
for folder in solvers io engine/pipeline engine/output engine/mpi engine/cli api; do mkdir -p "$planted/$folder"; done
echo '#include "io/job_file.hpp"' >"$planted/solvers/a.cpp"
echo '  #  include "engine/pipeline/tour_planner.hpp"' >"$planted/io/b.hpp"
echo '#include "engine/cli/commands.hpp"' >"$planted/engine/pipeline/c.cpp"
echo '#include "engine/mpi/wire.hpp"' >"$planted/engine/output/d.cpp"
echo '#include "api/pipeline.hpp"' >"$planted/engine/mpi/e.cpp"
echo '#include "engine/cli/cli.hpp"' >"$planted/api/f.cpp"
expect_exit 1 "$work/planted.log" check "$planted"
for hit in 'solvers/a.cpp:1:' 'io/b.hpp:1:' 'engine/pipeline/c.cpp:1:' 'engine/output/d.cpp:1:' 'engine/mpi/e.cpp:1:' \
           'api/f.cpp:1:'; do
  grep -qF "$hit" "$work/planted.log" || { cat "$work/planted.log" >&2; fail "planted include $hit not reported"; }
done

check "$src" || fail "an include crosses a layer (docs/architecture.md)"
echo "layering: ${#rules[@]} rules hold"
