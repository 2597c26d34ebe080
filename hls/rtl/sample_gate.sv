// Sample gate, the transparency and early-termination test, as hw::sample_kept: a shaded
// colour is kept unless all four channels are zero or, front to back, the ray's opacity
// (in front + (1 - in front) * own, the product rounded half up, saturated) has reached the
// termination opacity. One pipeline stage, one beat per clock; the stage holds when the output
// is not accepted. front_to_back and termination_opacity are plain register wires.
// beats_TDATA: colour r, g, b, a, in front, own (ACCUM_BITS each, r in the low bits).
// colours_TDATA: colour r, g, b, a, then the keep bit.
module sample_gate (
    input  logic                                      ap_clk,
    input  logic                                      ap_rst_n,
    input  logic                                      front_to_back,
    input  logic [31:0]                               termination_opacity,
    input  logic [6*erp_formats_pkg::ACCUM_BITS-1:0]  beats_TDATA,
    input  logic                                      beats_TVALID,
    output logic                                      beats_TREADY,
    output logic [4*erp_formats_pkg::ACCUM_BITS:0]    colours_TDATA,
    output logic                                      colours_TVALID,
    input  logic                                      colours_TREADY
);
  localparam int F = erp_formats_pkg::ACCUM_BITS;
  logic advance;
  assign advance = !colours_TVALID || colours_TREADY;
  assign beats_TREADY = advance;

  logic [F-1:0] in_front, own;
  assign in_front = beats_TDATA[4*F+:F];
  assign own = beats_TDATA[5*F+:F];
  logic transparent, terminated;
  logic [F-1:0] through;
  opacity_through opacity (
      .front(in_front),
      .own,
      .through
  );
  always_comb begin
    transparent = beats_TDATA[4*F-1:0] == '0;
    terminated = front_to_back && {{(32 - F) {1'b0}}, through} >= termination_opacity;
  end
  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) begin
      colours_TVALID <= 1'b0;
    end else if (advance) begin
      colours_TVALID <= beats_TVALID;
      colours_TDATA <= {!transparent && !terminated, beats_TDATA[4*F-1:0]};
    end
  end
endmodule
