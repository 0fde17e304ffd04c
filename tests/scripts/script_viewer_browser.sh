#!/usr/bin/env bash
# ctest case: report.html (docs/viewer.md) in a real browser. Runs the bundled paper8 job, loads
# its report.html in Debian's headless Chromium (WebGL by SwiftShader, the software path) from
# disk, and checks: no error reached the page (the page's own hook copies window errors, rejected
# promises and console.error into #errors), it rendered (data-ready), a screenshot is not blank
# (pixel variance), and the scrub position moves the arm (#t=0.1 and #t=0.6 differ in the 3D
# view). A page with a broken scene must show its error, so the hook is proven to work.
#   bash tests/scripts/script_viewer_browser.sh <robotour-binary> <source-dir>
set -euo pipefail
robotour="$1"
src="$(cd "$2" && pwd)"
py=/usr/bin/python3
browser="$(command -v chromium || true)"
[ -n "$browser" ] || { echo "SKIP: chromium is not installed (scripts/setup.sh installs it)"; exit 77; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
# Root in CI needs --no-sandbox; the profile stays in the scratch folder; nothing leaves the machine.
flags=(--headless=new --use-angle=swiftshader --enable-unsafe-swiftshader --enable-logging=stderr --no-sandbox
       --no-first-run --user-data-dir="$work/profile" --window-size=1200,800 --virtual-time-budget=8000)

"$robotour" run "$src/jobs/paper8.yaml" --out "$work/p8" --cache none --threads 2 --progress never >/dev/null 2>&1
page="$work/p8/report.html"
[ -s "$page" ] || fail "run wrote no report.html"
grep -Eq '<script[^>]* src=|<link[^>]* href=' "$page" && fail "report.html loads a file (it must be self-contained)"

dom() { timeout 120 "$browser" "${flags[@]}" --dump-dom "file://$1" 2>"$work/browser.log"; }
dom "$page#t=0.3" >"$work/dom.html" || { tail -20 "$work/browser.log"; fail "chromium failed on report.html"; }
grep -q '<html[^>]*data-ready="1"' "$work/dom.html" || { tail -20 "$work/browser.log"; fail "the page never rendered a frame"; }
grep -q '<pre id="errors"></pre>' "$work/dom.html" || { grep -A5 'id="errors"' "$work/dom.html"; fail "the page reported errors"; }
grep -q '<html[^>]*data-errors' "$work/dom.html" && fail "the page counted errors"
grep -q '<tr class="current">' "$work/dom.html" || fail "no transfer is highlighted in the table"
[ "$(grep -o '<tr' "$work/dom.html" | wc -l)" -ge 9 ] || fail "the transfer table lacks rows"

# The hook works: a scene with an unknown shape kind must put its error on the page.
sed 's/"links":\[\]/"links":[{"name":"x","kind":"torus","parameters":[1,0,0],"rotation":[[1,0,0],[0,1,0],[0,0,1]],"translation":[0,0,0],"body":0}]/' \
  "$page" >"$work/broken.html"
cmp -s "$page" "$work/broken.html" && fail "could not break the page"
dom "$work/broken.html" >"$work/broken_dom.html" || true
grep -q 'unknown shape kind torus' "$work/broken_dom.html" || fail "a broken page showed no error: the hook does not work"

shot() { timeout 120 "$browser" "${flags[@]}" --screenshot="$2" "file://$page#t=$1" 2>>"$work/browser.log" >/dev/null; }
shot 0.1 "$work/a.png"
shot 0.6 "$work/b.png"
"$py" - "$work/a.png" "$work/b.png" <<'PY'
import sys
import matplotlib.image as mpimg
import numpy as np
a, b = (mpimg.imread(p)[..., :3].astype(float) for p in sys.argv[1:3])
view = slice(0, 840)  # the 3D view left of the 360 px side panel
variance = float(a[:, view].var())
changed = float(np.mean(np.any(np.abs(a[:, view] - b[:, view]) > 0.05, axis=2)))
print(f"viewer screenshot: pixel variance {variance:.4f}, pixels changed by the scrub {100 * changed:.2f} %")
if variance < 1e-3:
    sys.exit("FAIL: the 3D view is blank")
if changed < 0.002:
    sys.exit("FAIL: moving the scrub position did not move the arm")
PY
size=$(stat -c %s "$page")
echo "script_viewer_browser: report.html $size bytes, loads without errors, renders, and the scrub moves the arm"
