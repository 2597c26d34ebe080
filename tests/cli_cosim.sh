#!/usr/bin/env bash
# `erp cosim` against the golden model: with every kernel as Verilated RTL, and with each one
# alone, the frame is the golden frame byte for byte (checker 32^3 and a 32^3 crop of the
# Colin27 MRI, 1 and 2 PEs), also under random back-pressure on every RTL stream pin; each RTL
# stage's cycles equal the TLM estimate; bad options are refused.
set -u
erp=$1
source "$(dirname "$0")/lib.sh"

# Every stage the report marks "rtl" takes exactly the cycles of its TLM estimate (the README
# says "to the cycle"), and there is at least one.
calibrated() {
  python3 - "$1" "$2" <<'PY'
import json, sys
report = json.load(open(sys.argv[1]))
stages = {k: v for k, v in report["stages"].items() if isinstance(v, dict) and v["model"] == "rtl"}
wanted = sys.argv[2].split(",") if sys.argv[2] != "all" else \
    ["stepper", "sampler", "shader", "compositor", "resampler"]
ok = sorted(stages) == sorted(wanted) and report["rtl"]["total"]["cycles"] > 0
for name, s in stages.items():
    if s["tlm_estimate_cycles"] == 0 and s["cycles"] == 0:
        continue
    print(f"    {name}: RTL {s['cycles']} cycles, TLM {s['tlm_estimate_cycles']}")
    ok = ok and s["bursts"] > 0 and s["cycles"] == s["tlm_estimate_cycles"]
sys.exit(0 if ok else 1)
PY
}

ch2=/usr/share/mricron/templates/ch2.nii.gz
scenes=(
  "checker|--phantom checker:32 --size 64x64"
  "mri|--volume $ch2 --crop 74,92,74,32,32,32 --eye 15.5,15.5,-10 --size 64x64"
)
for entry in "${scenes[@]}"; do
  name=${entry%%|*}
  args=${entry#*|}
  # shellcheck disable=SC2086
  run_ok "$name: golden frame" "$erp" render $args --precision fixed --stats "$work/$name.golden.json" \
    --out "$work/$name.golden.png"
  golden=$(hash_of "$work/$name.golden.json")
  for pes in 1 2; do
    for rtl in all stepper sampler shader compositor resampler; do
      run="$name.$pes.$rtl"
      # shellcheck disable=SC2086
      run_ok "$name, $pes PE(s), RTL $rtl: erp cosim" "$erp" cosim --rtl $rtl $args --pes $pes \
        --report "$work/$run.json" --out "$work/$run.png"
      same "$name, $pes PE(s), RTL $rtl: baseplane equals golden" "$(hash_of "$work/$run.json")" "$golden"
      check "$name, $pes PE(s), RTL $rtl: image bytes equal golden" cmp -s "$work/$run.png" "$work/$name.golden.png"
      check "$name, $pes PE(s), RTL $rtl: cycles equal the TLM estimate" calibrated "$work/$run.json" $rtl
    done
  done
done

# Random back-pressure on every RTL stream pin: the same bytes, and the stalls cost cycles.
for entry in "${scenes[@]}"; do
  name=${entry%%|*}
  args=${entry#*|}
  # shellcheck disable=SC2086
  run_ok "$name, pins at 30%: erp cosim" "$erp" cosim --rtl all $args --pes 2 --pin-rate 0.3 --seed 5 \
    --report "$work/$name.paced.json" --out "$work/$name.paced.png"
  same "$name, pins at 30%: baseplane equals golden" "$(hash_of "$work/$name.paced.json")" "$(hash_of "$work/$name.golden.json")"
  check "$name, pins at 30%: image bytes equal golden" cmp -s "$work/$name.paced.png" "$work/$name.golden.png"
  check "$name, pins at 30%: the stalls cost cycles" python3 -c "
import json, sys
s = json.load(open(sys.argv[1]))['stages']
sys.exit(0 if all(s[k]['cycles'] > 2 * s[k]['tlm_estimate_cycles'] for k in ('sampler', 'shader', 'compositor')) else 1)" "$work/$name.paced.json"
done

# Front to back (the compositor fed the other way round, the merges at the end), no shading,
# an odd PE count.
args="--phantom checker:32 --size 64x64 --order f2b --shading none"
# shellcheck disable=SC2086
run_ok "f2b, unshaded: golden frame" "$erp" render $args --precision fixed --stats "$work/f2b.golden.json" \
  --out "$work/f2b.golden.png"
# shellcheck disable=SC2086
run_ok "f2b, unshaded, 3 PEs: erp cosim" "$erp" cosim --rtl all $args --pes 3 --report "$work/f2b.json" --out "$work/f2b.png"
same "f2b, unshaded, 3 PEs: baseplane equals golden" "$(hash_of "$work/f2b.json")" "$(hash_of "$work/f2b.golden.json")"
check "f2b, unshaded, 3 PEs: cycles equal the TLM estimate" calibrated "$work/f2b.json" all

run_ok "--trace: erp cosim" "$erp" cosim --rtl compositor --phantom checker:16 --size 32x32 --pes 2 \
  --trace "$work/w.vcd" --out "$work/w.png"
check "--trace: the RTL compositors' pins in the VCD" grep -q "compositor1_beats_TVALID" "$work/w.vcd"

O="$work/out/image.png"
expect_error "unknown stage" "unknown stage 'blender'" cosim --rtl sampler,blender --phantom checker:32 --out "$O"
expect_error "pin rate out of range" "--pin-rate" cosim --rtl all --phantom checker:32 --pin-rate 0 --out "$O"
expect_error "no --rtl" "--rtl" cosim --phantom checker:32 --out "$O"
expect_error "widths the RTL was not built for" "built for alpha_bits" cosim --rtl all --phantom checker:32 --bits alpha_bits=8 --out "$O"
expect_error "slices wider than the sampler's banks" "holds slices up to 256" cosim --rtl sampler --phantom checker:300 --size 16x16 --out "$O"
expect_error "crop outside the volume" "--crop" cosim --rtl all --phantom checker:32 --crop 20,0,0,16,16,16 --out "$O"
expect_error "eye inside" "inside the volume" cosim --rtl all --phantom checker:32 --eye 16,16,10 --out "$O"

finish
