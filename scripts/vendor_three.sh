#!/usr/bin/env bash
# Re-vendors three.js into scripts/vendor/three/ from the npm registry, at the version pinned in
# scripts/vendor/three/README.md. Only needed to change that version: the vendored files are
# committed, so neither the build, the report nor CI needs npm.
#   bash scripts/vendor_three.sh            (needs npm: apt-get install npm)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
dest="$here/vendor/three"
version="$(sed -n 's/^version: *//p' "$dest/README.md")"
sha256="$(sed -n 's/^sha256: *//p' "$dest/README.md")"
[ -n "$version" ] && [ -n "$sha256" ] || { echo "vendor_three.sh: no version/sha256 line in $dest/README.md" >&2; exit 2; }
command -v npm >/dev/null || { echo "vendor_three.sh: npm is missing (apt-get install npm)" >&2; exit 2; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
(cd "$work" && npm pack --silent "three@$version" >/dev/null)
tarball="$work/three-$version.tgz"
echo "$sha256  $tarball" | sha256sum -c --quiet - || { echo "vendor_three.sh: checksum of three@$version differs from README.md" >&2; exit 1; }
tar -xzf "$tarball" -C "$work"
# The ES module build (three.module.js imports three.core.js), the orbit controls and the licence.
for f in build/three.core.js build/three.module.js examples/jsm/controls/OrbitControls.js LICENSE; do
  cp "$work/package/$f" "$dest/$(basename "$f")"
done
echo "vendor_three.sh: three@$version vendored into $dest"
