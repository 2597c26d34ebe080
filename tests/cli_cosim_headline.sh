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
check "erp sim within 1% of the RTL's cycles, frame and median slice" python3 -c "
import json, statistics, sys
rtl = json.load(open(sys.argv[1]))['frame']
tlm = json.load(open(sys.argv[2]))['frame']
def times(ends):
    return [e - (ends[k - 1] if k else 0) for k, e in enumerate(ends)]
a, b = times(rtl['slice_end_cycles']), times(tlm['slice_end_cycles'])
ok = len(a) == len(b) == 16 * 256 and min(a) > 0 and min(b) > 0
median = statistics.median(abs(y - x) / x for x, y in zip(a, b)) if ok else 1
frame = tlm['cycles'] / rtl['cycles'] - 1
print(f'     RTL {rtl[\"cycles\"]}, TLM {tlm[\"cycles\"]} ({100 * frame:+.2f}%), {len(a)} slices, '
      f'median slice {100 * median:.2f}% apart')
sys.exit(0 if ok and abs(frame) <= 0.01 and median <= 0.01 else 1)" "$work/rtl.json" "$work/sim.json"
finish
