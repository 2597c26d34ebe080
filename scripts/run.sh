#!/usr/bin/env bash
# Quick start 1: installs what rendering and the structural model need, builds only those
# (build/quick: no RTL, no tests), renders the paper's test scene (256^3 checkerboard, eye
# (128,128,-64), 127 degrees) with ER-Perspective, then runs the structural model of the array
# on the same view at the default design point (constraints/pipeline.json: 8 PEs at 200 MHz).
# Arguments go to `erp render` (e.g. --method over).
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
bash scripts/setup.sh run
bash scripts/build.sh quick
erp=build/quick/app/erp
mkdir -p out
"$erp" render --phantom checker --out out/erp.png --baseplane out/erp_baseplane.png \
  --stats out/erp_stats.json "$@"
"$erp" sim --phantom checker --out out/erp_sim.png --report out/erp_sim.json
cat <<EOF
run.sh: done in $(($(date +%s) - start)) s. Wrote
  out/erp.png           the paper's scene, float reference (out/erp_baseplane.png before the warp)
  out/erp_stats.json    its plan, regions and samples per slice
  out/erp_sim.png       the same view through the structural model (the golden image, bit for bit)
  out/erp_sim.json      the model's report: cycles, memory per structure, DRAM, links, PEs
erp is $erp; bash scripts/test.sh builds the RTL and runs every test (docs/verification.md).
EOF
