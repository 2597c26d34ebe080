#!/usr/bin/env bash
# The array's netlist through the array's bench. Yosys synthesises pe_array at P = 2 with the
# bench's parameters (banks for 64x64 slices, windows of 16,384 rays) in the flow of the memory
# kernels (constraints/yosys/synth_memories.ys.in: memories kept as $mem cells, the rest
# generic gates), with the shader kept as RTL: its own 175k-cell netlist would more than double
# the C++ Verilator writes, to an hour of compiling. Then the P = 2 bench
# (testbench/pe_array_rtl_tb.cpp) is verilated on the netlist and shader.sv as
# pe_array_p2_netlist_tb and run: every view, bit for bit against the golden frame, as on the
# RTL. It builds in build/netlist, so that the release build and its tests stay as they are.
# Each step takes minutes; their times are printed.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -f build/release/testbench/pe_array_sources.txt ] || bash scripts/build.sh release
build=build/netlist
mkdir -p $build/testbench
netlist=$PWD/$build/testbench/pe_array_p2_netlist.v
stat=$build/testbench/pe_array_p2_netlist_cells.txt
log=$build/testbench/pe_array_p2_netlist.log
package=$(head -1 build/release/testbench/pe_array_sources.txt)
sources=$(tail -n +2 build/release/testbench/pe_array_sources.txt | grep -v '/shader\.sv$' | tr '\n' ' ')
sed -e "s#@PACKAGE@ @SOURCE@#$package $sources\nread_verilog -sv -lib $PWD/hls/rtl/shader.sv#" \
    -e "s#^hierarchy -top @KERNEL@#chparam -set P 2 -set MAX_COLUMNS 64 -set MAX_ROWS 64 -set MAX_RAYS 16384 pe_array\nhierarchy -top pe_array#" \
    -e "s#^rename @KERNEL@ @KERNEL@_netlist#rename -top pe_array_netlist#" \
    -e "s#@STAT@#$stat#" -e "s#@NETLIST@#$netlist.tmp#" \
    constraints/yosys/synth_memories.ys.in > $build/testbench/pe_array_p2_netlist.ys
start=$SECONDS
echo "synthesising pe_array (P = 2, the shader as RTL) ..." >&2
yosys -q -l "$log" -s $build/testbench/pe_array_p2_netlist.ys > /dev/null 2>&1 ||
  { echo "yosys failed: see $log" >&2; exit 1; }
mv "$netlist.tmp" "$netlist"
cells=$(awk '/Number of cells:/ {print $4; exit}' "$stat")
echo "synthesised: $cells cells in $((SECONDS - start)) s" >&2
start=$SECONDS
cmake -S . -B $build -G Ninja -DCMAKE_BUILD_TYPE=Release -DERP_ARRAY_NETLIST="$netlist" > /dev/null
cmake --build $build --target pe_array_p2_netlist_tb -j "$(nproc)"
echo "verilated and compiled in $((SECONDS - start)) s" >&2
start=$SECONDS
$build/testbench/pe_array_p2_netlist_tb
echo "bench ran in $((SECONDS - start)) s" >&2
