// Compositor, back to front: rays = sample + (1 - sample.a) * partial, per channel, rounded
// half up then saturated, as hw::composite_b2f. Two pipeline stages, one beat per clock; the
// whole pipeline holds when the output is not accepted, so no beat is lost or repeated.
// beats_TDATA: sample r, g, b, a then partial r, g, b, a, ACCUM_BITS each, r in the low bits.
// rays_TDATA: r, g, b, a.
module compositor (
    input  logic                                      ap_clk,
    input  logic                                      ap_rst_n,
    input  logic [8*erp_formats_pkg::ACCUM_BITS-1:0]  beats_TDATA,
    input  logic                                      beats_TVALID,
    output logic                                      beats_TREADY,
    output logic [4*erp_formats_pkg::ACCUM_BITS-1:0]  rays_TDATA,
    output logic                                      rays_TVALID,
    input  logic                                      rays_TREADY
);
  localparam int F = erp_formats_pkg::ACCUM_BITS;
  localparam logic [F:0] One = {1'b1, {F{1'b0}}};
  localparam logic [F+1:0] Max = {2'b00, {F{1'b1}}};
  localparam logic [2*F:0] Half = {{(F + 1) {1'b0}}, 1'b1, {(F - 1) {1'b0}}};

  logic advance;
  assign advance = !rays_TVALID || rays_TREADY;
  assign beats_TREADY = advance;

  // Stage 1: (1 - alpha) * partial for every channel.
  logic [F:0] through;
  assign through = One - {1'b0, beats_TDATA[3*F+:F]};
  logic s1_valid;
  logic [F-1:0] s1_front[4];
  logic [2*F:0] s1_product[4];
  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) begin
      s1_valid <= 1'b0;
    end else if (advance) begin
      s1_valid <= beats_TVALID;
      // data registers load only with a valid beat, so an idle compositor holds still
      if (beats_TVALID) begin
        for (int c = 0; c < 4; c++) begin
          s1_front[c] <= beats_TDATA[c*F+:F];
          s1_product[c] <= {{F{1'b0}}, through} * {{(F + 1) {1'b0}}, beats_TDATA[(4+c)*F+:F]};
        end
      end
    end
  end

  // Stage 2: round, add the sample, saturate.
  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) begin
      rays_TVALID <= 1'b0;
    end else if (advance) begin
      rays_TVALID <= s1_valid;
      if (s1_valid) begin
        for (int c = 0; c < 4; c++) begin
          /* verilator lint_off UNUSEDSIGNAL */  // the low F bits are what rounding drops
          logic [2*F:0] biased;
          /* verilator lint_on UNUSEDSIGNAL */
          logic [F+1:0] sum;
          biased = s1_product[c] + Half;
          sum = {2'b00, s1_front[c]} + {1'b0, biased[2*F:F]};
          rays_TDATA[c*F+:F] <= sum > Max ? Max[F-1:0] : sum[F-1:0];
        end
      end
    end
  end
endmodule
