// The receiving end of a ring link: a neighbour's own columns (or gradient planes), row by row,
// lined up with this PE's columns. Each row of the sender has `sender_columns` words and each
// row into the bank `columns`; word lx of the output is the sender's word lx - INSERT_FIRST +
// DROP_FIRST. Across the ring's seam the interleave shifts by one column: the last PE's x + 1
// is PE 0's next column (DROP_FIRST), PE 0's x - 1 the last PE's previous one (INSERT_FIRST).
// Sender words beyond the row are dropped, output words beyond the sender's row are zero (the
// volume's edge, never read). The output is registered: a hop costs a clock. `words` counts
// what crossed the link.
module link_port #(
    parameter int WIDTH = 16,
    parameter bit INSERT_FIRST = 1'b0,
    parameter bit DROP_FIRST = 1'b0
) (
    input  logic             ap_clk,
    input  logic             ap_rst_n,
    input  logic [31:0]      sender_columns,
    input  logic [31:0]      columns,
    input  logic [WIDTH-1:0] in_TDATA,
    input  logic             in_TVALID,
    output logic             in_TREADY,
    output logic [WIDTH-1:0] out_TDATA,
    output logic             out_TVALID,
    input  logic             out_TREADY,
    output logic [63:0]      words
);
  logic [31:0] emitted, taken;  // this row's words out and in
  logic signed [32:0] source;   // the sender's word the next output is
  assign source = $signed({1'b0, emitted}) - 33'(INSERT_FIRST) + 33'(DROP_FIRST);
  logic row_out, pad, pass, skip, advance, emit;
  assign advance = !out_TVALID || out_TREADY;
  always_comb begin
    row_out = emitted == columns;
    pad = !row_out && (source < 0 || source >= $signed({1'b0, sender_columns}));
    skip = taken < sender_columns && (row_out || (!pad && $signed({1'b0, taken}) < source));
    pass = !row_out && !pad && !skip;
  end
  assign in_TREADY = skip || (pass && advance);
  assign emit = advance && (pad || (pass && in_TVALID));
  logic next_row;
  assign next_row = row_out && taken == sender_columns;
  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) begin
      emitted <= 0;
      taken <= 0;
      words <= 0;
      out_TVALID <= 1'b0;
    end else begin
      if (advance) out_TVALID <= emit;
      if (next_row) begin
        emitted <= 0;
        taken <= 0;
      end else begin
        if (emit) emitted <= emitted + 1;
        if (in_TVALID && in_TREADY) begin
          taken <= taken + 1;
          words <= words + 1;
        end
      end
    end
  end
  always_ff @(posedge ap_clk) begin
    if (emit) out_TDATA <= pad ? '0 : in_TDATA;
  end
endmodule
