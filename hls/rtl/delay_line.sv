// Data that only waits beside a pipeline: a row file written at one row each clock the pipeline
// advances and read back LATENCY advances later, when that row comes round again. A chain of
// LATENCY registers would copy every value on at every stage; here one row is written a clock
// (on an FPGA, shift-register LUTs or LUT-RAM). `out` mirrors the pipeline register LATENCY
// stages after the one loaded with `in`, and like it is only meaningful where that stage is
// valid. Rows are flip-flops in synthesis (mem2reg), so the logic area counts them.
module delay_line #(
    parameter int WIDTH   = 1,
    parameter int LATENCY = 1
) (
    input  logic             ap_clk,
    input  logic             ap_rst_n,
    input  logic             advance,
    input  logic             write,    // `in` is valid: its row is written
    input  logic [WIDTH-1:0] in,
    output logic [WIDTH-1:0] out
);
  localparam int Rows = LATENCY + 1;
  localparam int SlotBits = $clog2(Rows);
  (* mem2reg *) logic [WIDTH-1:0] rows[Rows];
  logic [SlotBits-1:0] slot, oldest;
  assign oldest = slot == SlotBits'(Rows - 1) ? '0 : slot + 1'b1;
  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) slot <= '0;
    else if (advance) slot <= oldest;
  end
  always_ff @(posedge ap_clk) begin
    if (advance) begin
      if (write) rows[slot] <= in;
      out <= rows[oldest];
    end
  end
endmodule
