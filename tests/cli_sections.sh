#!/usr/bin/env bash
# Sections in `erp sim`: the baseplane cut into S strips, each through the whole depth.
# - bit-exact: a sectioned frame equals `erp render --precision fixed` byte for byte for S in
#   {1, 2, 3, 5, 8} (strips that do not divide the window evenly included), with the eye beyond
#   each face, both orders, P in {1, 3, 4}, both DRAM layouts, the checker and a Colin27 crop;
#   a bank fault in a sectioned frame changes it (so those comparisons can fail);
# - capacity: memory and high-water marks never rise as S grows and fall by S = 16; S = 1 is the
#   unsectioned design (memory, cycles and DRAM bytes);
# - --sections auto takes the fewest strips that fit --sram-budget-mbit; bad values refused.
set -u
erp=$1
source "$(dirname "$0")/lib.sh"

source "$(dirname "$0")/scenes32.sh"

sections=(2 3 5 8 1 3)
orders=(b2f f2b)
pes_list=(3 4 1)
layouts=(linear bricked)
for i in $(seq 0 11); do
  entry=${eyes[$((i % 6))]}
  axis=${entry%%|*}
  eye=${entry#*|}
  order=${orders[$((i % 2))]}
  s=${sections[$((i % 6))]}
  pes=${pes_list[$((i % 3))]}
  layout=${layouts[$(((i / 2) % 2))]}
  scene_name=checker scene=$checker
  if [ $((i % 4)) -eq 3 ]; then scene_name=mri scene=$mri; fi
  g="$work/$scene_name.$axis.$order"
  if [ ! -f "$g.json" ]; then
    # shellcheck disable=SC2086
    run_ok "$scene_name $axis $order: golden frame" "$erp" render $scene $eye --order $order \
      --precision fixed --stats "$g.json" --out "$g.png"
  fi
  name="S=$s P=$pes $axis $scene_name $order $layout"
  out="$work/$i"
  # shellcheck disable=SC2086
  run_ok "$name: erp sim" "$erp" sim $scene $eye --order $order --sections $s --pes $pes \
    --dram-layout $layout --report "$out.json" --out "$out.png" || continue
  same "$name: baseplane equals golden" "$(hash_of "$out.json")" "$(hash_of "$g.json")"
  check "$name: image bytes equal golden" cmp -s "$out.png" "$g.png"
  same "$name: strips" "$(json "$out.json" frames.0.strips)" "$s"
  same "$name: $axis-major" "$(json "$out.json" frames.0.major_axis)" "$axis"
  # A strip samples its halo again: never fewer samples than the golden frame's.
  check "$name: samples at least golden's" test "$(json "$out.json" frame.samples)" -ge \
    "$(json "$g.json" samples.total)"
done

# A fault in a sectioned frame reaches the image.
# shellcheck disable=SC2086
run_ok "S=3 bank fault" "$erp" sim $checker ${eyes[0]#*|} --sections 3 --pes 3 \
  --inject-fault bank --report "$work/fault.json" --out "$work/fault.png"
check "S=3 bank fault changes the frame" test "$(hash_of "$work/fault.json")" != \
  "$(hash_of "$work/checker.+z.b2f.json")"

# Capacity: the 64^3 paper view at P = 4, unsectioned and in 2, 4 and 16 strips.
paper="--phantom checker:64 --pes 4"
# shellcheck disable=SC2086
run_ok "unsectioned" "$erp" sim $paper --report "$work/plain.json" --out "$work/plain.png"
for s in 1 2 4 16; do
  # shellcheck disable=SC2086
  run_ok "paper view, S=$s" "$erp" sim $paper --sections $s --report "$work/p$s.json" \
    --out "$work/p$s.png"
  same "paper view, S=$s: baseplane equals unsectioned" "$(hash_of "$work/p$s.json")" \
    "$(hash_of "$work/plain.json")"
done
for key in memory frame.cycles dram.bytes_per_frame; do
  same "S=1 $key equals the unsectioned design's" "$(json "$work/p1.json" $key)" \
    "$(json "$work/plain.json" $key)"
done
falls() {
  python3 - "$@" <<'PY'
import json, sys
field, files = sys.argv[1], sys.argv[2:]
for structure in ("compositing_buffer", "column_banks", "neighbour_columns", "gradient_planes"):
    values = [json.load(open(f))["memory"][structure][field] for f in files]
    # Never more with more strips, and less at S = 16 than whole (at 64^3 two strips' envelope,
    # twice a share and the halo, is still the whole window).
    if not all(b <= a for a, b in zip(values, values[1:])) or not values[-1] < values[0]:
        sys.exit(f"{structure} {field}: {values}")
PY
}
check "capacities fall as S grows" falls bits_total "$work/p1.json" "$work/p2.json" \
  "$work/p4.json" "$work/p16.json"
check "high-water marks fall as S grows" falls high_water_bits "$work/p1.json" "$work/p2.json" \
  "$work/p4.json" "$work/p16.json"

# auto: the fewest strips whose memory fits. Between S = 2's and S = 4's totals, auto takes 3
# or 4, and the one before it does not fit.
total() { python3 -c "import json,sys; print(sum(m['bits_total'] for m in json.load(open(sys.argv[1]))['memory'].values()))" "$1"; }
budget=$(python3 -c "print(($(total "$work/p2.json") + $(total "$work/p4.json")) / 2e6)")
# shellcheck disable=SC2086
run_ok "auto within $budget Mbit" "$erp" sim $paper --sections auto --sram-budget-mbit "$budget" \
  --report "$work/auto.json" --out "$work/auto.png"
picked=$(json "$work/auto.json" design.sections)
check "auto fits the budget" python3 -c "import sys; sys.exit(not $(total "$work/auto.json") <= $budget * 1e6)"
# shellcheck disable=SC2086
run_ok "one strip fewer than auto's" "$erp" sim $paper --sections $((picked - 1)) \
  --report "$work/fewer.json" --out "$work/fewer.png"
check "one strip fewer does not fit" python3 -c "import sys; sys.exit(not $(total "$work/fewer.json") > $budget * 1e6)"

expect_error "--sections 0" "--sections '0'" sim --phantom checker:32 --sections 0 --out "$work/out/x.png"
expect_error "--sections 65" "--sections '65'" sim --phantom checker:32 --sections 65 --out "$work/out/x.png"
expect_error "--sections abc" "--sections 'abc'" sim --phantom checker:32 --sections abc --out "$work/out/x.png"
expect_error "--sections auto, budget too small" "budget" sim --phantom checker:32 --sections auto \
  --sram-budget-mbit 0.01 --out "$work/out/x.png"
expect_error "--sram-budget-mbit -1" "sram-budget-mbit" sim --phantom checker:32 \
  --sram-budget-mbit -1 --out "$work/out/x.png"
finish
