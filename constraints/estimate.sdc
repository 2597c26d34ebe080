# Timing constraints of erp estimate's OpenSTA runs, for any unit's mapped netlist. erp estimate
# sets `clock_port` and `period_ns` (from --clock-mhz) before sourcing this file.
create_clock -name clk -period $period_ns [get_ports $clock_port]
# The unit's neighbours are registered (AXI4-Stream between stages, registers from the host):
# inputs arrive at the clock edge and outputs are due by the next.
set_input_delay 0 -clock clk [delete_from_list [all_inputs] [get_ports $clock_port]]
set_output_delay 0 -clock clk [all_outputs]
