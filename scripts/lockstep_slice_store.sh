#!/usr/bin/env bash
# The slice store (column banks, gradient unit, voxel and gradient filters) synthesised alone in
# the memory kernels' flow (constraints/yosys/synth_memories.ys.in), then its netlist and its
# RTL in lock step under random streams and requests (testbench/lockstep/): a diagnosis aid for
# the array's netlist bench, minutes long, not part of the test suite. P=2 ID=0 BANKS=64
# NX=16 NY=16 choose the PE and its banks (default: P = 1, 8x8 banks, an 8x8 slice); ERP_SEED
# the stimulus.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -f build/release/testbench/pe_array_sources.txt ] || bash scripts/build.sh release
pes=${P:-1} id=${ID:-0} banks=${BANKS:-8} nx=${NX:-8} ny=${NY:-8}
work=build/lockstep/slice_store_p${pes}_id${id}_b${banks}
mkdir -p "$work"
package=$(head -1 build/release/testbench/pe_array_sources.txt)
sources=$(grep -E '/(axis_tap|bilinear|gradient_filter|bank_memory|gradient_unit|slice_store)\.sv$' \
  build/release/testbench/pe_array_sources.txt | tr '\n' ' ')
sed -e "s#@PACKAGE@ @SOURCE@#$package $sources#" \
    -e "s#^hierarchy -top @KERNEL@#chparam -set P $pes -set ID $id -set MAX_COLUMNS $banks -set MAX_ROWS $banks slice_store\nhierarchy -top slice_store#" \
    -e "s#^rename @KERNEL@ @KERNEL@_netlist#rename -top slice_store_netlist#" \
    -e "s#@STAT@#$work/cells.txt#" \
    -e "s#@NETLIST@#$work/slice_store_netlist.v#" \
    constraints/yosys/synth_memories.ys.in > "$work/synth.ys"
start=$SECONDS
yosys -q -l "$work/yosys.log" -s "$work/synth.ys" > /dev/null 2>&1 ||
  { echo "yosys failed: see $work/yosys.log" >&2; exit 1; }
echo "synthesised: $(awk '/Number of cells:/ {print $4; exit}' "$work/cells.txt") cells in" \
  "$((SECONDS - start)) s" >&2
start=$SECONDS
# shellcheck disable=SC2086  # $sources is a list of paths without spaces
verilator --cc --exe --build -j "$(nproc)" --no-timing -Wno-fatal -Wno-lint -Wno-style \
  -Wno-UNOPTFLAT -GP="$pes" -GID="$id" -GMAX_COLUMNS="$banks" -GMAX_ROWS="$banks" \
  -CFLAGS "-DLOCKSTEP_P=$pes -DLOCKSTEP_NX=$nx -DLOCKSTEP_NY=$ny" --Mdir "$work/obj" \
  --top-module slice_store_top "$package" $sources "$work/slice_store_netlist.v" \
  testbench/lockstep/slice_store_top.sv "$PWD/testbench/lockstep/slice_store_lockstep.cpp" \
  -o lockstep > "$work/verilator.log" 2>&1 ||
  { echo "verilator failed: see $work/verilator.log" >&2; exit 1; }
echo "verilated and compiled in $((SECONDS - start)) s" >&2
"$work/obj/lockstep"
