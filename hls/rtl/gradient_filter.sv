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

  function automatic logic signed [63:0] component(input logic [3*G-1:0] g, input int a);
    component = 64'($signed(g[a*G+:G]));
  endfunction

  logic signed [63:0] top[3], bottom[3], s1_top[3], s1_bottom[3];
  logic signed [63:0] left, right, s1_wy;
  always_comb begin
    right = $signed({{(63 - W) {1'b0}}, wx});
    left  = One - right;
    for (int a = 0; a < 3; a++) begin
      top[a] = component(g00, a) * left + component(g10, a) * right;
      bottom[a] = component(g01, a) * left + component(g11, a) * right;
    end
  end
  /* verilator lint_off UNUSEDSIGNAL */  // the rounded sums fit 32 bits
  logic signed [63:0] blend[3];
  /* verilator lint_on UNUSEDSIGNAL */
  always_comb begin
    for (int a = 0; a < 3; a++) begin
      blend[a] = (s1_top[a] * (One - s1_wy) + s1_bottom[a] * s1_wy + Half) >>> Shift;
    end
  end
  always_ff @(posedge ap_clk) begin
    if (advance) begin
      s1_top <= top;
      s1_bottom <= bottom;
      s1_wy <= $signed({{(63 - W) {1'b0}}, wy});
      for (int a = 0; a < 3; a++) gradient[32*a+:32] <= blend[a][31:0];
    end
  end
endmodule
