// A first-in first-out queue of DEPTH words (a power of two, at least 2) with a show-ahead
// head: `head` is valid whenever `count` is not zero. Push and pop may happen in the same clock.
module fifo #(
    parameter int WIDTH = 32,
    parameter int DEPTH = 16
) (
    input  logic                     ap_clk,
    input  logic                     ap_rst_n,
    input  logic                     push,
    input  logic [WIDTH-1:0]         data,
    input  logic                     pop,
    output logic [WIDTH-1:0]         head,
    output logic [$clog2(DEPTH):0]   count
);
  localparam int AW = $clog2(DEPTH);
  logic [WIDTH-1:0] words[DEPTH];
  logic [AW-1:0] write_at, read_at;
  assign head = words[read_at];
  always_ff @(posedge ap_clk) begin
    if (push) words[write_at] <= data;
    if (!ap_rst_n) begin
      write_at <= '0;
      read_at <= '0;
      count <= '0;
    end else begin
      if (push) write_at <= write_at + 1'b1;
      if (pop) read_at <= read_at + 1'b1;
      count <= count + (AW + 1)'(push) - (AW + 1)'(pop);
    end
  end
`ifndef SYNTHESIS
  // A writer keeps to the count it is shown: a push into a full queue would overwrite its
  // oldest word, and a pop of an empty one would run the count below zero.
  always_ff @(posedge ap_clk) begin
    if (ap_rst_n) begin
      assert (!(push && !pop && 32'(count) == DEPTH))
      else $error("push into a full queue of %0d", DEPTH);
      assert (!(pop && count == 0))
      else $error("pop of an empty queue");
    end
  end
`endif
endmodule
