# Vitis HLS, Tcl flow: vitis_hls -f run_hls.tcl (from this folder, after CMake has generated
# build/release/generated/erp/formats.h). C simulation, synthesis, RTL co-simulation.
source ../../constraints/hls.tcl
set cflags "-std=c++17 -I../include -I../.. -I../../build/release/generated"
open_project -reset shader_prj
set_top shader
add_files shader.cpp -cflags $cflags
add_files -tb shader_tb.cpp -cflags $cflags
open_solution -reset solution1 -flow_target vivado
set_part $erp_part
create_clock -period $erp_clock_period_ns -name default
csim_design
csynth_design
cosim_design
exit
