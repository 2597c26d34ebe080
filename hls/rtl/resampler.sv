// Resampler: the 3x3 Bartlett merge of a nine-ray window, (sum of w * v + 8) >> 4 with weights
// 1,2,1 x 1,2,1, then saturated, as hw::bartlett_filter. Two pipeline stages, one window per
// clock, holding whole while the output waits.
// windows_TDATA: taps (-1,-1), (-1,0), ... (+1,+1), each r, g, b, a of ACCUM_BITS, tap 0 and
// r in the low bits; missing rays are zero. rays_TDATA: r, g, b, a.
module resampler (
    input  logic                                      ap_clk,
    input  logic                                      ap_rst_n,
    input  logic [36*erp_formats_pkg::ACCUM_BITS-1:0] windows_TDATA,
    input  logic                                      windows_TVALID,
    output logic                                      windows_TREADY,
    output logic [4*erp_formats_pkg::ACCUM_BITS-1:0]  rays_TDATA,
    output logic                                      rays_TVALID,
    input  logic                                      rays_TREADY
);
  localparam int F = erp_formats_pkg::ACCUM_BITS;
  localparam logic [F+3:0] Max = {4'b0000, {F{1'b1}}};

  logic advance;
  assign advance = !rays_TVALID || rays_TREADY;
  assign windows_TREADY = advance;

  // Stage 1: weighted sums (a weight of 2 or 4 is a shift). The registers load only with a
  // valid window, so an idle filter holds still; the sums are held at zero without one
  // (operand isolation: the adders stop toggling, and a simulator skips them).
  logic [F+3:0] total[4];
  always_comb begin
    for (int c = 0; c < 4; c++) begin
      total[c] = '0;
      if (windows_TVALID) begin
        for (int t = 0; t < 9; t++) begin
          // weight 4 in the centre, 2 on the edges' middles, 1 in the corners
          total[c] = total[c] + ((F + 4)'(windows_TDATA[(4*t+c)*F+:F]) <<
                                 (t == 4 ? 2 : (t % 2 == 1 ? 1 : 0)));
        end
      end
    end
  end
  logic s1_valid;
  logic [F+3:0] s1_total[4];
  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) begin
      s1_valid <= 1'b0;
    end else if (advance) begin
      s1_valid <= windows_TVALID;
      if (windows_TVALID) for (int c = 0; c < 4; c++) s1_total[c] <= total[c];
    end
  end

  // Stage 2: one rounding, then saturation.
  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) begin
      rays_TVALID <= 1'b0;
    end else if (advance) begin
      rays_TVALID <= s1_valid;
      if (s1_valid) begin
        for (int c = 0; c < 4; c++) begin
          logic [F+3:0] rounded;
          rounded = (s1_total[c] + (F + 4)'(8)) >> 4;
          rays_TDATA[c*F+:F] <= rounded > Max ? Max[F-1:0] : rounded[F-1:0];
        end
      end
    end
  end
endmodule
