// The opacity of a ray with `front` in front of its own opacity `own`: front + (1 - front) * own,
// the product rounded half up, then saturated, as hw::opacity_through. Combinational: the
// sample gate's termination test and the resample lane's front-to-back split both use it.
module opacity_through (
    input  logic [erp_formats_pkg::ACCUM_BITS-1:0] front,
    input  logic [erp_formats_pkg::ACCUM_BITS-1:0] own,
    output logic [erp_formats_pkg::ACCUM_BITS-1:0] through
);
  localparam int F = erp_formats_pkg::ACCUM_BITS;
  localparam logic [F:0] One = {1'b1, {F{1'b0}}};
  localparam logic [F+1:0] Max = {2'b00, {F{1'b1}}};
  localparam logic [2*F:0] Half = {{(F + 1) {1'b0}}, 1'b1, {(F - 1) {1'b0}}};
  /* verilator lint_off UNUSEDSIGNAL */  // the low F bits are what rounding drops
  logic [2*F:0] biased;
  /* verilator lint_on UNUSEDSIGNAL */
  logic [F+1:0] sum;
  always_comb begin
    biased = {{F{1'b0}}, One - {1'b0, front}} * {{(F + 1) {1'b0}}, own} + Half;
    sum = {2'b00, front} + {1'b0, biased[2*F:F]};
    through = sum > Max ? Max[F-1:0] : sum[F-1:0];
  end
endmodule
