// One on-chip memory of the column banks: a write port and two registered read ports (the
// sampler's and the gradient unit's), as a dual-ported SRAM macro or FPGA block RAM has.
module bank_memory #(
    parameter int WIDTH = 16,
    parameter int WORDS = 1024
) (
    input  logic                     ap_clk,
    input  logic                     we,
    input  logic [$clog2(WORDS)-1:0] waddr,
    input  logic [WIDTH-1:0]         wdata,
    input  logic                     re_a,
    input  logic [$clog2(WORDS)-1:0] raddr_a,
    output logic [WIDTH-1:0]         rdata_a,
    input  logic                     re_b,
    input  logic [$clog2(WORDS)-1:0] raddr_b,
    output logic [WIDTH-1:0]         rdata_b
);
  logic [WIDTH-1:0] words[WORDS];
  always_ff @(posedge ap_clk) begin
    if (we) words[waddr] <= wdata;
    if (re_a) rdata_a <= words[raddr_a];
    if (re_b) rdata_b <= words[raddr_b];
  end
endmodule
