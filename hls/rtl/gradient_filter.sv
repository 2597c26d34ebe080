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
  localparam logic signed [63:0] One = 64'sd1 <<< W;
  localparam logic signed [63:0] Half = 64'sd1 <<< (Shift - 1);

  logic signed [63:0] left, right, s1_wy;
  assign right = $signed({{(63 - W) {1'b0}}, wx});
  assign left  = One - right;
  always_ff @(posedge ap_clk) begin
    if (advance) s1_wy <= $signed({{(63 - W) {1'b0}}, wy});
  end
  for (genvar a = 0; a < 3; a++) begin : g_component
    logic signed [63:0] top, bottom, s1_top, s1_bottom;
    /* verilator lint_off UNUSEDSIGNAL */  // the rounded sum fits 32 bits
    logic signed [63:0] blend;
    /* verilator lint_on UNUSEDSIGNAL */
    assign top = 64'($signed(g00[a*G+:G])) * left + 64'($signed(g10[a*G+:G])) * right;
    assign bottom = 64'($signed(g01[a*G+:G])) * left + 64'($signed(g11[a*G+:G])) * right;
    assign blend = (s1_top * (One - s1_wy) + s1_bottom * s1_wy + Half) >>> Shift;
    always_ff @(posedge ap_clk) begin
      if (advance) begin
        s1_top <= top;
        s1_bottom <= bottom;
        gradient[32*a+:32] <= blend[31:0];
      end
    end
  end
endmodule
