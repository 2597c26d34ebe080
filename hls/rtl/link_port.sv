// The receiving end of a ring link: a neighbour's own columns (or gradient planes), row by row,
// lined up with this PE's columns. Each row of the sender has `sender_columns` words and each
// row into the bank `columns`; word lx of the output is the sender's word lx - INSERT_FIRST +
// DROP_FIRST. Across the ring's seam the interleave shifts by one column: the last PE's x + 1
// is PE 0's next column (DROP_FIRST), PE 0's x - 1 the last PE's previous one (INSERT_FIRST).
// Sender words beyond the row are dropped, output words beyond the sender's row are zero (the
// volume's edge, never read). The output is registered: a hop costs a clock. `words` counts
// what crossed the link.
// The two ends keep their own place in the row, one row apart at most: a word dropped from
// one row and a zero given in the other take the same clock, so a row costs no more clocks
// than the longer of its two ends.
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
  logic [31:0] emitted, taken;  // the output's place in its row, the input's in its own
  logic in_ahead, out_ahead;    // the input (output) is a row ahead of the other end
  logic signed [32:0] source, target;
  // The sender's word the next output is, and the output the next sender word is.
  assign source = $signed({1'b0, emitted}) - 33'(INSERT_FIRST) + 33'(DROP_FIRST);
  assign target = $signed({1'b0, taken}) + 33'(INSERT_FIRST) - 33'(DROP_FIRST);
  logic in_last, out_last, needed, pad, pass, skip, advance, emit, live;
  assign advance = !out_TVALID || out_TREADY;
  assign live = columns != 0 && sender_columns != 0;  // rows to line up: the registers are set
  always_comb begin
    in_last = taken == sender_columns - 1;
    out_last = emitted == columns - 1;
    needed = target >= 0 && target < $signed({1'b0, columns});
    pad = source < 0 || source >= $signed({1'b0, sender_columns});
    pass = !pad && !in_ahead && !out_ahead && $signed({1'b0, taken}) == source;
    // A word no output of its row takes (or of a row the output has left) is dropped, but the
    // input goes no further than a row ahead.
    skip = live && (out_ahead || !needed) && !(in_ahead && in_last);
  end
  assign in_TREADY = skip || (pass && advance);
  assign emit = live && advance && ((pad && !(out_ahead && out_last)) || (pass && in_TVALID));
  logic in_wrap, out_wrap;
  assign in_wrap = in_TVALID && in_TREADY && in_last;
  assign out_wrap = emit && out_last;
  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) begin
      emitted <= 0;
      taken <= 0;
      in_ahead <= 1'b0;
      out_ahead <= 1'b0;
      words <= 0;
      out_TVALID <= 1'b0;
    end else begin
      if (advance) out_TVALID <= emit;
      if (emit) emitted <= out_last ? 0 : emitted + 1;
      if (in_TVALID && in_TREADY) begin
        taken <= in_last ? 0 : taken + 1;
        words <= words + 1;
      end
      // A row ahead: whichever end finished its row while the other had not.
      if (in_wrap && !out_wrap) begin
        if (out_ahead) out_ahead <= 1'b0;
        else in_ahead <= 1'b1;
      end else if (out_wrap && !in_wrap) begin
        if (in_ahead) in_ahead <= 1'b0;
        else out_ahead <= 1'b1;
      end
    end
  end
  always_ff @(posedge ap_clk) begin
    if (emit) out_TDATA <= pad ? '0 : in_TDATA;
  end
endmodule
