# The Vitis HLS Tcl flow every kernel's run_hls.tcl sources after setting `kernel` (its folder
# and file stem) and `top` (the top function): C simulation, synthesis, RTL co-simulation.
# Run from the kernel's folder after CMake has generated build/release/generated/erp/formats.h.
source ../../constraints/hls.tcl
set cflags "-std=c++17 -I../include -I../.. -I../../build/release/generated"
open_project -reset ${kernel}_prj
set_top $top
add_files $kernel.cpp -cflags $cflags
add_files -tb ${kernel}_tb.cpp -cflags $cflags
open_solution -reset solution1 -flow_target vivado
set_part $erp_part
create_clock -period $erp_clock_period_ns -name default
csim_design
csynth_design
cosim_design
exit
