#!/usr/bin/env bash
# Makes the source of Debian's oneTBB reachable for scripts/build_tsan_tbb.sh: dpkg-dev (which
# unpacks a source package) and deb-src entries for the Debian mirrors apt already uses, as
# Debian 12 images ship with binary entries only. Idempotent; needs root (or sudo) to change anything.
set -euo pipefail
bash "$(dirname "$0")/setup.sh"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
changed=0
if ! command -v dpkg-source >/dev/null 2>&1; then
  echo "setup_tsan: installing dpkg-dev"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends dpkg-dev
fi
# One deb-src stanza per Debian mirror and suite of the configured binary entries.
targets="$(apt-get indextargets --format '$(ORIGIN) $(TARGET_OF) $(REPO_URI) $(RELEASE)' | sort -u)"
if ! grep -q '^Debian deb-src ' <<<"$targets"; then
  list=/etc/apt/sources.list.d/robotour-deb-src.sources
  keyring=/usr/share/keyrings/debian-archive-keyring.gpg
  stanzas="$(awk -v key="$keyring" '$1 == "Debian" && $2 == "deb" {
      printf "Types: deb-src\nURIs: %s\nSuites: %s\nComponents: main\nSigned-By: %s\n\n", $3, $4, key }' <<<"$targets")"
  if [ -z "$stanzas" ]; then
    echo "setup_tsan: apt has no Debian mirror configured (apt-get indextargets lists none), so the oneTBB source package cannot be fetched" >&2
    exit 1
  fi
  echo "setup_tsan: adding deb-src entries for the configured Debian mirrors to $list"
  printf '%s' "$stanzas" | $SUDO tee "$list" >/dev/null
  changed=1
fi
[ $changed -eq 0 ] || $SUDO apt-get update -qq
