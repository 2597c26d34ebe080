#!/usr/bin/env bash
# The RTL array against the structural model, slice by slice: for P = 1 to 4 (PES="..."
# overrides) it runs `erp cosim --rtl array` and `erp sim` on the same scene (default the
# checker 32^3 phantom from the paper's eye; SCENE="..." overrides) and prints both frames'
# cycles, their difference and the slices that differ most (scripts/timeline_compare.py),
# with a plot of both timelines per P in OUT (default out/timeline). A measurement: it prints,
# it asserts nothing.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/release/app/erp ] || bash scripts/build.sh release
out=${OUT:-out/timeline}
mkdir -p "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
scene=${SCENE:---phantom checker:32}
for pes in ${PES:-1 2 3 4}; do
  # shellcheck disable=SC2086
  ./build/release/app/erp cosim --rtl array $scene --pes "$pes" --report "$work/rtl.json" \
    --out "$work/rtl.png" 2>/dev/null
  # shellcheck disable=SC2086
  ./build/release/app/erp sim $scene --pes "$pes" --report "$work/sim.json" \
    --out "$work/sim.png" 2>/dev/null
  /usr/bin/python3 scripts/timeline_compare.py "$work/rtl.json" "$work/sim.json" \
    "$out/slices_p$pes.png"
done
echo "plots: $out/slices_p*.png"
