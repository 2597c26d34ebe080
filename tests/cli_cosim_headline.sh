#!/usr/bin/env bash
# The headline design point through the RTL: the 256^3 paper view at P = 8 in 16 strips, every
# PE's column banks 32 columns of 104 rows a slot and its compositing buffer a strip's whole
# window, 644 x 98 rays (the 8-PE array testbench/CMakeLists.txt verilates, as erp estimate
# prices it). The frame is the golden frame
# byte for byte, and erp sim on the same design point is within 1% of the RTL's cycles, for the
# frame and for the median slice. About 70 s of co-simulation.
set -u
erp=$1
source "$(dirname "$0")/lib.sh"

view="--phantom checker"
# shellcheck disable=SC2086
run_ok "256^3 paper view: golden frame" "$erp" render $view --precision fixed \
  --stats "$work/golden.json" --out "$work/golden.png"
# shellcheck disable=SC2086
run_ok "256^3 paper view, 8 PEs, 16 strips: erp cosim --rtl array" "$erp" cosim --rtl array $view \
  --pes 8 --sections 16 --report "$work/rtl.json" --out "$work/rtl.png" &&
  same "RTL: baseplane equals golden" "$(hash_of "$work/rtl.json")" "$(hash_of "$work/golden.json")" &&
  check "RTL: image bytes equal golden" cmp -s "$work/rtl.png" "$work/golden.png"
# shellcheck disable=SC2086
run_ok "256^3 paper view, 8 PEs, 16 strips: erp sim" "$erp" sim $view --pes 8 --sections 16 \
  --report "$work/sim.json" --out "$work/sim.png"
# 16 strips of 256 slices: every strip slice compared.
same "RTL: 16 x 256 strip slices" "$(python3 -c "
import json, sys
print(len(json.load(open(sys.argv[1]))['frame']['slice_end_cycles']))" "$work/rtl.json")" 4096
cycles_agree "256^3, 8 PEs, 16 strips" "$work/rtl.json" "$work/sim.json" 1 1
finish
