#!/usr/bin/env bash
# `erp sim` against the golden model: the same bytes for every PE count, view and input, under
# random back-pressure too; counters consistent with the golden statistics; bad options refused.
set -u
erp=$1
source "$(dirname "$0")/lib.sh"

hash_of() { grep -o '"baseplane_fnv1a64": "[0-9a-f]*"' "$1" | head -1; }
number() { grep -oE "\"$1\": [0-9]+" "$2" | head -1 | grep -oE '[0-9]+$'; }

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
  "$erp" render $args --precision fixed --stats "$work/$name.golden.json" --out "$work/$name.golden.png" 2>>"$work/log"
  golden=$(hash_of "$work/$name.golden.json")
  total=$(number total "$work/$name.golden.json")
  for pes in 1 2 4 8; do
    # shellcheck disable=SC2086
    "$erp" sim $args --pes $pes --report "$work/$name.$pes.json" --out "$work/$name.$pes.png" 2>>"$work/log"
    check "$name, $pes PE(s): baseplane equals golden" test "$(hash_of "$work/$name.$pes.json")" = "$golden"
    check "$name, $pes PE(s): image bytes equal golden" cmp -s "$work/$name.$pes.png" "$work/$name.golden.png"
    check "$name, $pes PE(s): PE samples equal golden total" test "$(number samples "$work/$name.$pes.json")" = "$total"
  done
done

# Every slice of the plan is read from volume memory at least once (64^3 16-bit words).
check "volume memory reads cover every slice" test "$(number volume_memory_read "$work/paper.4.json")" -ge $((64 * 64 * 64 * 2))
check "more PEs, fewer cycles" test "$(number cycles "$work/paper.8.json")" -lt "$(number cycles "$work/paper.1.json")"

# Random back-pressure: shallow FIFOs and stalls change the timing, never the bytes.
for depth in 1 2; do
  "$erp" sim --phantom checker:64 --size 128x128 --pes 4 --fifo-depth $depth --stall 0.4 --seed $depth \
    --report "$work/bp$depth.json" --out "$work/bp$depth.png" 2>>"$work/log"
  check "FIFO depth $depth with stalls: same baseplane" test "$(hash_of "$work/bp$depth.json")" = "$(hash_of "$work/paper.golden.json")"
  check "FIFO depth $depth with stalls: stalls happened" test "$(number injected_stall_cycles "$work/bp$depth.json")" -gt 0
  check "FIFO depth $depth with stalls: fetcher was held back" test "$(number fetcher_blocked_cycles "$work/bp$depth.json")" -gt 0
done
check "stalls cost cycles" test "$(number cycles "$work/bp1.json")" -gt "$(number cycles "$work/paper.4.json")"

# Single-buffered sampler banks: each slice's load is in series with its samples.
"$erp" sim --phantom checker:64 --size 128x128 --pes 4 --slice-load serial --report "$work/serial.json" \
  --out "$work/serial.png" 2>>"$work/log"
check "serial slice load: same baseplane" test "$(hash_of "$work/serial.json")" = "$(hash_of "$work/paper.golden.json")"
slices=$(grep -o '"slice_fetches": [0-9]*' "$work/paper.4.json" | grep -oE '[0-9]+$')
check "serial slice load: at least a slice's voxels more per slice" \
  test "$(number cycles "$work/serial.json")" -ge $(($(number cycles "$work/paper.4.json") + 64 * 64 * (slices / 2)))

"$erp" sim --phantom checker:32 --size 64x64 --trace "$work/t.vcd" --out "$work/t.png" 2>>"$work/log"
check "VCD trace written" grep -q fifo_level "$work/t.vcd"

O="$work/out/image.png"
expect_error "no PEs" "--pes" sim --phantom checker:32 --pes 0 --out "$O"
expect_error "too many PEs" "--pes" sim --phantom checker:32 --pes 17 --out "$O"
expect_error "bad trace name" "--trace" sim --phantom checker:32 --trace "$work/out/t.txt" --out "$O"
expect_error "bad stall probability" "--stall" sim --phantom checker:32 --stall 2 --out "$O"
expect_error "bad slice load" "--slice-load" sim --phantom checker:32 --slice-load twice --out "$O"
expect_error "eye inside" "inside the volume" sim --phantom checker:32 --eye 16,16,10 --out "$O"

finish
