#!/usr/bin/env bash
# The headline figures of the README's results table, from the commands the table names: the
# 256^3 paper view at the default design point (8 PEs, 200 MHz, linear DRAM) and the worst frame
# of an orbit of 8. Cycles, bits, bytes and words are deterministic, so each is held to 0.1%
# (0.5% for link words a cycle): a change of the model shows here and in the README together.
set -u
erp=$1
source "$(dirname "$0")/lib.sh"

# near FILE NAME EXPRESSION WANT TOLERANCE: the report's EXPRESSION (Python over `r`) is WANT
# within the relative TOLERANCE.
near() {
  local file=$1 name=$2 expression=$3 want=$4 tolerance=$5
  check "$name: $want (within $tolerance)" python3 -c "
import json, sys
r = json.load(open(sys.argv[1]))
got = $expression
print('    ', got)
sys.exit(0 if abs(got - $want) <= $tolerance * abs($want) else 1)" "$file"
}

run_ok "paper view: erp sim --phantom checker --pes 8 --fps 30" "$erp" sim --phantom checker \
  --pes 8 --fps 30 --out "$work/paper.png" --report "$work/paper.json"
paper=$work/paper.json
near "$paper" "frame cycles" "r['frame']['cycles']" 5388289 0.001
near "$paper" "frames/s at 200 MHz" "r['frame']['fps']" 37.12 0.001
check "bound: compute" test "$(json "$paper" frame.bound)" = compute
near "$paper" "on-chip Mbit" "sum(m['bits_total'] for m in r['memory'].values()) / 1e6" 89.85 0.001
near "$paper" "compositing buffer Mbit" "r['memory']['compositing_buffer']['bits_total'] / 1e6" \
  70.07 0.001
near "$paper" "DRAM MB a frame" "r['dram']['bytes_per_frame'] / 1e6" 35.68 0.001
near "$paper" "DRAM GB/s at 30 frames/s" "r['dram']['gbytes_per_s_at_target']" 1.070 0.001
near "$paper" "busiest link, words a cycle" "r['links']['max_words_per_cycle']" 2.044 0.005
same "no word off the ring" "$(json "$paper" links.non_neighbour_words)" 0

# Sectioned: 16 strips of baseplane rows, the same frame bit for bit.
run_ok "paper view in 16 strips: erp sim --phantom checker --pes 8 --sections 16" "$erp" sim \
  --phantom checker --pes 8 --sections 16 --out "$work/strips.png" --report "$work/strips.json"
strips=$work/strips.json
same "16 strips: the unsectioned baseplane" "$(hash_of "$strips")" "$(hash_of "$paper")"
near "$strips" "16 strips: frame cycles" "r['frame']['cycles']" 7118313 0.001
near "$strips" "16 strips: frames/s" "r['frame']['fps']" 28.10 0.001
near "$strips" "16 strips: on-chip Mbit" "sum(m['bits_total'] for m in r['memory'].values()) / 1e6" \
  20.16 0.001
near "$strips" "16 strips: compositing buffer Mbit" \
  "r['memory']['compositing_buffer']['bits_total'] / 1e6" 10.66 0.001
near "$strips" "16 strips: DRAM MB a frame" "r['dram']['bytes_per_frame'] / 1e6" 41.90 0.001

run_ok "orbit: erp sim --phantom checker --pes 8 --orbit 8" "$erp" sim --phantom checker \
  --pes 8 --orbit 8 --out "$work/orbit.png" --report "$work/orbit.json"
orbit=$work/orbit.json
near "$orbit" "worst frame's cycles" "max(f['cycles'] for f in r['frames'])" 12414083 0.001
near "$orbit" "worst frame's frames/s" "min(f['fps'] for f in r['frames'])" 16.11 0.001
check "worst frame: link bound" python3 -c "
import json, sys
frames = json.load(open(sys.argv[1]))['frames']
sys.exit(0 if max(frames, key=lambda f: f['cycles'])['bound'] == 'link' else 1)" "$orbit"
finish
