// One direction of a PE's migration sender: the ray columns leaving this way round the ring
// between two slices (or, between regions, the old columns a neighbour's lane taps). It keeps
// the list the issuer makes and sends it a row pair at a time of the slice the columns leave:
// first the pairs that slice does not composite (final already), then the others, each row
// once it is written back, so the words flow while the slice is still being composited: one
// bank read a clock, the word out the next clock into a small queue towards the link. The
// list is kept in three parts by column mod 3; with the row's parity that is the bank memory a
// ray lives in, and each clock the sender reads a word of the pair whose memory the join and
// the compositor leave free (`free`). The join may read one memory many clocks running (a
// PE's own columns need not alternate mod 3), so six memories to choose from keep the sender
// going; a word carries its address, so the receiver does not mind the order within a pair.
// Cleared when a slice starts. words_TDATA: the parity of the slice the columns move into,
// the PE they move to, the ray's buffer address, then its buffer word.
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
    input  logic [SA-1:0]       thirds,  // ceil(columns / 3): a row pair's words
    input  logic                half,
    input  logic [31:0]         old_y_first,
    input  logic [31:0]         old_y_last,
    input  logic [31:0]         old_row_base,
    input  logic                old_has_rays,
    input  logic [31:0]         rows_written,
    input  logic                parity,
    // the bank: a read wanted, granted this clock; the six memories' words the clock after
    input  logic [5:0]          free,  // the memories (row parity, column mod 3) free to read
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
  // Per part (column mod 3): next owner and column / 3 of each listed column.
  localparam int PartLength = (MAX_WINDOW + 2) / 3;
  localparam int PW = $clog2(PartLength + 1);  // a count
  localparam int IW = $clog2(PartLength);  // an index
  logic [KW+7:0] part0[PartLength], part1[PartLength], part2[PartLength];
  logic [PW-1:0] count[3];
  assign collecting = state == Collect;

  // `sending` counts the row pairs sent; `pair` is the one it stands for: the pairs before the
  // slice's run, those after it, then those of the run in order.
  logic [31:0] sending, pair, pairs, pairs_before, pairs_after;
  assign pairs = (rows + 1) >> 1;
  assign pairs_before = old_has_rays ? old_y_first >> 1 : pairs;
  assign pairs_after = old_has_rays ? pairs - 1 - (old_y_last >> 1) : 0;
  always_comb begin
    if (sending < pairs_before) pair = sending;
    else if (sending < pairs_before + pairs_after) pair = (old_y_last >> 1) + 1 + (sending - pairs_before);
    else pair = pairs_before + (sending - pairs_before - pairs_after);
  end
  logic [SA-1:0] base;  // the pair's first word
  assign base = SA'(pair) * thirds;
  // Per row of the pair: there, and final (outside the rows the slice composites, or written
  // back).
  logic [31:0] row[2];
  logic row_ready[2];
  always_comb begin
    for (int p = 0; p < 2; p++) begin
      row[p] = 2 * pair + 32'(p);
      row_ready[p] = row[p] < rows && (!old_has_rays || row[p] < old_y_first ||
          row[p] > old_y_last || rows_written > old_row_base + (row[p] - old_y_first));
    end
  end
  // Per row of the pair and part: the next listed column.
  logic [PW-1:0] at[2][3];
  logic [KW+7:0] entry[2][3];
  always_comb begin
    for (int p = 0; p < 2; p++) begin
      entry[p][0] = part0[at[p][0][IW-1:0]];
      entry[p][1] = part1[at[p][1][IW-1:0]];
      entry[p][2] = part2[at[p][2][IW-1:0]];
    end
  end
  // A word of the pair left to send whose memory is free: its row's parity and part. Of those,
  // the one with the most words left, so that the pair's last words are not all in one memory
  // (the one the join may be reading).
  logic pick_odd;
  logic [1:0] pick;
  logic pickable;
  logic [PW-1:0] most_left, words_left;
  always_comb begin
    pick_odd = 1'b0;
    pick = 2'd0;
    pickable = 1'b0;
    most_left = '0;
    for (int p = 0; p < 2; p++) begin
      for (int m = 0; m < 3; m++) begin
        words_left = count[m] - at[p][m];
        if (row_ready[p] && words_left != '0 && free[3*p+m] && words_left > most_left) begin
          pick_odd = p[0];
          pick = 2'(m);
          pickable = 1'b1;
          most_left = words_left;
        end
      end
    end
  end
  logic [KW+7:0] picked;
  assign picked = entry[pick_odd][pick];
  assign read_address = {half, pick_odd, pick, base + SA'(picked[KW-1:0])};
  logic [2:0] queued;
  logic read_valid;
  assign read_wanted = state == Send && pickable && queued + 3'(read_valid) < 3'd3;
  logic reading;
  assign reading = read_wanted && read_granted;
  // This read is the pair's last: every other row and part is through (a row past the window's
  // last has nothing to send).
  logic pair_complete;
  always_comb begin
    pair_complete = 1'b1;
    for (int p = 0; p < 2; p++) begin
      for (int m = 0; m < 3; m++) begin
        if (row[p] < rows && (p[0] == pick_odd && 2'(m) == pick ? at[p][m] + PW'(1) != count[m] :
                              at[p][m] != count[m])) begin
          pair_complete = 1'b0;
        end
      end
    end
  end

  logic [2:0] memory;
  logic [7:0] to;
  logic [RA-1:0] address;
  logic tag;
  always_ff @(posedge ap_clk) begin
    if (reading) begin
      memory <= (read_address[SA+2] ? 3'd3 : 3'd0) + 3'(read_address[SA+:2]);
      to <= picked[KW+:8];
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
      for (int m = 0; m < 3; m++) count[m] <= '0;
      read_valid <= 1'b0;
    end else begin
      read_valid <= reading;
      case (state)
        Collect:
        if (leave_valid) begin
          logic [31:0] column;
          logic [KW-1:0] third;
          logic [1:0] part;
          column = 32'(leave_data[KW-1:0]);
          third = KW'(column / 32'd3);
          part = 2'(column % 32'd3);
          case (part)
            2'd0: part0[count[0][IW-1:0]] <= {leave_data[KW+:8], third};
            2'd1: part1[count[1][IW-1:0]] <= {leave_data[KW+:8], third};
            default: part2[count[2][IW-1:0]] <= {leave_data[KW+:8], third};
          endcase
          count[part] <= count[part] + PW'(1);
        end else if (scan_done) begin
          state <= count[0] == 0 && count[1] == 0 && count[2] == 0 ? Sent : Send;
          for (int p = 0; p < 2; p++) for (int m = 0; m < 3; m++) at[p][m] <= '0;
          sending <= 0;
        end
        Send:
        if (reading) begin
          if (pair_complete) begin
            for (int p = 0; p < 2; p++) for (int m = 0; m < 3; m++) at[p][m] <= '0;
            sending <= sending + 1;
            if (sending + 1 == pairs) state <= Sent;
          end else begin
            at[pick_odd][pick] <= at[pick_odd][pick] + PW'(1);
          end
        end
        default: ;
      endcase
      if (clear) begin
        state <= Collect;
        for (int m = 0; m < 3; m++) count[m] <= '0;
      end
    end
  end
endmodule
