#!/usr/bin/env bash
# `erp cosim --rtl array`: the whole PE array as one Verilated model behind the structural
# model's ports. Its frame is the golden frame byte for byte (image and baseplane hash):
# - the checker phantom at 32^3 from beyond each of the six faces (every major axis), with
#   every P the array is verilated for (1 to 4);
# - the checker cropped to 48x40x36, and a 32^3 crop of the Colin27 MRI, shaded and not;
# - under random back-pressure on the slice path, which then costs cycles;
# - oblique views (45 and 135 degrees of azimuth, 30 up and 30 down) at P = 3 and 4, both orders.
# A bit flipped in a PE's buffer bank, or in a ray on a ring wire, near the eye must change the
# frame.
# Its frame cycles on the paper view stay where they were measured, and erp sim's on the same
# design point are within 1% of them, frame and slice; what the verilated array cannot take is
# refused.
set -u
erp=$1
source "$(dirname "$0")/lib.sh"

# golden NAME ARGS...: the golden frame of a view, into $work/NAME.golden.{png,json}.
golden() {
  local name=$1
  shift
  run_ok "$name: golden frame" "$erp" render "$@" --precision fixed --stats "$work/$name.golden.json" \
    --out "$work/$name.golden.png"
}
# equals_golden NAME RUN: the cosim run's image bytes and baseplane hash are the golden's.
equals_golden() {
  local name=$1 run=$2
  same "$run: baseplane equals golden" "$(hash_of "$work/$run.json")" "$(hash_of "$work/$name.golden.json")"
  check "$run: image bytes equal golden" cmp -s "$work/$run.png" "$work/$name.golden.png"
}

# fault_changes NAME RUN_JSON: the injected fault fired and the baseplane is not the golden
# paper view's.
fault_changes() {
  check "$1: it fired and the baseplane differs from golden" python3 -c "
import json, sys
r = json.load(open(sys.argv[1]))
g = json.load(open(sys.argv[2]))
print('    ', r['fault'])
sys.exit(0 if r['fault']['fired'] and
         r['content_hash']['baseplane_fnv1a64'] != g['content_hash']['baseplane_fnv1a64'] else 1)" \
    "$2" "$work/paper.golden.json"
}

small="--size 64x64"
faces=(
  "paper|--phantom checker:32"
  "-x|--phantom checker:32 --eye -20,14,12 --up 0,-1,0 --look-at 15.5,15.5,15.5 --fov 60"
  "+x|--phantom checker:32 --eye 52,18,20 --up 0,-1,0 --look-at 15.5,15.5,15.5 --fov 60"
  "-y|--phantom checker:32 --eye 14,-20,18 --up 0,0,1 --look-at 15.5,15.5,15.5 --fov 60"
  "+y|--phantom checker:32 --eye 18,52,14 --up 0,0,1 --look-at 15.5,15.5,15.5 --fov 60"
  "+z|--phantom checker:32 --eye 14,18,52 --up 0,-1,0 --look-at 15.5,15.5,15.5 --fov 60"
)
for entry in "${faces[@]}"; do
  name=${entry%%|*}
  args=${entry#*|}
  # shellcheck disable=SC2086
  golden "$name" $args $small
  for pes in 1 2 3 4; do
    run="$name.$pes"
    # shellcheck disable=SC2086
    run_ok "$name, $pes PE(s): erp cosim --rtl array" "$erp" cosim --rtl array $args $small \
      --pes $pes --report "$work/$run.json" --out "$work/$run.png" && equals_golden "$name" "$run"
  done
done

ch2=/usr/share/mricron/templates/ch2.nii.gz
others=(
  "box|3|--phantom checker:48 --crop 0,0,0,48,40,36"
  "mri|2|--volume $ch2 --crop 74,92,74,32,32,32 --eye 15.5,15.5,-10"
  "mri-unshaded|4|--volume $ch2 --crop 74,92,74,32,32,32 --eye 15.5,15.5,-10 --shading none"
)
for entry in "${others[@]}"; do
  IFS='|' read -r name pes args <<<"$entry"
  # shellcheck disable=SC2086
  golden "$name" $args $small
  # shellcheck disable=SC2086
  run_ok "$name, $pes PE(s): erp cosim --rtl array" "$erp" cosim --rtl array $args $small \
    --pes "$pes" --report "$work/$name.$pes.json" --out "$work/$name.$pes.png" &&
    equals_golden "$name" "$name.$pes"
done

# Back-pressure on the slice path: the same bytes, and the stalls cost cycles.
run_ok "paper, slice path at 30%: erp cosim" "$erp" cosim --rtl array --phantom checker:32 $small \
  --pes 2 --pin-rate 0.3 --seed 5 --report "$work/paced.json" --out "$work/paced.png" &&
  equals_golden paper paced
check "paper, slice path at 30%: the stalls cost cycles" test \
  "$(json "$work/paced.json" frame.cycles)" -gt "$(json "$work/paper.2.json" frame.cycles)"

# A bit of one buffer-bank ray flipped near the eye, in the RTL's own bank, or of one migrating
# ray on the RTL's wire from PE 0 to PE 1: the frame changes.
for case in bank.1 bank.3 link.2 link.3 link.4; do
  kind=${case%.*}
  pes=${case#*.}
  run_ok "paper, $pes PE(s), $kind fault: erp cosim" "$erp" cosim --rtl array --phantom checker:32 $small \
    --pes $pes --inject-fault $kind --report "$work/fault.$case.json" --out "$work/fault.$case.png" &&
    fault_changes "paper, $pes PE(s), $kind fault" "$work/fault.$case.json"
done

# The array's frame cycles on the paper view (ap_start's table load to the baseplane in DRAM) as
# measured when this was written: a change of the RTL's timing updates them deliberately.
measured=(0 98385 60055 41108 34692)
for pes in 1 2 3 4; do
  check "paper, $pes PE(s): RTL frame cycles within 0.5% of ${measured[$pes]}" python3 -c "
import json, sys
c = json.load(open(sys.argv[1]))['frame']['cycles']
print('    ', c, 'cycles')
sys.exit(0 if abs(c - $((measured[pes]))) <= 0.005 * $((measured[pes])) else 1)" "$work/paper.$pes.json"
done

# erp sim on the same design point: its frame within 1% of the RTL's cycles, and slice by slice
# (frame.slice_end_cycles, the README's co-simulation table) the median slice within 1% of the
# RTL's time for it.
big="--phantom checker:64 --size 128x128"
# shellcheck disable=SC2086
run_ok "64^3, 4 PE(s): erp cosim --rtl array" "$erp" cosim --rtl array $big --pes 4 \
  --report "$work/big.4.json" --out "$work/big.4.png"
agreement=(
  "paper.1|1|--phantom checker:32"
  "paper.2|2|--phantom checker:32"
  "paper.3|3|--phantom checker:32"
  "paper.4|4|--phantom checker:32"
  "box.3|3|--phantom checker:48 --crop 0,0,0,48,40,36"
  "mri.2|2|--volume $ch2 --crop 74,92,74,32,32,32 --eye 15.5,15.5,-10"
  "mri-unshaded.4|4|--volume $ch2 --crop 74,92,74,32,32,32 --eye 15.5,15.5,-10 --shading none"
  "big.4|4|$big"
)
# Every face at every P: the x-major ones, DRAM bound in the linear layout, are where a slice
# buffer the path does not have would show.
for entry in "${faces[@]:1}"; do
  for pes in 1 2 3 4; do agreement+=("${entry%%|*}.$pes|$pes|${entry#*|} $small"); done
done
# agrees RUN ARGS...: erp sim on RUN's design point, its frame within 1% of the RTL's cycles
# and its median slice within 1% of the RTL's time for it. AGREE_FRAME and AGREE_SLICE
# (percent) loosen it for the strips' runs below.
agrees() {
  local run=$1
  shift
  run_ok "$run: erp sim" "$erp" sim "$@" --report "$work/$run.sim.json" --out "$work/$run.sim.png" &&
    cycles_agree "$run" "$work/$run.json" "$work/$run.sim.json" "${AGREE_FRAME:-1}" \
      "${AGREE_SLICE:-1}"
}
for entry in "${agreement[@]}"; do
  IFS='|' read -r run pes args <<<"$entry"
  # shellcheck disable=SC2086
  agrees "$run" $args --pes "$pes"
done

# Front to back: each region's part leaves the banks through the host port at the slice barrier
# after the region, and at the frame's end the combine unit in the array merges the parts from
# the back, in DRAM. The frame is the golden frame byte for byte: the paper view with every P,
# each other face once, the box and the shaded Colin27 crop; erp sim is within 1% of each.
f2b_views=(
  "f2b-paper|1 2 3 4|--phantom checker:32"
  "f2b--x|2|--phantom checker:32 --eye -20,14,12 --up 0,-1,0 --look-at 15.5,15.5,15.5 --fov 60"
  "f2b-+x|4|--phantom checker:32 --eye 52,18,20 --up 0,-1,0 --look-at 15.5,15.5,15.5 --fov 60"
  "f2b--y|4|--phantom checker:32 --eye 14,-20,18 --up 0,0,1 --look-at 15.5,15.5,15.5 --fov 60"
  "f2b-+y|3|--phantom checker:32 --eye 18,52,14 --up 0,0,1 --look-at 15.5,15.5,15.5 --fov 60"
  "f2b-+z|4|--phantom checker:32 --eye 14,18,52 --up 0,-1,0 --look-at 15.5,15.5,15.5 --fov 60"
  "f2b-box|3|--phantom checker:48 --crop 0,0,0,48,40,36"
  "f2b-mri|2|--volume $ch2 --crop 74,92,74,32,32,32 --eye 15.5,15.5,-10"
)
for entry in "${f2b_views[@]}"; do
  IFS='|' read -r name pes_list args <<<"$entry"
  # shellcheck disable=SC2086
  golden "$name" $args $small --order f2b
  for pes in $pes_list; do
    run="$name.$pes"
    # shellcheck disable=SC2086
    run_ok "$run: erp cosim --rtl array --order f2b" "$erp" cosim --rtl array $args $small \
      --order f2b --pes "$pes" --report "$work/$run.json" --out "$work/$run.png" &&
      equals_golden "$name" "$run" &&
      agrees "$run" $args $small --order f2b --pes "$pes"
  done
done
# Back-pressure front to back, on the slice path and the combine unit's three streams.
run_ok "f2b paper, 30% pin rate: erp cosim" "$erp" cosim --rtl array --phantom checker:32 $small \
  --order f2b --pes 2 --pin-rate 0.3 --seed 5 --report "$work/f2b-paced.json" \
  --out "$work/f2b-paced.png" && equals_golden f2b-paper f2b-paced
check "f2b paper, 30% pin rate: the stalls cost cycles" test \
  "$(json "$work/f2b-paced.json" frame.cycles)" -gt "$(json "$work/f2b-paper.2.json" frame.cycles)"
# The paper view's frame cycles front to back as measured when the combine unit's clock was
# gated (its registered start: a clock more per region boundary).
measured=(0 143431 101411 80725 73271)
for pes in 1 2 3 4; do
  check "f2b paper, $pes PE(s): RTL frame cycles within 0.5% of ${measured[$pes]}" python3 -c "
import json, sys
c = json.load(open(sys.argv[1]))['frame']['cycles']
print('    ', c, 'cycles')
sys.exit(0 if abs(c - $((measured[pes]))) <= 0.005 * $((measured[pes])) else 1)" "$work/f2b-paper.$pes.json"
done

# Oblique views, where every ray drifts across PEs: 45 and 135 degrees of azimuth about the up
# axis, and the same raised by 30 degrees and lowered by 30 (the eye 35.5 voxels from the
# centre), at P = 3 and 4, both orders: the golden frame byte for byte, erp sim within 1%.
oblique=(
  "az45|--eye 40.6,15.5,-9.6"
  "az135|--eye 40.6,15.5,40.6"
  "az45-up30|--eye 37.24,-2.25,-6.24"
  "az135-down30|--eye 37.24,33.25,37.24"
)
for entry in "${oblique[@]}"; do
  name=${entry%%|*}
  args="--phantom checker:32 ${entry#*|} --up 0,-1,0 --look-at 15.5,15.5,15.5 --fov 60 $small"
  for order in b2f f2b; do
    # shellcheck disable=SC2086
    golden "$name.$order" $args --order $order
    for pes in 3 4; do
      run="$name.$order.$pes"
      # shellcheck disable=SC2086
      run_ok "$run: erp cosim --rtl array" "$erp" cosim --rtl array $args --order $order \
        --pes $pes --report "$work/$run.json" --out "$work/$run.png" &&
        equals_golden "$name.$order" "$run" &&
        agrees "$run" $args --order $order --pes $pes
    done
  done
done

# Sectioned frames (--sections S): the strips one after another through the RTL, each its own
# ap_start, its slices' row windows on the window port, its rows of the baseplane out of the
# banks. erp sim is within 1.5% of its frame cycles and 2% of its median slice: a 32^3 strip's
# slices are 100 to 400 clocks, where two clocks are a percent, and front to back each strip
# pays its combine (measured: -1.42% on +x in 8 strips, P = 1; 1.19% the median slice), P = 8
# (4 columns a PE) included; at 256^3 in 16 strips tests/cli_cosim_headline.sh holds it within
# 1%. Each factor at least once: S 2, 3, 5 and 8 (strips that do not divide the window evenly,
# regions a strip needs nothing of), every major axis, both orders, P 1, 3, 4 and 8, both DRAM
# layouts, the checker and a Colin27 crop. The golden frame byte for byte.
sectioned=(
  "s-paper|2|1|b2f|--phantom checker:32"
  "s-paper|3|3|b2f|--phantom checker:32"
  "s-paper|5|4|f2b|--phantom checker:32"
  "s-paper|8|3|b2f|--phantom checker:32 --dram-layout bricked"
  "s-paper|3|8|f2b|--phantom checker:32"
  "s--x|3|3|b2f|--phantom checker:32 --eye -20,14,12 --up 0,-1,0 --look-at 15.5,15.5,15.5 --fov 60"
  "s-+x|8|1|f2b|--phantom checker:32 --eye 52,18,20 --up 0,-1,0 --look-at 15.5,15.5,15.5 --fov 60"
  "s--y|2|4|b2f|--phantom checker:32 --eye 14,-20,18 --up 0,0,1 --look-at 15.5,15.5,15.5 --fov 60"
  "s-+y|5|4|f2b|--phantom checker:32 --eye 18,52,14 --up 0,0,1 --look-at 15.5,15.5,15.5 --fov 60 --dram-layout bricked"
  "s-+z|3|4|b2f|--phantom checker:32 --eye 14,18,52 --up 0,-1,0 --look-at 15.5,15.5,15.5 --fov 60"
  "s-mri|3|3|b2f|--volume $ch2 --crop 74,92,74,32,32,32 --eye 15.5,15.5,-10"
  "s-mri|5|4|f2b|--volume $ch2 --crop 74,92,74,32,32,32 --eye 15.5,15.5,-10"
)
for entry in "${sectioned[@]}"; do
  IFS='|' read -r name strips pes order args <<<"$entry"
  golden_args=${args/--dram-layout bricked/}
  # shellcheck disable=SC2086
  [[ -f "$work/$name.$order.golden.png" ]] || golden "$name.$order" $golden_args $small --order $order
  run="$name.$order.s$strips.p$pes"
  # shellcheck disable=SC2086
  run_ok "$run: erp cosim --rtl array --sections $strips" "$erp" cosim --rtl array $args $small \
    --order $order --pes $pes --sections $strips --report "$work/$run.json" --out "$work/$run.png" &&
    equals_golden "$name.$order" "$run" &&
    same "$run: the report names the strips" "$(json "$work/$run.json" design.sections)" "$strips" &&
    # shellcheck disable=SC2086
    AGREE_FRAME=1.5 AGREE_SLICE=2 agrees "$run" $args $small --order $order --pes $pes \
      --sections $strips
done
# A fault in the middle strip changes the frame: a bank bit, and a ray on the wire.
for case in bank.3 link.4; do
  kind=${case%.*}
  pes=${case#*.}
  run_ok "paper in 3 strips, $pes PE(s), $kind fault: erp cosim" "$erp" cosim --rtl array \
    --phantom checker:32 $small --pes $pes --sections 3 --inject-fault $kind \
    --report "$work/s-fault.$case.json" --out "$work/s-fault.$case.png" &&
    fault_changes "paper in 3 strips, $pes PE(s), $kind fault" "$work/s-fault.$case.json"
done

O="$work/out/image.png"
expect_error "a P not verilated" "verilated for 1, 2, 3, 4 or 8 PEs" cosim --rtl array --phantom checker:32 --pes 5 --out "$O"
expect_error "other widths" "built for alpha_bits" cosim --rtl array --phantom checker:32 --bits alpha_bits=8 --out "$O"
expect_error "a fault the array does not take" "takes bank" cosim --rtl array --phantom checker:32 --inject-fault owner --out "$O"
expect_error "a link fault with one PE" "one PE has no links" cosim --rtl array --phantom checker:32 --pes 1 --inject-fault link --out "$O"
expect_error "a fault without the array" "needs --rtl array" cosim --rtl all --phantom checker:32 --inject-fault bank --out "$O"
expect_error "slices beyond the column banks" "column banks hold 128 columns" cosim --rtl array --phantom checker:200 --size 16x16 --out "$O"
expect_error "strips beyond the 8-PE array's banks" "compositing buffer holds windows of 63112 rays" cosim --rtl array --phantom checker --pes 8 --sections 8 --out "$O"
expect_error "sections without the array" "need --rtl array" cosim --rtl all --phantom checker:32 --sections 2 --out "$O"

finish
