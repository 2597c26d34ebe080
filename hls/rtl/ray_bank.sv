// A PE's compositing-buffer bank: six memories, one per (row parity, column mod 3) of a window
// ray, so that the three columns and two rows around a resampling centre are six different
// memories, read in one clock, and so that two requesters touching different memories (the
// compositor and a migrating column) are served in the same clock. Each memory holds two
// windows of DEPTH words (the region's parity on top of an address picks the second, DEPTH words
// on: no power of two is rounded up to) and has one read port (the word out the next clock) and
// one write port; memory m's ports are at m * width of each packed bus.
module ray_bank #(
    parameter int SA = 12,  // address bits of one window in one memory
    parameter int DEPTH = 2 ** SA,  // words of one window in one memory
    parameter int WIDTH = 80
) (
    input  logic                 ap_clk,
    input  logic [6*(SA+1)-1:0]  read_address,
    output logic [6*WIDTH-1:0]   read_data,
    input  logic [5:0]           write_enable,
    input  logic [6*(SA+1)-1:0]  write_address,
    input  logic [6*WIDTH-1:0]   write_data
);
  // {parity, a} -> parity * DEPTH + a.
  function automatic logic [SA:0] slot_of(input logic [SA:0] address);
    slot_of = {1'b0, address[SA-1:0]} + (address[SA] ? (SA + 1)'(DEPTH) : '0);
  endfunction
  for (genvar m = 0; m < 6; m++) begin : g_memory
    logic [WIDTH-1:0] words[2*DEPTH];
    always_ff @(posedge ap_clk) begin
      read_data[m*WIDTH+:WIDTH] <= words[slot_of(read_address[m*(SA+1)+:SA+1])];
      if (write_enable[m])
        words[slot_of(write_address[m*(SA+1)+:SA+1])] <= write_data[m*WIDTH+:WIDTH];
    end
  end
endmodule
