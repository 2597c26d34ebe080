# Vitis HLS, Tcl flow: vitis_hls -f run_hls.tcl (from this folder).
set kernel sampler
set top sampler
source ../include/run_kernel.tcl
