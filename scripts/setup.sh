#!/usr/bin/env bash
# Installs the Debian 12 packages erp needs; does nothing when all are there.
#   setup.sh run    what rendering and the structural model build and run with (quick start 1)
#   setup.sh test   that and what the tests, the RTL flow and the plots need (quick start 2)
set -euo pipefail

# Rendering (reference, golden model) and `erp sim` (SystemC).
run_packages=(
  build-essential cmake ninja-build pkg-config ccache
  libopenimageio-dev openimageio-tools libopencv-core-dev
  libcli11-dev nlohmann-json3-dev libteem-dev libnifti2-dev zlib1g-dev libdeflate-dev libpng-dev
  libhwy-dev libsystemc-dev
)
# Tests and the RTL: GoogleTest, Verilator, Yosys and OpenSTA with the 180 nm and 0.35 um
# libraries, clang's libFuzzer, matplotlib for the plots, Chromium for the pages, valgrind for
# the co-simulation bench, the Colin27 MRI, Slurm and munge for the distributed sweeps.
test_packages=(
  libgtest-dev libgmock-dev libbenchmark-dev
  verilator yosys opensta qflow-tech-osu018 qflow-tech-osu035
  clang libfuzzer-14-dev python3 python3-matplotlib chromium valgrind
  mricron-data fonts-dejavu-core slurm-wlm munge
)

case "${1:-test}" in
  run) packages=("${run_packages[@]}") ;;
  test) packages=("${run_packages[@]}" "${test_packages[@]}") ;;
  *)
    echo "setup.sh: unknown set '$1' (run or test)" >&2
    exit 2
    ;;
esac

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
echo "setup: installing ${#missing[@]} packages: ${missing[*]}"
$sudo apt-get update -q
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
