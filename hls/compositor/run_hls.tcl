# Vitis HLS, Tcl flow: vitis_hls -f run_hls.tcl (from this folder).
set kernel compositor
set top compositor
source ../include/run_kernel.tcl
