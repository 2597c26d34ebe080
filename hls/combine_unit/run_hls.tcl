# Vitis HLS, Tcl flow: vitis_hls -f run_hls.tcl (from this folder).
set kernel combine_unit
set top combine_unit
source ../include/run_kernel.tcl
