// Bilinear interpolation of a gradient footprint, as hw::sample_gradient per component: the
// signed sum of g * wx * wy, rounded half up to GRADIENT_FRAC_BITS of fraction. Two pipeline
// stages on `advance`, as the voxel filter (bilinear.sv), so a sample and its gradient leave
// together. Corners are packed gradients: x, y, z, G bits each, two's complement, x low.
module gradient_filter #(
    parameter int G = erp_formats_pkg::VOXEL_BITS + 2
) (
    input  logic                                  ap_clk,
    input  logic                                  advance,
    input  logic [3*G-1:0]                        g00,
    input  logic [3*G-1:0]                        g10,
    input  logic [3*G-1:0]                        g01,
    input  logic [3*G-1:0]                        g11,
    input  logic [erp_formats_pkg::WEIGHT_BITS:0] wx,
    input  logic [erp_formats_pkg::WEIGHT_BITS:0] wy,
    output logic [95:0]                           gradient  // x, y, z, 32 bits each
);
  localparam int W = erp_formats_pkg::WEIGHT_BITS;
  localparam int Shift = 2 * W - erp_formats_pkg::GRADIENT_FRAC_BITS;
  localparam int X = G + W + 2;      // g * (1 - wx) + g' * wx, with its sign
  localparam int Y = X + W + 2;      // and along y
  localparam logic signed [Y-1:0] Half = Y'(1) <<< (Shift - 1);

  // Weights as signed numbers: 0 .. 2^W.
  logic signed [W+1:0] left, right, s1_up, s1_down;
  assign right = $signed({1'b0, wx});
  assign left  = $signed({1'b0, (W + 1)'(1) << W}) - right;
  always_ff @(posedge ap_clk) begin
    if (advance) begin
      s1_down <= $signed({1'b0, wy});
      s1_up <= $signed({1'b0, (W + 1)'(1) << W}) - $signed({1'b0, wy});
    end
  end
  for (genvar a = 0; a < 3; a++) begin : g_component
    logic signed [X-1:0] top, bottom, s1_top, s1_bottom;
    /* verilator lint_off UNUSEDSIGNAL */  // the rounded sum fits 32 bits
    logic signed [Y-1:0] blend;
    /* verilator lint_on UNUSEDSIGNAL */
    assign top = X'($signed(g00[a*G+:G])) * X'(left) + X'($signed(g10[a*G+:G])) * X'(right);
    assign bottom = X'($signed(g01[a*G+:G])) * X'(left) + X'($signed(g11[a*G+:G])) * X'(right);
    assign blend = (Y'(s1_top) * Y'(s1_up) + Y'(s1_bottom) * Y'(s1_down) + Half) >>> Shift;
    always_ff @(posedge ap_clk) begin
      if (advance) begin
        s1_top <= top;
        s1_bottom <= bottom;
        gradient[32*a+:32] <= 32'(blend);
      end
    end
  end
endmodule
