#!/usr/bin/env bash
# Times erp's float ER and VTK's vtkFixedPointVolumeRayCastMapper on the same 256^3 paper scene
# at 512x512 on this machine, and prints the ratio. Installs python3-vtk9 and xvfb if missing.
set -euo pipefail
cd "$(dirname "$0")/.."
size=${1:-256}
for p in python3-vtk9 xvfb xauth; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || need+=("$p")
done
if [ -n "${need[*]:-}" ]; then
  sudo=""; [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -q && DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q "${need[@]}"
fi
[ -x build/release/app/erp ] || bash scripts/build.sh release
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
./build/release/app/erp phantom "checker:$size" --out "$work/checker.raw"
vtk_line=$(xvfb-run -a /usr/bin/python3 scripts/vtk_compare.py "$work/checker.raw" "$size" 5 \
  "${VTK_PNG:-}" | tail -1)
echo "$vtk_line"
./build/release/app/erp bench --volume-size "$size" --methods er --repeat 5 --json "$work/erp.json" |
  tail -1
vtk_ms=$(echo "$vtk_line" | sed -E 's/.*: ([0-9.]+) ms.*/\1/')
erp_ms=$(grep -oE '"frame_ms": [0-9.]+' "$work/erp.json" | head -1 | grep -oE '[0-9.]+$')
awk -v v="$vtk_ms" -v e="$erp_ms" 'BEGIN { printf "erp float ER frame %.1f ms, VTK %.1f ms: VTK / erp = %.2f\n", e, v, v / e }'
