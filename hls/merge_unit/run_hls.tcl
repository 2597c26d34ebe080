# Vitis HLS, Tcl flow: vitis_hls -f run_hls.tcl (from this folder).
set kernel merge_unit
set top merge_unit
source ../include/run_kernel.tcl
