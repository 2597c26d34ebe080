#!/usr/bin/env bash
# `erp sim`, the structural model, against the golden model and against bounds it cannot beat:
# - bit-exact: the frame equals `erp render --precision fixed` byte for byte for every P in
#   {1, 2, 3, 4, 8} with the eye beyond each of the six faces, the other factors (FIFO depth 1
#   and 2 under random stalls, both DRAM layouts, both bank modes, b2f and f2b, shading on and
#   off, the checker phantom and a crop of Colin27) spread over those runs;
# - each --inject-fault kind changes the frame (so the comparisons above can fail), on the
#   checker in both orders and on the Colin27 crop seen x-major, front to back, at P = 3;
# - frame cycles at least the slice-load and compute bounds computed here from the golden
#   model's per-slice sample counts;
# - every high-water mark within its capacity, the worst view filling the compositing buffer
#   and the column banks at least half, a capacity set too small refused;
# - links: no word between PEs but over the ring; an orbit uploads the volume once and an
#   x-major frame moves different DRAM bytes in the two layouts.
set -u
erp=$1
source "$(dirname "$0")/lib.sh"

source "$(dirname "$0")/scenes32.sh"

# golden NAME SCENE-ARGS: the golden frame's stats and image (once per scene).
golden() {
  [ -f "$work/$1.golden.json" ] && return 0
  # shellcheck disable=SC2086
  run_ok "$1: golden frame" "$erp" render $2 --precision fixed --stats "$work/$1.golden.json" \
    --out "$work/$1.golden.png"
}

# simulate NAME GOLDEN SCENE-ARGS SIM-ARGS: erp sim equals the golden frame, hash and bytes.
simulate() {
  local name=$1 g=$2 scene=$3 sim=$4
  # shellcheck disable=SC2086
  run_ok "$name: erp sim" "$erp" sim $scene $sim --report "$work/$name.json" --out "$work/$name.png" ||
    return 1
  same "$name: baseplane equals golden" "$(hash_of "$work/$name.json")" "$(hash_of "$work/$g.golden.json")"
  check "$name: image bytes equal golden" cmp -s "$work/$name.png" "$work/$g.golden.png"
  same "$name: samples equal golden" "$(json "$work/$name.json" frame.samples)" \
    "$(json "$work/$g.golden.json" samples.total)"
}

fifos=(1 2)
layouts=(linear bricked)
banks=(double single)
orders=(b2f f2b)
shadings=(phong none)
i=0
for pes in 1 2 3 4 8; do
  for entry in "${eyes[@]}"; do
    axis=${entry%%|*}
    eye=${entry#*|}
    order=${orders[$((i % 2))]}
    shading=${shadings[$(((i / 2) % 2))]}
    scene_name=checker
    scene=$checker
    # Colin27's crop on every fifth run, so it meets several P and axes.
    if [ $((i % 5)) -eq 4 ]; then scene_name=mri scene=$mri; fi
    g="$scene_name.$axis.$order.$shading"
    golden "$g" "$scene $eye --order $order --shading $shading"
    stall=""
    [ $((i % 3)) -ne 2 ] && stall="--stall 0.3 --seed $i"
    sim="--pes $pes --fifo-depth ${fifos[$((i % 2))]} $stall --dram-layout ${layouts[$(((i / 3) % 2))]}"
    sim="$sim --banks ${banks[$(((i / 5) % 2))]}"
    simulate "P=$pes $axis $scene_name $order $shading [$sim]" "$g" "$scene $eye --order $order --shading $shading" "$sim"
    [ "$(json "$work/P=$pes $axis $scene_name $order $shading [$sim].json" frames.0.major_axis)" = "$axis" ] ||
      { echo "FAIL P=$pes $axis: the view is not $axis-major"; failures=$((failures + 1)); }
    i=$((i + 1))
  done
done

# Each fault kind changes the frame; the same run without it is the golden frame (above).
paper="--phantom checker:64 --size 128x128"
golden paper "$paper"
for order in b2f f2b; do
  golden "paper.$order" "$paper --order $order"
  for fault in link bank owner; do
    run_ok "$fault fault, $order: erp sim" "$erp" sim $paper --order $order --pes 4 --inject-fault $fault \
      --report "$work/fault.$fault.$order.json" --out "$work/fault.png" || continue
    same "$fault fault, $order: it fired" "$(json "$work/fault.$fault.$order.json" fault.fired)" true
    check "$fault fault, $order: the frame changed" test -n "$(hash_of "$work/fault.$fault.$order.json")" -a \
      "$(hash_of "$work/fault.$fault.$order.json")" != "$(hash_of "$work/paper.$order.golden.json")"
  done
done

# ... and on real data, x-major and front to back at P = 3 (the owner fault's third PE), from both
# sides: a fault must reach the image whatever the view.
if [ -f "$ch2" ]; then
  for eye in 64,15.5,15.5 -32,15.5,15.5; do
    golden "mri.$eye" "$mri --eye $eye --order f2b"
    for fault in link bank owner; do
      run_ok "$fault fault, MRI x-major f2b from $eye: erp sim" "$erp" sim $mri --eye "$eye" \
        --order f2b --pes 3 --inject-fault $fault --report "$work/fault.json" \
        --out "$work/fault.png" || continue
      check "$fault fault, MRI from $eye: the frame changed" test -n "$(hash_of "$work/fault.json")" \
        -a "$(hash_of "$work/fault.json")" != "$(hash_of "$work/mri.$eye.golden.json")"
    done
  done
fi

# Lower bounds from the golden per-slice sample counts: a slice costs at least its load
# (Nx*Ny/W clocks) and its busiest PE's rays (at least ceil(samples/P) at II 1); double banks
# overlap the two, single banks cannot.
bounds() {
  python3 - "$1" "$2" "$3" <<'PY'
import json, math, sys
golden, report, banks = json.load(open(sys.argv[1])), json.load(open(sys.argv[2])), sys.argv[3]
P = report["design"]["pes"]; W = report["design"]["slice_path_voxels_per_clock"]
nx, ny = golden["plan"]["render_dims"][:2]
load = math.ceil(nx * ny / W)
total = 0
for s in golden["samples"]["per_slice"]:
    compute = math.ceil(s["samples"] / P)
    total += max(load, compute) if banks == "double" else load + compute
cycles = report["frame"]["cycles"]
print(f"    {banks} banks, P={P}, W={W}: {cycles} cycles >= bound {total}")
sys.exit(0 if cycles >= total > 0 else 1)
PY
}
# One PE and one voxel per clock: no links, load and compute alike, so the bounds are tight
# (a single-bank frame that overlapped the two would fall below its bound).
for spec in "1 1 single" "1 1 double" "8 8 double" "8 2 double" "4 4 single" "2 16 single"; do
  read -r pes w b <<<"$spec"
  run_ok "bound P=$pes W=$w $b: erp sim" "$erp" sim $paper --pes $pes --slice-path $w --banks $b \
    --report "$work/bound.json" --out "$work/bound.png" &&
    check "bound P=$pes W=$w $b: cycles >= the slice-load and compute bound" bounds \
      "$work/paper.golden.json" "$work/bound.json" $b
done

# The timing model's figures do not drift unnoticed: the 64^3 paper view at P = 4 as measured
# when this was written (a deliberate change of the model updates it; the last one took the
# slice barrier's and the resample lane's clocks, the register load and the row-by-row sending
# of migrating columns from the RTL array, and let a link's words fill the gaps other
# messages leave, as the RTL's links pass words through), and more PEs take fewer cycles; the
# RTL array itself holds erp sim within 1% (tests/cli_cosim_array.sh).
run_ok "timing: erp sim P=4" "$erp" sim $paper --pes 4 --report "$work/timing.4.json" --out "$work/timing.png"
check "timing: P=4 within 1% of 205,361 cycles" python3 -c "
import json, sys
c = json.load(open(sys.argv[1]))['frame']['cycles']
print('    ', c, 'cycles')
sys.exit(0 if abs(c - 205361) <= 0.01 * 205361 else 1)" "$work/timing.4.json"
for pes in 1 2; do
  run_ok "timing: erp sim P=$pes" "$erp" sim $paper --pes $pes --report "$work/timing.$pes.json" --out "$work/timing.png"
done
check "timing: P=1 > P=2 > P=4 cycles" test "$(json "$work/timing.1.json" frame.cycles)" -gt \
  "$(json "$work/timing.2.json" frame.cycles)" -a "$(json "$work/timing.2.json" frame.cycles)" -gt \
  "$(json "$work/timing.4.json" frame.cycles)"

# Capacities: within them everywhere above; the worst view (the eye off a corner, front to
# back) fills the compositing buffer and the column banks at least half.
for f in "$work"/P=*.json; do
  check "$(basename "$f" .json): every high-water mark within its capacity" python3 -c "
import json, sys
r = json.load(open(sys.argv[1]))
m, p = r['memory'], r['pes']
# The ring's deliveries wait in each PE's mailbox: some held once there is a neighbour.
held = p['mailbox_high_water']
ok = m and all(0 <= s['high_water_bits'] <= s['bits_each'] for s in m.values())
ok = ok and all(0 <= h <= p['mailbox_capacity'] for h in held) and (len(held) == 1 or max(held) > 0)
sys.exit(0 if ok else 1)" "$f"
done
run_ok "worst view: erp sim" "$erp" sim --phantom checker:64 --size 64x64 --eye -10,-10,-2 --order f2b \
  --pes 4 --report "$work/worst.json" --out "$work/worst.png"
for s in compositing_buffer column_banks; do
  check "worst view: $s at least half full" python3 -c "
import json, sys
s = json.load(open(sys.argv[1]))['memory'][sys.argv[2]]
print('    ', sys.argv[2], s['high_water_bits'], 'of', s['bits_each'], 'bits')
sys.exit(0 if 2 * s['high_water_bits'] >= s['bits_each'] > 0 else 1)" "$work/worst.json" $s
done
# The slice store's slots, counted as slice_store.sv holds them (right neighbour columns: 3), are
# all in use on a shaded frame: a model with fewer slots than its capacity counts fails here.
for s in column_banks neighbour_columns gradient_planes neighbour_gradients; do
  check "worst view: every $s slot used" python3 -c "
import json, sys
s = json.load(open(sys.argv[1]))['memory'][sys.argv[2]]
sys.exit(0 if s['high_water_bits'] == s['bits_each'] > 0 else 1)" "$work/worst.json" $s
done
O="$work/out/image.png"
expect_error "a compositing buffer set too small" "compositing_buffer needs [0-9]+ bits; its capacity is 1000" \
  sim --phantom checker:32 --pes 2 --capacity compositing_buffer=1000 --out "$O" --report "$work/out/r.json"
expect_error "a window beyond the buffer's envelope" "ray window of" \
  sim --phantom checker:64 --method over --eye 31.5,31.5,-8 --out "$O"

# Links: nothing moves between PEs but over the ring.
for f in "$work"/P=*.json; do
  same "$(basename "$f" .json): no word off the ring" "$(json "$f" links.non_neighbour_words)" 0
done
check "a 127-degree view moves rays two PEs in a slice" test "$(json "$work/bound.json" links.max_hop)" -ge 1

# Orbit: 8 frames, one upload; the x-major frames move different DRAM bytes per layout.
orbit="--phantom checker:32 --size 64x64 --look-at 15.5,15.5,15.5 --eye 15.5,15.5,-20 --orbit 8 --pes 4"
for layout in linear bricked; do
  run_ok "orbit, $layout: erp sim" "$erp" sim $orbit --dram-layout $layout --report "$work/orbit.$layout.json" \
    --out "$work/orbit.png"
  same "orbit, $layout: 8 frames" "$(json "$work/orbit.$layout.json" summary.frames)" 8
  same "orbit, $layout: the volume uploaded once" "$(json "$work/orbit.$layout.json" summary.volume_uploads)" 1
  check "orbit, $layout: an image per frame" test -s "$work/orbit_007.png"
done
same "orbit: frame 2 is x-major" "$(json "$work/orbit.linear.json" frames.2.major_axis)" "-x"
check "orbit: an x-major frame's DRAM bytes differ between the layouts" test \
  "$(json "$work/orbit.linear.json" frames.2.dram_bytes)" -gt "$(json "$work/orbit.bricked.json" frames.2.dram_bytes)"
golden orbit0 "--phantom checker:32 --size 64x64 --look-at 15.5,15.5,15.5 --eye 15.5,15.5,-20"
same "orbit: frame 0 equals the golden frame of its view" "$(json "$work/orbit.linear.json" frames.0.content_hash.baseplane_fnv1a64)" \
  "$(hash_of "$work/orbit0.golden.json")"

# Elevations: the orbit again with the eye raised; DRAM by major axis adds up over the frames.
elevated="--phantom checker:32 --size 64x64 --look-at 15.5,15.5,15.5 --eye 15.5,15.5,-20 --pes 4"
if run_ok "orbit at elevations 0 and 60: erp sim" "$erp" sim $elevated --orbit 4 --elevations 0,60 \
  --dram-layout bricked --report "$work/elev.json" --out "$work/elev.png"; then
  same "elevations: 4 azimuths x 2 elevations" "$(json "$work/elev.json" summary.frames)" 8
  same "elevations: at 60 degrees the eye is above (-y): y-major" \
    "$(json "$work/elev.json" frames.4.major_axis)" "+y"
  check "elevations: at 60 degrees the eye keeps its distance, raised towards up" python3 -c "
import json, math
f = json.load(open('$work/elev.json'))['frames']
e, c = f[4]['eye'], 15.5
d = math.dist(e, [c, c, c])
raise SystemExit(0 if abs(d - 35.5) < 1e-6 and abs((c - e[1]) / d - math.sin(math.radians(60))) < 1e-9
                 else 1)"
  check "DRAM by major axis: each axis's frames, bytes and burst efficiency from its frames" \
    python3 -c "
import json
r = json.load(open('$work/elev.json'))
frames, axes = r['frames'], r['dram']['by_major_axis']
ok = sum(a['frames'] for a in axes.values()) == len(frames) and '+y' in axes and '+z' in axes
for name, a in axes.items():
    mine = [f for f in frames if f['major_axis'] == name]
    moved = sum(f['dram_bytes'] for f in mine)
    needed = sum(f['dram_bytes'] - f['overfetch_bytes'] for f in mine)
    ok = ok and a['frames'] == len(mine) and a['bytes_per_frame'] == moved // len(mine)
    ok = ok and a['worst_bytes_per_frame'] == max(f['dram_bytes'] for f in mine)
    ok = ok and abs(a['burst_efficiency'] - needed / moved) < 1e-12 and 0 < a['burst_efficiency'] <= 1
raise SystemExit(0 if ok else 1)"
fi
expect_error "elevation of 90 degrees" "--elevations: 90" sim $orbit --elevations 0,90 --out "$O"

run_ok "VCD trace: erp sim" "$erp" sim --phantom checker:32 --size 64x64 --pes 2 --trace "$work/t.vcd" --out "$work/t.png"
check "VCD trace holds the slice and samples" bash -c "grep -q ' slice ' '$work/t.vcd' && grep -q ' samples ' '$work/t.vcd'"

expect_error "no PEs" "--pes" sim --phantom checker:32 --pes 0 --out "$O"
expect_error "too many PEs" "--pes" sim --phantom checker:32 --pes 33 --out "$O"
expect_error "bad trace name" "--trace" sim --phantom checker:32 --trace "$work/out/t.txt" --out "$O"
expect_error "bad stall probability" "--stall" sim --phantom checker:32 --stall 2 --out "$O"
expect_error "bad layout" "--dram-layout" sim --phantom checker:32 --dram-layout spiral --out "$O"
expect_error "bad banks" "--banks" sim --phantom checker:32 --banks triple --out "$O"
expect_error "bad slice path" "--slice-path" sim --phantom checker:32 --slice-path 0 --out "$O"
expect_error "bad fault" "--inject-fault" sim --phantom checker:32 --inject-fault gremlin --out "$O"
expect_error "link fault on one PE" "needs at least 2 PEs" sim --phantom checker:32 --pes 1 --inject-fault link --out "$O"
expect_error "owner fault on two PEs" "needs at least 3 PEs" sim --phantom checker:32 --pes 2 --inject-fault owner --out "$O"
expect_error "bad orbit" "--orbit" sim --phantom checker:32 --orbit 0 --out "$O"
expect_error "bad capacity" "--capacity" sim --phantom checker:32 --capacity banks --out "$O"
expect_error "unknown structure" "no structure" sim --phantom checker:32 --capacity bogus=5 --out "$O"
expect_error "eye inside" "inside the volume" sim --phantom checker:32 --eye 16,16,10 --out "$O"

finish
