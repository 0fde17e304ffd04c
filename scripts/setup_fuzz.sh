#!/usr/bin/env bash
# Installs what scripts/fuzz.sh needs beyond scripts/setup.sh: Debian 12's clang 14 and its
# libFuzzer/sanitizer runtimes. Idempotent; needs root (or sudo).
set -euo pipefail
bash "$(dirname "$0")/setup.sh"
packages=(clang-14 libfuzzer-14-dev libclang-rt-14-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
echo "setup_fuzz: installing ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
