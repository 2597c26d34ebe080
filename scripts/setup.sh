#!/usr/bin/env bash
# Installs the Debian 12 packages erp builds, tests and runs with; does nothing when all are there.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config ccache
  libopenimageio-dev openimageio-tools libopencv-core-dev
  libcli11-dev nlohmann-json3-dev libteem-dev libnifti2-dev zlib1g-dev libdeflate-dev libpng-dev libhwy-dev
  libsystemc-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  verilator yosys opensta qflow-tech-osu018 qflow-tech-osu035
  clang libfuzzer-14-dev python3 python3-matplotlib chromium valgrind
  mricron-data fonts-dejavu-core
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
echo "setup: installing ${missing[*]}"
$sudo apt-get update -q
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
