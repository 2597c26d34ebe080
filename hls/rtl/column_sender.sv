// One direction of a PE's migration sender: the ray columns leaving this way round the ring
// between two slices (or, between regions, the old columns a neighbour's lane taps). It keeps
// the list the issuer makes and sends it row by row of the slice the columns leave, each row
// once it is written back (or at once, outside the rows that slice composites), so the words
// flow while the slice is still being composited: one bank read a clock when the bank grants
// the memory, the word out the next clock into a small queue towards the link. Cleared when a
// slice starts. words_TDATA: the parity of the slice the columns move into, the PE they move
// to, the ray's buffer address, then its buffer word.
module column_sender #(
    parameter int SA = 12,
    parameter int MAX_WINDOW = 256,
    localparam int KW = $clog2(MAX_WINDOW),
    localparam int RA = SA + 4,
    localparam int Word = 5 * erp_formats_pkg::ACCUM_BITS
) (
    input  logic                ap_clk,
    input  logic                ap_rst_n,
    input  logic                clear,
    // the list: next owner and column, while collecting; complete once scan_done
    input  logic                leave_valid,
    input  logic [KW+7:0]       leave_data,
    output logic                collecting,
    input  logic                scan_done,
    // the old window and the slice the columns leave
    input  logic [31:0]         rows,
    input  logic [31:0]         thirds,
    input  logic                half,
    input  logic [31:0]         old_y_first,
    input  logic [31:0]         old_y_last,
    input  logic [31:0]         old_row_base,
    input  logic                old_has_rays,
    input  logic [31:0]         rows_written,
    input  logic                parity,
    // the bank: a read wanted, granted this clock; the six memories' words the clock after
    output logic                read_wanted,
    output logic [RA-1:0]       read_address,
    input  logic                read_granted,
    input  logic [6*Word-1:0]   bank_data,
    output logic [9+RA+Word-1:0] words_TDATA,
    output logic                words_TVALID,
    input  logic                words_TREADY,
    output logic                sent  // every listed word has left
);
  typedef enum logic [1:0] {
    Collect,
    Send,
    Sent
  } state_t;
  state_t state;
  logic [KW+9:0] list[MAX_WINDOW];  // next owner, column / 3, column mod 3
  logic [31:0] count, at, row, base;
  logic [KW+9:0] entry;
  assign entry = list[at[KW-1:0]];
  assign collecting = state == Collect;

  // The row being sent is final: outside the rows the slice composites, or written back.
  logic row_final;
  assign row_final = !old_has_rays || row < old_y_first || row > old_y_last ||
      rows_written > old_row_base + (row - old_y_first);
  assign read_address = {half, row[0], entry[1:0], SA'(base + 32'(entry[2+:KW]))};
  logic [2:0] queued;
  logic read_valid;
  assign read_wanted = state == Send && row_final && queued + 3'(read_valid) < 3'd3;
  logic reading;
  assign reading = read_wanted && read_granted;

  logic [2:0] memory;
  logic [7:0] to;
  logic [RA-1:0] address;
  logic tag;
  always_ff @(posedge ap_clk) begin
    if (reading) begin
      memory <= (read_address[SA+2] ? 3'd3 : 3'd0) + 3'(read_address[SA+:2]);
      to <= entry[KW+2+:8];
      address <= read_address;
      tag <= parity;
    end
  end
  fifo #(
      .WIDTH(9 + RA + Word),
      .DEPTH(4)
  ) departing (
      .ap_clk,
      .ap_rst_n,
      .push(read_valid),
      .data({tag, to, address, bank_data[32'(memory)*Word+:Word]}),
      .pop(words_TVALID && words_TREADY),
      .head(words_TDATA),
      .count(queued)
  );
  assign words_TVALID = queued != 0;
  assign sent = state == Sent && !read_valid && queued == 0;

  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) begin
      state <= Collect;
      count <= 0;
      read_valid <= 1'b0;
    end else begin
      read_valid <= reading;
      case (state)
        Collect:
        if (leave_valid) begin
          list[count[KW-1:0]] <= {leave_data[KW+:8], KW'(32'(leave_data[KW-1:0]) / 32'd3),
                                  2'(32'(leave_data[KW-1:0]) % 32'd3)};
          count <= count + 1;
        end else if (scan_done) begin
          state <= count == 0 ? Sent : Send;
          at <= 0;
          row <= 0;
          base <= 0;
        end
        Send:
        if (reading) begin
          if (at + 1 == count) begin
            at <= 0;
            row <= row + 1;
            if (row[0]) base <= base + thirds;
            if (row + 1 == rows) state <= Sent;
          end else begin
            at <= at + 1;
          end
        end
        default: ;
      endcase
      if (clear) begin
        state <= Collect;
        count <= 0;
      end
    end
  end
endmodule
