#!/usr/bin/env bash
# Installs the Debian 12 packages the project needs, only those missing (idempotent,
# non-interactive). Uses sudo when not root. Extra package names given as arguments are
# added to the list (scripts/build-vtk.sh: libosmesa6-dev python3-dev git).
set -euo pipefail

packages=(
  cmake ninja-build g++ make pkg-config
  libvtk9-dev vtk9 python3-vtk9
  xvfb xauth libgl1-mesa-dri mesa-utils
  python3-numpy python3-scipy python3-matplotlib
  libopenimageio-dev openimageio-tools python3-openimageio
  "$@"
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "deps: all ${#packages[@]} Debian packages present"
  exit 0
fi

echo "deps: installing ${missing[*]}"
sudo=""
if [ "$(id -u)" -ne 0 ]; then
  sudo="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
