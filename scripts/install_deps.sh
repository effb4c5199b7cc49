#!/usr/bin/env bash
# Installs the Debian 12 packages Breakwater builds with, skipping those already present.
# Idempotent: a second run only checks (well under a second) and changes nothing.
set -euo pipefail

packages=(
  cmake g++ make pkg-config clang-format
  libopenmpi-dev openmpi-bin libhdf5-openmpi-dev hdf5-tools
  libtrilinos-zoltan-dev libptscotch-dev libscotch-dev
  libcgal-dev libtinyxml2-dev libvtk9-dev libcli11-dev
  libgtest-dev libbenchmark-dev
  python3-h5py python3-numpy python3-matplotlib
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install_deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install_deps: installing ${missing[*]}"
sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
