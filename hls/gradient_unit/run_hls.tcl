# Vitis HLS, Tcl flow: vitis_hls -f run_hls.tcl (from this folder).
set kernel gradient_unit
set top gradient_unit
source ../include/run_kernel.tcl
