// A PE's compositing-buffer bank: six memories, one per (row parity, column mod 3) of a window
// ray, so that the three columns and two rows around a resampling centre are six different
// memories, read in one clock. Each memory holds two windows (the region's parity on top of its
// address). Every memory reads its own address each clock, the word out the next clock; one
// write a clock goes to the memory `write_bank`.
module ray_bank #(
    parameter int SA = 12,  // address bits of one window in one memory
    parameter int WIDTH = 80
) (
    input  logic                 ap_clk,
    input  logic [6*(SA+1)-1:0]  read_address,  // memory m's at m * (SA + 1)
    output logic [6*WIDTH-1:0]   read_data,
    input  logic                 write_enable,
    input  logic [2:0]           write_bank,
    input  logic [SA:0]          write_address,
    input  logic [WIDTH-1:0]     write_data
);
  for (genvar m = 0; m < 6; m++) begin : g_memory
    logic [WIDTH-1:0] words[2**(SA+1)];
    always_ff @(posedge ap_clk) begin
      read_data[m*WIDTH+:WIDTH] <= words[read_address[m*(SA+1)+:SA+1]];
      if (write_enable && write_bank == 3'(m)) words[write_address] <= write_data;
    end
  end
endmodule
