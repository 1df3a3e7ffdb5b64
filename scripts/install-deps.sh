#!/usr/bin/env bash
# Installs the Debian 12 packages Orbita builds and tests with. Idempotent: packages already
# installed are skipped, and nothing is done when all are present. Uses sudo when not root.
# Never installs python3-paraview: it conflicts with libvtk9-dev and would remove it.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev libhdf5-dev hdf5-tools
  libvtk9-dev libosmesa6-dev
  libgtest-dev libgmock-dev
  libtoml11-dev libcli11-dev libfmt-dev
  ffmpeg python3-h5py python3-numpy
  libopenmpi-dev openmpi-bin
  clang-format-14
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
