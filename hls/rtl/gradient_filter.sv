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

  // Weights 0 .. 2^W, unsigned, and the products formed on the full width, where unsigned and
  // two's complement agree. With signed weights, Yosys 0.23's wreduce narrowed the multiplies
  // wrongly once flattening showed the weights' top bit to be 0 (the array's netlist, not the
  // unit's): no signed operand here has constant upper bits to narrow.
  localparam logic [W:0] One = {1'b1, {W{1'b0}}};
  logic [W:0] s1_up, s1_down;
  always_ff @(posedge ap_clk) begin
    if (advance) begin
      s1_down <= wy;
      s1_up <= One - wy;
    end
  end
  for (genvar a = 0; a < 3; a++) begin : g_component
    logic [X-1:0] c00, c10, c01, c11, top, bottom, s1_top, s1_bottom;
    /* verilator lint_off UNUSEDSIGNAL */  // the rounded sum fits 32 bits
    logic [Y-1:0] sum;
    logic signed [Y-1:0] blend;
    /* verilator lint_on UNUSEDSIGNAL */
    assign c00 = X'($signed(g00[a*G+:G]));
    assign c10 = X'($signed(g10[a*G+:G]));
    assign c01 = X'($signed(g01[a*G+:G]));
    assign c11 = X'($signed(g11[a*G+:G]));
    assign top = c00 * (X'(One) - X'(wx)) + c10 * X'(wx);
    assign bottom = c01 * (X'(One) - X'(wx)) + c11 * X'(wx);
    assign sum = Y'($signed(s1_top)) * Y'(s1_up) + Y'($signed(s1_bottom)) * Y'(s1_down)
                 + Y'(Half);
    assign blend = $signed(sum) >>> Shift;
    always_ff @(posedge ap_clk) begin
      if (advance) begin
        s1_top <= top;
        s1_bottom <= bottom;
        gradient[32*a+:32] <= 32'(blend);
      end
    end
  end
endmodule
