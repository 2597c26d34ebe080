#!/usr/bin/env bash
# The slice store (column banks, gradient unit, voxel and gradient filters) synthesised alone in
# the memory kernels' flow (constraints/yosys/synth_memories.ys.in), then its netlist and its
# RTL in lock step under random streams and requests (testbench/lockstep/): a diagnosis aid for
# the array's netlist bench, minutes long, not part of the test suite. P=2 ID=0 BANKS=64
# NX=16 NY=16 choose the PE and its banks (default: P = 1, 8x8 banks, an 8x8 slice); ERP_SEED
# the stimulus.
set -euo pipefail
cd "$(dirname "$0")/.."
lists=build/release/testbench
if [ ! -f $lists/pe_array_sources.txt ] || [ ! -f $lists/netlist_verilator_args.txt ]; then
  bash scripts/build.sh release
fi
netlist_args=$(cat $lists/netlist_verilator_args.txt)  # as the netlist benches have them
pes=${P:-1} id=${ID:-0} banks=${BANKS:-8} nx=${NX:-8} ny=${NY:-8}
work=build/lockstep/slice_store_p${pes}_id${id}_b${banks}
mkdir -p "$work"
package=$(head -1 $lists/pe_array_sources.txt)
units='axis_tap|bilinear|gradient_filter|bank_memory|gradient_unit|slice_store'
sources=$(grep -E "/($units)\.sv\$" $lists/pe_array_sources.txt | tr '\n' ' ')
# shellcheck source=scripts/yosys_flow.sh
source scripts/yosys_flow.sh
params="-set P $pes -set MAX_COLUMNS $banks -set MAX_ROWS $banks"  # id: a port of the netlist
synth_memories_flow slice_store "$params" "$package $sources" "" "$work/slice_store_netlist.v" \
  "$work/cells.txt" "$work/yosys.log"
start=$SECONDS
# shellcheck disable=SC2086  # $sources and $netlist_args are lists without spaces inside
verilator --cc --exe --build -j "$(nproc)" --no-timing $netlist_args \
  -GP="$pes" -GID="$id" -GMAX_COLUMNS="$banks" -GMAX_ROWS="$banks" \
  -CFLAGS "-DLOCKSTEP_P=$pes -DLOCKSTEP_NX=$nx -DLOCKSTEP_NY=$ny" --Mdir "$work/obj" \
  --top-module slice_store_top "$package" $sources "$work/slice_store_netlist.v" \
  testbench/lockstep/slice_store_top.sv "$PWD/testbench/lockstep/slice_store_lockstep.cpp" \
  -o lockstep > "$work/verilator.log" 2>&1 ||
  { echo "verilator failed: see $work/verilator.log" >&2; exit 1; }
echo "verilated and compiled in $((SECONDS - start)) s" >&2
"$work/obj/lockstep"
