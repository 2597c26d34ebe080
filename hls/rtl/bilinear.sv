// Bilinear interpolation of one footprint, as hw::sample_voxels: along x first, then along y,
// (sum of v * wx * wy + half) >> 2 * WEIGHT_BITS. Two pipeline stages that move together on
// `advance` (the caller's output slot is free), so it sits inside a caller's pipeline; the
// sampler and the PE's column-bank sampler share it.
module bilinear (
    input  logic                                  ap_clk,
    input  logic                                  ap_rst_n,
    input  logic                                  advance,
    input  logic                                  in_valid,
    // the footprint's corners: (x, y), (x + 1, y), (x, y + 1), (x + 1, y + 1)
    input  logic [15:0]                           v00,
    input  logic [15:0]                           v10,
    input  logic [15:0]                           v01,
    input  logic [15:0]                           v11,
    input  logic [erp_formats_pkg::WEIGHT_BITS:0] wx,
    input  logic [erp_formats_pkg::WEIGHT_BITS:0] wy,
    output logic                                  out_valid,
    output logic [15:0]                           sample
);
  localparam int V = 16;
  localparam int W = erp_formats_pkg::WEIGHT_BITS;
  localparam logic [W:0] One = {1'b1, {W{1'b0}}};

  // Stage 1: along x.
  logic [V+W:0] top, bottom;
  logic [W:0] left_weight;
  always_comb begin
    left_weight = One - wx;
    top = (V + W + 1)'(v00) * (V + W + 1)'(left_weight) + (V + W + 1)'(v10) * (V + W + 1)'(wx);
    bottom = (V + W + 1)'(v01) * (V + W + 1)'(left_weight) + (V + W + 1)'(v11) * (V + W + 1)'(wx);
  end
  logic s1_valid;
  logic [W:0] s1_wy;
  logic [V+W:0] s1_top, s1_bottom;

  // Stage 2: along y, round.
  /* verilator lint_off UNUSEDSIGNAL */  // rounding drops the low bits; the sum fits V bits
  logic [V+2*W+1:0] blend;
  /* verilator lint_on UNUSEDSIGNAL */
  always_comb begin
    blend = {{(W + 1) {1'b0}}, s1_top} * {{(V + W + 1) {1'b0}}, One - s1_wy} +
            {{(W + 1) {1'b0}}, s1_bottom} * {{(V + W + 1) {1'b0}}, s1_wy} +
            ((V + 2 * W + 2)'(1) << (2 * W - 1));
  end

  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) begin
      s1_valid  <= 1'b0;
      out_valid <= 1'b0;
    end else if (advance) begin
      s1_valid  <= in_valid;
      out_valid <= s1_valid;
    end
    if (advance) begin
      s1_top <= top;
      s1_bottom <= bottom;
      s1_wy <= wy;
      sample <= 16'(blend[V+2*W-1:2*W]);
    end
  end
endmodule
