#!/usr/bin/env bash
# Quick start 1: set up, build, and render the paper's test scene (256^3 checkerboard, eye
# (128,128,-64), 127 degrees) with ER-Perspective. Writes out/erp.png, out/erp_baseplane.png and
# out/erp_stats.json. Extra arguments go to `erp render` (e.g. --method over).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh release
mkdir -p out
./build/release/app/erp render --phantom checker --out out/erp.png \
  --baseplane out/erp_baseplane.png --stats out/erp_stats.json "$@"
echo "wrote out/erp.png, out/erp_baseplane.png, out/erp_stats.json"
