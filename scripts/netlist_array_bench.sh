#!/usr/bin/env bash
# The array's netlist through the array's bench. Yosys synthesises pe_array at P = 2 with the
# bench's parameters (banks for 64x64 slices, windows of 16,384 rays) in the flow of the memory
# kernels (constraints/yosys/synth_memories.ys.in: memories kept as $mem cells, the rest
# generic gates), with the shader kept as RTL: its own 173k-cell netlist would more than double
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
# shellcheck source=scripts/yosys_flow.sh
source scripts/yosys_flow.sh
sources=$(grep -vE '/(shader|delay_line)\.sv$' build/release/testbench/pe_array_sources.txt |
  tr '\n' ' ')
echo "synthesising pe_array (P = 2, the shader as RTL) ..." >&2
synth_memories_flow pe_array "-set P 2 -set MAX_COLUMNS 64 -set MAX_ROWS 64 -set MAX_RAYS 16384" \
  "$sources" "read_verilog -sv -lib $PWD/hls/rtl/shader.sv" "$netlist" "$stat" "$log"
start=$SECONDS
cmake -S . -B $build -G Ninja -DCMAKE_BUILD_TYPE=Release -DERP_ARRAY_NETLIST="$netlist" > /dev/null
cmake --build $build --target pe_array_p2_netlist_tb -j "$(nproc)"
echo "verilated and compiled in $((SECONDS - start)) s" >&2
start=$SECONDS
$build/testbench/pe_array_p2_netlist_tb
echo "bench ran in $((SECONDS - start)) s" >&2
