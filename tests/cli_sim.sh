#!/usr/bin/env bash
# `erp sim` against the golden model: the same bytes for every PE count, view and input, under
# random back-pressure too; counters consistent with the golden statistics; bad options refused.
set -u
erp=$1
source "$(dirname "$0")/lib.sh"

ch2=/usr/share/mricron/templates/ch2.nii.gz
scenes=(
  "paper|--phantom checker:64 --size 128x128"
  "near|--phantom checker:64 --size 128x128 --eye 31.5,30.25,-1.5 --fov 120"
  "far|--phantom checker:64 --size 128x128 --eye 40,20,-300 --look-at 31.5,31.5,31.5 --fov 15"
  "side|--phantom checker:64 --size 128x128 --eye 100,31,35 --look-at 31.5,31.5,31.5 --fov 70"
  "f2b|--phantom grid:64 --size 128x128 --order f2b --eye 20.3,41.7,-12.2 --look-at 31.5,31.5,31.5 --fov 90"
  "mri|--volume $ch2 --size 128x128"
)
for entry in "${scenes[@]}"; do
  name=${entry%%|*}
  args=${entry#*|}
  # shellcheck disable=SC2086
  run_ok "$name: golden frame" "$erp" render $args --precision fixed --stats "$work/$name.golden.json" \
    --out "$work/$name.golden.png"
  golden=$(hash_of "$work/$name.golden.json")
  total=$(json "$work/$name.golden.json" samples.total)
  for pes in 1 2 4 8; do
    # shellcheck disable=SC2086
    run_ok "$name, $pes PE(s): erp sim" "$erp" sim $args --pes $pes --report "$work/$name.$pes.json" \
      --out "$work/$name.$pes.png"
    same "$name, $pes PE(s): baseplane equals golden" "$(hash_of "$work/$name.$pes.json")" "$golden"
    check "$name, $pes PE(s): image bytes equal golden" cmp -s "$work/$name.$pes.png" "$work/$name.golden.png"
    same "$name, $pes PE(s): PE samples equal golden total" "$(json "$work/$name.$pes.json" samples)" "$total"
  done
done

# Every slice of the plan is read from volume memory at least once (64^3 16-bit words).
check "volume memory reads cover every slice" test "$(json "$work/paper.4.json" bytes.volume_memory_read)" -ge $((64 * 64 * 64 * 2))
check "more PEs, fewer cycles" test "$(json "$work/paper.8.json" cycles)" -lt "$(json "$work/paper.1.json" cycles)"

# Random back-pressure: shallow FIFOs and stalls change the timing, never the bytes.
for depth in 1 2; do
  run_ok "FIFO depth $depth with stalls: erp sim" "$erp" sim --phantom checker:64 --size 128x128 --pes 4 \
    --fifo-depth $depth --stall 0.4 --seed $depth --report "$work/bp$depth.json" --out "$work/bp$depth.png"
  same "FIFO depth $depth with stalls: same baseplane" "$(hash_of "$work/bp$depth.json")" "$(hash_of "$work/paper.golden.json")"
  check "FIFO depth $depth with stalls: stalls happened" test "$(json "$work/bp$depth.json" pe.injected_stall_cycles)" -gt 0
  check "FIFO depth $depth with stalls: fetcher was held back" test "$(json "$work/bp$depth.json" pe.fetcher_blocked_cycles)" -gt 0
done
check "stalls cost cycles" test "$(json "$work/bp1.json" cycles)" -gt "$(json "$work/paper.4.json" cycles)"

# Single-buffered sampler banks: each slice's load is in series with its samples.
run_ok "serial slice load: erp sim" "$erp" sim --phantom checker:64 --size 128x128 --pes 4 --slice-load serial \
  --report "$work/serial.json" --out "$work/serial.png"
same "serial slice load: same baseplane" "$(hash_of "$work/serial.json")" "$(hash_of "$work/paper.golden.json")"
slices=$(json "$work/paper.4.json" buffers.slice_fetches)
check "serial slice load: at least a slice's voxels more per slice" \
  test "$(json "$work/serial.json" cycles)" -ge $(($(json "$work/paper.4.json" cycles) + 64 * 64 * (slices / 2)))

run_ok "VCD trace: erp sim" "$erp" sim --phantom checker:32 --size 64x64 --trace "$work/t.vcd" --out "$work/t.png"
check "VCD trace written" grep -q fifo_level "$work/t.vcd"

O="$work/out/image.png"
expect_error "no PEs" "--pes" sim --phantom checker:32 --pes 0 --out "$O"
expect_error "too many PEs" "--pes" sim --phantom checker:32 --pes 17 --out "$O"
expect_error "bad trace name" "--trace" sim --phantom checker:32 --trace "$work/out/t.txt" --out "$O"
expect_error "bad stall probability" "--stall" sim --phantom checker:32 --stall 2 --out "$O"
expect_error "bad slice load" "--slice-load" sim --phantom checker:32 --slice-load twice --out "$O"
expect_error "eye inside" "inside the volume" sim --phantom checker:32 --eye 16,16,10 --out "$O"

finish
