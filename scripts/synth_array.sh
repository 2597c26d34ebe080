#!/usr/bin/env bash
# Yosys cell counts of one PE and of the array at P = 2 (PES="..." overrides), generic gates with
# the on-chip memories kept as $mem cells, as the kernels' netlists are made
# (constraints/yosys/synth_memories.ys.in). Banks sized for 256^3 volumes and 256x256 windows.
# The array at P = 2 takes several minutes.
set -euo pipefail
cd "$(dirname "$0")/.."
build=build/release
[ -f $build/testbench/pe_array_sources.txt ] || bash scripts/build.sh release
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sources=$(tr '\n' ' ' < $build/testbench/pe_array_sources.txt)
synth() {  # top, parameters, and "PORT VALUE": an input strapped to a constant (pe's ring position)
  local top=$1 params=$2 strap=${3:-}
  cat > "$work/$top.ys" <<YS
read_verilog -sv $sources
chparam $params $top
hierarchy -top $top
proc
${strap:+select A:top
connect -set $strap
select -clear}
flatten
opt_expr
opt_clean
wreduce
alumacc
memory -nomap
opt -fast
techmap
opt_clean
abc -fast
opt_clean
tee -q -o $work/$top.stat stat
YS
  local start=$SECONDS
  yosys -q -s "$work/$top.ys" > "$work/$top.log" 2>&1 || {
    echo "yosys failed on $top: see $work/$top.log" >&2
    exit 1
  }
  local cells memories flops
  cells=$(awk '/Number of cells:/ {print $4; exit}' "$work/$top.stat")
  memories=$(awk '/\$mem_v2/ {print $2; exit}' "$work/$top.stat")
  flops=$(awk '/\$_(S?DFFE?|DFF)_/ {n += $2} END {print n}' "$work/$top.stat")
  printf '%-30s %9s cells %7s flip-flops %4s memories  (%d s)\n' "$top ($params)" "$cells" \
    "$flops" "${memories:-0}" $((SECONDS - start))
}
synth pe "-set P 1 -set MAX_COLUMNS 256 -set MAX_ROWS 256 -set MAX_RAYS 65536" "id 8'd0"
for pes in ${PES:-2}; do
  synth pe_array "-set P $pes -set MAX_COLUMNS $(((256 + pes - 1) / pes)) -set MAX_ROWS 256 -set MAX_RAYS 65536"
done
