#!/usr/bin/env bash
# The TLM pipeline on the 256^3 paper view: modelled frames/s at 200 MHz for 1, 4 and 8 PEs and
# the simulator's own speed (simulated samples per wall second, loosely timed). SLICE_LOAD=serial
# models single-buffered sampler banks (default: constraints/pipeline.json).
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/release/app/erp ] || bash scripts/build.sh release
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf "%-4s %12s %10s %12s %14s %12s %18s\n" PEs cycles "frames/s" "samples/cyc" "PE utilisation" "wall s" "sim samples/s"
for pes in ${PES:-1 4 8}; do
  ./build/release/app/erp sim --phantom checker --pes "$pes" --clock-mhz 200 ${SLICE_LOAD:+--slice-load "$SLICE_LOAD"} --report "$work/r.json" \
    --out "$work/r.png" 2>/dev/null
  get() { grep -oE "\"$1\": [0-9.e+-]+" "$work/r.json" | head -1 | sed -E 's/.*: //'; }
  printf "%-4s %12s %10.2f %12.2f %14.3f %12.2f %18.3g\n" "$pes" "$(get cycles)" "$(get frames_per_second)" \
    "$(get samples_per_cycle)" "$(get mean_utilisation)" "$(get wall_seconds)" \
    "$(get simulated_samples_per_wall_second)"
done
