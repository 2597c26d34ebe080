# Target of the Vitis HLS runs (hls/*/run_hls.tcl source this file): the part and the clock.
# The kernels' hls_config.cfg files repeat the clock for the v++ flow; tests/check_hls_files.sh
# keeps them equal to these numbers.
set erp_part xczu7ev-ffvc1156-2-e
set erp_clock_period_ns 5.0
