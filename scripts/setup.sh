#!/usr/bin/env bash
# Installs exactly the Debian 12 packages robotour needs to build, test and render reports.
# Idempotent: packages already present are left alone. Needs root (or sudo).
set -euo pipefail
packages=(
  build-essential cmake pkg-config git
  libeigen3-dev coinor-libipopt-dev libnlopt-cxx-dev libtbb-dev libhdf5-dev hdf5-tools
  libboost-dev libcli11-dev libyaml-cpp-dev libspdlog-dev libfmt-dev nlohmann-json3-dev libxxhash-dev
  liburdfdom-dev libfcl-dev liborocos-kdl-dev libgtest-dev libgmock-dev libbenchmark-dev libnanoflann-dev
  python3-matplotlib python3-h5py python3-numpy python3-yaml
  pybind11-dev python3-dev python3-pytest
  chromium
  libopenmpi-dev openmpi-bin
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
echo "setup: installing ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
