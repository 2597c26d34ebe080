# Vitis HLS, Tcl flow: vitis_hls -f run_hls.tcl (from this folder).
set kernel ray_stepper
set top ray_stepper
source ../include/run_kernel.tcl
