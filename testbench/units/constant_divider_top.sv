// Every divisor from 1 to 24 (3, and the array's P up to the P that 30 Hz asks for) at one
// width, for constant_divider_tb.cpp to drive with every value.
module constant_divider_top #(
    parameter int WIDTH = 16,
    localparam int Divisors = 24
) (
    input  logic [WIDTH-1:0]          value,
    output logic [Divisors*WIDTH-1:0] quotients,
    output logic [Divisors*8-1:0]     remainders
);
  for (genvar d = 1; d <= Divisors; d++) begin : g_divisor
    localparam int RW = d > 1 ? $clog2(d) : 1;
    logic [RW-1:0] remainder;
    constant_divider #(
        .WIDTH(WIDTH),
        .DIVISOR(d)
    ) divider (
        .value,
        .quotient(quotients[(d-1)*WIDTH+:WIDTH]),
        .remainder
    );
    assign remainders[(d-1)*8+:8] = 8'(remainder);
  end
endmodule
