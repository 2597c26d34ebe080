// Quotient and remainder of an unsigned WIDTH-bit value by a constant DIVISOR, without a
// divider: the quotient is the value times ceil(2^S / DIVISOR), shifted right by S, where
// S = WIDTH + ceil(log2 DIVISOR). The multiplier exceeds 2^S / DIVISOR by e / DIVISOR with
// e < DIVISOR <= 2^(S - WIDTH), so value * e < 2^S: the product exceeds value / DIVISOR by less
// than 1 / DIVISOR and the quotient is exact for every value. A power of two is a shift; any other divisor (3, or P = 24) a few adders of
// the multiplier's set bits. Combinational.
module constant_divider #(
    parameter int WIDTH = 16,
    parameter int DIVISOR = 3,
    localparam int RW = DIVISOR > 1 ? $clog2(DIVISOR) : 1
) (
    input  logic [WIDTH-1:0] value,
    output logic [WIDTH-1:0] quotient,
    output logic [RW-1:0]    remainder
);
  localparam int S = WIDTH + $clog2(DIVISOR);
  localparam int PW = WIDTH + S;  // the multiplier is at most 2^S
  localparam logic [63:0] Multiplier = ((64'd1 << S) + 64'(DIVISOR) - 64'd1) / 64'(DIVISOR);
  logic [PW-1:0] product;
  assign product = PW'(value) * PW'(Multiplier);
  assign quotient = product[S+:WIDTH];
  logic [WIDTH-1:0] below;  // the multiple of DIVISOR at or below the value
  assign below = quotient * WIDTH'(DIVISOR);
  assign remainder = RW'(value - below);
  /* verilator lint_off UNUSEDSIGNAL */  // the product's low bits are the fraction, dropped
  logic unused_fraction;
  assign unused_fraction = ^product[S-1:0];
  /* verilator lint_on UNUSEDSIGNAL */
endmodule
