#!/usr/bin/env bash
# `erp estimate`:
# - its cycles, DRAM bytes and link words are erp sim's on three design points (a cube at
#   P = 4, a box under an explicit view at P = 3, W = 1 and the bricked layout, and P = 2 with
#   an hbm2 channel), and --check-sim finds the checker phantom's cycles equal to the
#   estimate's empty volume's;
# - every capacity holds its high-water mark on the paper view and the worst case, and the
#   worst case fills every structure at least half;
# - the compositor's area grows with the widths (alpha_bits=8,accum_bits=10 is smaller), a
#   repeated estimate reads the synthesis back from the cache, 200 MHz does not close in
#   osu018 where 50 MHz does, and --liberty osu035 gives a larger, slower compositor;
# - a three-point sweep writes its JSON and CSV;
# - --units memories lists every RTL memory with its words, width and ports (the compositing
#   buffer's six 1R1W memories, the column banks' 2R1W ones), prices each, and sums them; the
#   slice stores and shader tables declare the capacities' bits exactly, the bank at most a
#   window row more;
#   a dearer 2R1W cell in --sram-macros costs more; a kernel alone prices no memory;
# - bad design points: one line, exit 2, no file.
set -u
erp=$1
source "$(dirname "$0")/lib.sh"
cache="$work/cache"

# --- agreement with erp sim --------------------------------------------------------------------
points=(
  "cube-P4|--volume-size 64 --pes 4|--phantom checker:64 --pes 4"
  "box-P3-W1-bricked|--volume-size 48,40,36 --pes 3 --slice-path 1 --dram-layout bricked --eye 20,18,-30 --look-at 24,20,18 --fov 60|--phantom checker:48 --crop 0,0,0,48,40,36 --pes 3 --slice-path 1 --dram-layout bricked --eye 20,18,-30 --look-at 24,20,18 --fov 60"
  "cube-P2-hbm2|--volume-size 32 --pes 2 --dram hbm2 --fps 1000|--phantom checker:32 --pes 2 --fps 1000"
)
for point in "${points[@]}"; do
  IFS='|' read -r name est sim <<<"$point"
  # shellcheck disable=SC2086
  run_ok "$name: estimate" "$erp" estimate $est --units none --out "$work/$name.json" || continue
  # shellcheck disable=SC2086
  run_ok "$name: sim" "$erp" sim $sim --size 64x64 --out "$work/$name.png" \
    --report "$work/$name-sim.json" || continue
  # The same structural model runs underneath: equal, not only within the issue's 2%.
  same "$name: cycles" "$(json "$work/$name.json" frame.cycles)" \
    "$(json "$work/$name-sim.json" frame.cycles)"
  same "$name: bound" "$(json "$work/$name.json" frame.bound)" \
    "$(json "$work/$name-sim.json" frame.bound)"
  same "$name: DRAM bytes" "$(json "$work/$name.json" dram.bytes_per_frame)" \
    "$(json "$work/$name-sim.json" dram.bytes_per_frame)"
  same "$name: link words" "$(json "$work/$name.json" links.words_per_frame)" \
    "$(json "$work/$name-sim.json" links.words_per_frame)"
  same "$name: non-neighbour words" "$(json "$work/$name.json" links.non_neighbour_words)" 0
done
# Link words by kind: they add up to the links' words, and every voxel crosses to both
# neighbours once (x - 1 and x + 1) and its gradient to the left one once.
by_kind() { python3 -c "
import json; l = json.load(open('$1'))['links']
print(sum(l['words_per_frame']) == sum(l['words_per_frame_by_kind'].values()),
      l['words_per_frame_by_kind']['$2'])"; }
same "cube-P4: words by kind add up, neighbour voxels 2 x 64^3" \
  "$(by_kind "$work/cube-P4.json" neighbour_voxels)" "True $((2 * 64 * 64 * 64))"
same "cube-P4: gradients 64^3" "$(by_kind "$work/cube-P4.json" gradients)" "True $((64 * 64 * 64))"
check "cube-P4: migrations and merge taps cross the links" python3 -c "
import json; k = json.load(open('$work/cube-P4.json'))['links']['words_per_frame_by_kind']
raise SystemExit(0 if k['migration'] > 0 and k['merge_taps'] > 0 and k['split_taps'] == 0 else 1)"
same "hbm2: 16 B x 2000 MT/s" "$(json "$work/cube-P2-hbm2.json" design.dram.type)" \
  "16 B x 2000 MT/s"
# The channels 1000 frames/s needs, from the frame's bytes and one channel's sustained rate.
want=$(python3 -c "
import json, math
r = json.load(open('$work/cube-P2-hbm2.json'))
per_channel = r['design']['dram']['sustained_gbytes_per_s'] * 1e9 / r['design']['dram']['channels']
print(max(1, math.ceil(r['dram']['bytes_per_frame'] * 1000 / per_channel)))")
same "hbm2: channels needed at 1000 frames/s" "$(json "$work/cube-P2-hbm2.json" dram.channels_needed)" "$want"

run_ok "check-sim" "$erp" estimate --volume-size 48 --pes 2 --units none --check-sim \
  --out "$work/check.json" &&
  same "check-sim: the checker phantom's cycles are the estimate's" \
    "$(json "$work/check.json" check_sim.cycles)" "$(json "$work/check.json" frame.cycles)"

# Beyond the 2^30 voxels the model holds: the capacities, and no cycles.
if run_ok "2048^3: memory only" "$erp" estimate --volume-size 2048 --pes 16 --units none \
  --out "$work/big.json"; then
  same "2048^3: not simulated, said so" "$(json "$work/big.json" frame)" "None"
  check "2048^3: the reason given" grep -q "2^30 voxels" "$work/big.json"
  same "2048^3: column banks, three slices of 2048 x 128 columns of 12 bits" \
    "$(json "$work/big.json" memory.column_banks.bits_each)" "$((3 * 128 * 2048 * 12))"
fi

# --- capacities against high-water marks -------------------------------------------------------
capacity_check() {  # FILE MODE: every capacity holds its mark; MODE half: each also >= 1/2
  python3 - "$1" "$2" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
bad = []
for name, m in r["memory"].items():
    if m["high_water_bits"] > m["bits_each"]:
        bad.append(f"{name} {m['high_water_bits']} > {m['bits_each']}")
    if sys.argv[2] == "half" and 2 * m["high_water_bits"] < m["bits_each"]:
        bad.append(f"{name} {m['high_water_bits']} below half of {m['bits_each']}")
if bad:
    print("; ".join(bad))
sys.exit(1 if bad else 0)
PY
}
run_ok "paper view" "$erp" estimate --volume-size 64 --pes 4 --units none --out "$work/paper.json" &&
  check "paper view: capacities hold the high-water marks" capacity_check "$work/paper.json" all
run_ok "worst case" "$erp" estimate --volume-size 64 --pes 4 --units none --view worst-case \
  --out "$work/worst.json" && {
  check "worst case: capacities hold the marks, every structure at least half full" \
    capacity_check "$work/worst.json" half
  check "worst case: at least the paper view's cycles" test "$(json "$work/worst.json" frame.cycles)" \
    -ge "$(json "$work/paper.json" frame.cycles)"
}

# --- area and clock (the compositor only: a PE's first synthesis takes many minutes) -----------
run_ok "compositor at the default widths" "$erp" estimate --volume-size 32 --pes 1 \
  --units compositor --cache-dir "$cache" --out "$work/wide.json" &&
  run_ok "compositor, alpha 8 and accum 10 bits" "$erp" estimate --volume-size 32 --pes 1 \
    --units compositor --bits alpha_bits=8,accum_bits=10 --cache-dir "$cache" \
    --out "$work/narrow.json" && {
  wide=$(json "$work/wide.json" area.kernels.compositor.logic_um2)
  narrow=$(json "$work/narrow.json" area.kernels.compositor.logic_um2)
  check "narrower widths, smaller compositor ($narrow < $wide um^2)" \
    awk -v n="$narrow" -v w="$wide" 'BEGIN { exit !(n > 0 && n < w) }'
  check "compositor: a real netlist (over 1000 cells, over 100 flip-flops)" awk \
    -v c="$(json "$work/wide.json" area.kernels.compositor.cells)" \
    -v f="$(json "$work/wide.json" area.kernels.compositor.flip_flops)" \
    'BEGIN { exit !(c > 1000 && f > 100) }'
  same "200 MHz does not close in osu018" "$(json "$work/wide.json" clock.closes)" false
  check "the report says what would close it" grep -q "faster library" "$work/wide.json"
  # The slowest paths are named by RTL registers the compositor has.
  check "the advice names the path's registers" python3 -c "
import json, sys; c = json.load(open('$work/wide.json'))['clock']
sys.exit(not ('path from ' + c['critical_from'] + ' to ' + c['critical_to']) in c['to_close'])"
  check "every listed path runs between registers of compositor.sv" python3 -c "
import json, re, sys
paths = json.load(open('$work/wide.json'))['area']['kernels']['compositor']['worst_paths']
rtl = open('$here/../hls/rtl/compositor.sv').read()
names = {re.split(r'[\[.]', p[e])[0] for p in paths for e in ('from', 'to')}
print(sorted(names))
sys.exit(len(paths) < 3 or any(re.search(r'\b' + n + r'\b', rtl) is None for n in names))"
  same "single-port SRAM area: the capacities' bits times the density" "$(python3 -c "
import json; r = json.load(open('$work/wide.json'))
bits = sum(m['bits_total'] for m in r['memory'].values())
a = r['area']
print(abs(a['sram_um2_capacities_single_port'] - bits * a['sram_um2_per_bit']) < 1e-6 * bits)")" True
  same "a kernel alone prices no memory of the array" "$(json "$work/wide.json" area.sram_um2)" None
}
if run_ok "again, from the cache, at 50 MHz" "$erp" estimate --volume-size 32 --pes 1 \
  --units compositor --clock-mhz 50 --cache-dir "$cache" --out "$work/slow.json"; then
  same "the synthesis came from the cache" "$(json "$work/slow.json" area.kernels.compositor.cached)" true
  same "same area from the cache" "$(json "$work/slow.json" area.kernels.compositor.logic_um2)" \
    "$(json "$work/wide.json" area.kernels.compositor.logic_um2)"
  same "50 MHz closes" "$(json "$work/slow.json" clock.closes)" true
  check "fmax the same at either clock (within 1%)" awk \
    -v a="$(json "$work/slow.json" clock.fmax_mhz)" -v b="$(json "$work/wide.json" clock.fmax_mhz)" \
    'BEGIN { d = a - b; if (d < 0) d = -d; exit !(a > 50 && a < 200 && d <= 0.01 * b) }'
fi

# --liberty: the same compositor in another real library, osu035 (0.35 um, Debian's
# qflow-tech-osu035), is a new synthesis, larger and slower: about (0.35 / 0.18)^2 the area.
osu035=/usr/share/qflow/tech/osu035/osu035_stdcells.lib
if run_ok "compositor in osu035" "$erp" estimate --volume-size 32 --pes 1 --units compositor \
  --liberty "$osu035" --cache-dir "$cache" --out "$work/osu035.json"; then
  same "osu035: a synthesis of its own" "$(json "$work/osu035.json" area.kernels.compositor.cached)" false
  same "osu035: the report names the library" "$(json "$work/osu035.json" area.liberty)" "$osu035"
  check "osu035: 3 to 5 times osu018's area" awk \
    -v a="$(json "$work/osu035.json" area.kernels.compositor.logic_um2)" \
    -v b="$(json "$work/wide.json" area.kernels.compositor.logic_um2)" \
    'BEGIN { print a / b; exit !(a > 3 * b && a < 5 * b) }'
  check "osu035: a lower fmax" awk -v a="$(json "$work/osu035.json" clock.fmax_mhz)" \
    -v b="$(json "$work/wide.json" clock.fmax_mhz)" 'BEGIN { print a, b; exit !(a > 0 && a < b) }'
fi

# The sampler's bank is a memory: its pins are timed by constraints/sram_timing.lib, so an SRAM
# 2 ns slower to read (--sram-timing) lengthens the sampler's critical path, through the bank,
# by 2 ns, and reruns only OpenSTA.
sed 's/values ("2.5")/values ("4.5")/' "$here/../constraints/sram_timing.lib" > "$work/slow_sram.lib"
if run_ok "sampler" "$erp" estimate --volume-size 64 --pes 2 --units sampler --cache-dir "$cache" \
  --out "$work/sampler.json" &&
  run_ok "sampler with a slower SRAM" "$erp" estimate --volume-size 64 --pes 2 --units sampler \
    --cache-dir "$cache" --sram-timing "$work/slow_sram.lib" --out "$work/sampler_slow.json"; then
  check "sampler: one memory, left a macro" test "$(json "$work/sampler.json" area.kernels.sampler.memories)" -ge 1
  same "the slower SRAM reuses the synthesis" "$(json "$work/sampler_slow.json" area.kernels.sampler.cached)" true
  check "a 2 ns slower SRAM read, a 2 ns longer critical path" awk \
    -v a="$(json "$work/sampler.json" clock.critical_path_ns)" \
    -v b="$(json "$work/sampler_slow.json" clock.critical_path_ns)" \
    'BEGIN { d = b - a; print a, b; exit !(d > 1.95 && d < 2.05) }'
fi

# --- a sweep -----------------------------------------------------------------------------------
if run_ok "sweep pes=1,2,4" "$erp" estimate --volume-size 32 --units none --sweep pes=1,2,4 \
  --out "$work/sweep.json" --csv "$work/sweep.csv"; then
  same "sweep: three points" "$(python3 -c "import json; print(len(json.load(open('$work/sweep.json'))['points']))")" 3
  same "sweep: a header and three rows" "$(wc -l <"$work/sweep.csv")" 4
  same "sweep: the rows' P" "$(cut -d, -f4 "$work/sweep.csv" | tail -n 3 | tr '\n' ' ')" "1 2 4 "
  check "sweep: more PEs, fewer cycles" python3 -c "
import json; c = [p['frame']['cycles'] for p in json.load(open('$work/sweep.json'))['points']]
raise SystemExit(0 if c[0] > c[1] > c[2] else 1)"
fi

# The smallest P for 1500 frames/s at the compositor's fmax, against the P = 1..4 cycles of a sweep.
if run_ok "sweep pes=1,2,3,4 at 32^3" "$erp" estimate --volume-size 32 --units none \
  --sweep pes=1,2,3,4 --out "$work/sweep4.json" &&
  run_ok "smallest P for 1500 frames/s" "$erp" estimate --volume-size 32 --pes 4 --fps 1500 \
    --units compositor --cache-dir "$cache" --out "$work/min.json"; then
  want=$(python3 -c "
import json
fmax = json.load(open('$work/min.json'))['clock']['fmax_mhz']
c = [p['frame']['cycles'] for p in json.load(open('$work/sweep4.json'))['points']]
print(next(p + 1 for p in range(4) if fmax * 1e6 / c[p] >= 1500))")
  same "smallest P for 1500 frames/s at fmax" "$(json "$work/min.json" clock.min_pes_for_target)" "$want"
fi

# --- the summary page ---------------------------------------------------------------------------
P="$work/page"
if run_ok "page of a four-point sweep" "$erp" estimate --volume-size 32 --units compositor \
  --cache-dir "$cache" --sweep volume=32,48 pes=1,2 --out "$work/page.json" --html "$P"; then
  check "index.html written, no partial folder left" bash -c "test -s '$P/index.html' && ! test -e '$P.partial'"
  check "every file the page names exists; the P and volume plots and the comparison are there" python3 -c "
import os, re, sys
page = open(sys.argv[1] + '/index.html').read()
names = re.findall(r'(?:src|href)=\"([^\"]+)\"', page)
assert len(names) >= 5, names
for n in names:
    assert os.path.getsize(os.path.join(sys.argv[1], n)) > 0, n
for plot in ('fps_vs_pes.png', 'memory_vs_volume.png', 'dram_vs_fps.png'):
    assert plot in names, plot
with open(os.path.join(sys.argv[1], 'fps_vs_pes.png'), 'rb') as f:
    assert f.read(8) == b'\x89PNG\r\n\x1a\n'
assert 'VolumePro 500' in page and 'EM-Cube' in page
assert 'Where the clock goes' in page and re.search(r's1_product(\\[\\d+\\])* &rarr;', page)
assert page.count('<tr>') >= 4 + 1 + 15 + 8, page.count('<tr>')
" "$P"
  page_screenshot "estimate page" "$P/index.html"
  # With the PE synthesised (16 minutes here, so not in this test), the area plot draws the
  # logic and SRAM beside their total: the plot script on the page's rows, given logic figures.
  area_parts_plot() {
    mkdir -p "$work/area" || return 1
    python3 - "$P/estimate.csv" "$work/area/estimate.csv" <<'PY' || return 1
import csv, sys
rows = [r for r in csv.DictReader(open(sys.argv[1])) if r['volume_x'] == '32']
for r in rows:
    r['logic_um2'] = str(1e6 * float(r['pes']))
    r['sram_um2'] = r['sram_um2'] or str(2e6 * float(r['pes']))  # no memories priced: made up too
    r['total_um2'] = str(float(r['sram_um2']) + float(r['logic_um2']))
with open(sys.argv[2], 'w', newline='') as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0]))
    w.writeheader()
    w.writerows(rows)
PY
    /usr/bin/python3 "$(dirname "$0")/../scripts/estimate_plots.py" "$work/area" || return 1
    python3 - "$work/area" <<'PY'
import json, sys
drawn = {d['name'] for d in json.load(open(sys.argv[1] + '/plots.json'))['drawn']}
assert 'area_vs_pes' in drawn, drawn
assert open(sys.argv[1] + '/area_vs_pes.png', 'rb').read(8) == b'\x89PNG\r\n\x1a\n'
PY
  }
  check "area against P with synthesised logic: its parts drawn" area_parts_plot
fi

# --- memories as the RTL declares them, priced by port -------------------------------------------
if run_ok "RTL memories at 32^3, P = 2" "$erp" estimate --volume-size 32 --pes 2 --units memories \
  --cache-dir "$cache" --out "$work/mem.json"; then
  check "every RTL memory listed with its ports, priced, summed" python3 - "$work/mem.json" <<'PY'
import json, sys
a = json.load(open(sys.argv[1]))["area"]
mems = a["memories"]
assert all(m["bits"] == m["words"] * m["width"] for m in mems)
assert abs(sum(m["um2_each"] * m["instances"] for m in mems) - a["sram_um2"]) < 1e-6 * a["sram_um2"]
assert sum(m["bits"] * m["instances"] for m in mems) == a["sram_bits_rtl"]
bank = [m for m in mems if m["structure"] == "compositing_buffer"]
# ray_bank.sv: six memories, a read and a write port each, 2 PEs.
assert len(bank) == 6 and all(m["instances"] == 2 and m["read_ports"] == 1 and
                              m["write_ports"] == 1 and m["macro"] == "1R1W" for m in bank), bank
own = [m for m in mems if m["structure"] == "column_banks"]
assert own and all(m["read_ports"] == 2 and m["macro"] == "2R1W" for m in own), own
assert a["logic_um2"] is None and "partial" in a
# The slice stores and the shader's tables declare the capacities' bits exactly. The bank holds
# the whole window in every PE, as ray_bank.sv addresses it (MAX_WINDOW = ceil(2.5 * 32) + 4 =
# 84, MAX_RAYS = 84 x 84): six memories of two windows of (MAX_RAYS + 5) / 6 + MAX_WINDOW words
# of 80 bits, in each of 2 PEs; more than the capacities, which count the columns a PE owns.
by = a["rtl_memory_by_structure"]
for s in ("column_banks", "neighbour_columns", "gradient_planes", "neighbour_gradients",
          "shader_tables"):
    assert by[s]["rtl_bits"] == by[s]["capacity_bits"], (s, by[s])
bank_bits = by["compositing_buffer"]
assert bank_bits["rtl_bits"] == 2 * 6 * 2 * ((84 * 84 + 5) // 6 + 84) * 80, bank_bits
assert bank_bits["rtl_bits"] > bank_bits["capacity_bits"], bank_bits
PY
  # A costlier 2R1W cell: the column banks (two read ports each) cost more, the rest no less.
  python3 - "$(dirname "$0")/../constraints/sram.json" "$work/dear.json" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
for k in m["macros"]:
    if k["name"] == "2R1W":
        k["um2_per_bit"] *= 2
json.dump(m, open(sys.argv[2], "w"))
PY
  if run_ok "the same, 2R1W twice as dear" "$erp" estimate --volume-size 32 --pes 2 \
    --units memories --sram-macros "$work/dear.json" --cache-dir "$cache" --out "$work/dear_mem.json"; then
    check "dearer 2R1W: more SRAM area" python3 -c "
import json, sys
a, b = (json.load(open(f))['area']['sram_um2'] for f in sys.argv[1:])
sys.exit(0 if b > a else 1)" "$work/mem.json" "$work/dear_mem.json"
  fi
fi

# --- bad design points -------------------------------------------------------------------------
o="--units none --out $work/out/e.json"
# shellcheck disable=SC2086
{
  expect_error "P = 0" "pes" estimate --pes 0 $o
  expect_error "P = 33" "pes" estimate --pes 33 $o
  expect_error "volume 0" "volume-size" estimate --volume-size 0 $o
  expect_error "volume above 4096" "volume-size" estimate --volume-size 64,64,5000 $o
  expect_error "clock 0" "clock-mhz" estimate --clock-mhz 0 $o
  expect_error "unknown DRAM" "not a known DRAM" estimate --dram ddr9 $o
  expect_error "unknown unit" "not a unit" estimate --units compositor,warp_unit --out "$work/out/e.json"
  expect_error "bad sweep" "sweep" estimate --sweep pes $o
  expect_error "a sweep point out of range" "pes" estimate --sweep pes=1,40 $o
  expect_error "half an explicit view" "eye" estimate --eye 1,2,3 $o
  expect_error "missing liberty" "liberty" estimate --units compositor --liberty /nonexistent.lib \
    --out "$work/out/e.json"
  expect_error "missing SRAM timing" "sram-timing" estimate --units compositor \
    --sram-timing /nonexistent.lib --out "$work/out/e.json"
  expect_error "missing SRAM macro model" "SRAM macro model" estimate --units memories \
    --sram-macros /nonexistent.json --out "$work/out/e.json"
}
finish
