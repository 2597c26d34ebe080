# Vitis HLS, Tcl flow: vitis_hls -f run_hls.tcl (from this folder).
set kernel split_unit
set top split_unit
source ../include/run_kernel.tcl
