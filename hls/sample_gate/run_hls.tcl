# Vitis HLS, Tcl flow: vitis_hls -f run_hls.tcl (from this folder).
set kernel sample_gate
set top sample_gate
source ../include/run_kernel.tcl
