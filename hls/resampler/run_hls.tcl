# Vitis HLS, Tcl flow: vitis_hls -f run_hls.tcl (from this folder).
set kernel resampler
set top resampler
source ../include/run_kernel.tcl
