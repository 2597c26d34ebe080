# Vitis HLS, Tcl flow: vitis_hls -f run_hls.tcl (from this folder).
set kernel shader
set top shader
source ../include/run_kernel.tcl
