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
    // the old window and the slice the columns leave, as they stand at scan_done
    input  logic [31:0]         rows,
    input  logic [SA-1:0]       thirds,  // ceil(columns / 3): a row pair's words
    input  logic                half,
    input  logic [31:0]         old_y_first,
    input  logic [31:0]         old_y_last,
    input  logic [31:0]         old_row_base,
    input  logic                old_has_rays,
    input  logic [31:0]         rows_written,
    input  logic                parity,
    // the bank: the six memories (row parity, column mod 3) free to read this clock, less the
    // one another sender reads (`taken`, known late in the clock); a read wanted is a read made,
    // its words the clock after
    input  logic [5:0]          free,
    input  logic                taken_valid,
    input  logic [2:0]          taken,
    output logic                read_wanted,
    output logic [RA-1:0]       read_address,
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

  // The old window, latched at scan_done, so that the pair order below comes from registers.
  // `sending` counts the row pairs sent; `pair` is the one it stands for: the pairs before the
  // slice's run, those after it, then those of the run in order.
  logic [31:0] rows_l, y_first_l, y_last_l, written_base_l;  // written_base: row_base - y_first
  logic has_rays_l;
  logic [31:0] pairs_l, run_start_l, after_end_l, after_start_l;
  logic [31:0] pairs, pairs_before, pairs_after;
  assign pairs = (rows + 1) >> 1;
  assign pairs_before = old_has_rays ? old_y_first >> 1 : pairs;
  assign pairs_after = old_has_rays ? pairs - 1 - (old_y_last >> 1) : 0;
  function automatic logic [31:0] pair_of(input logic [31:0] s, input logic [31:0] run_start,
                                          input logic [31:0] after_end,
                                          input logic [31:0] after_start);
    if (s < run_start) pair_of = s;
    else if (s < after_end) pair_of = after_start + (s - run_start);
    else pair_of = run_start + (s - after_end);
  endfunction
  logic [31:0] sending, pair;
  logic [SA-1:0] base;  // the pair's first word
  assign base = SA'(pair) * thirds;
  // Per row of the pair: there, and final (outside the rows the slice composites, or written
  // back).
  // The choice below matters only while sending: outside Send it is held at zero, which lets a
  // simulator skip it on most clocks of a frame.
  logic sending_now;
  assign sending_now = state == Send;
  logic [31:0] row[2];
  logic row_ready[2];
  always_comb begin
    for (int p = 0; p < 2; p++) begin
      row[p] = '0;
      row_ready[p] = 1'b0;
      if (sending_now) begin
        row[p] = 2 * pair + 32'(p);
        row_ready[p] = row[p] < rows_l && (!has_rays_l || row[p] < y_first_l ||
            row[p] > y_last_l || rows_written > written_base_l + row[p]);
      end
    end
  end
  // Per row of the pair and part (candidate c = 3 * row + part, the memory it is read from):
  // the next listed column, its words left, and its bank address.
  logic [PW-1:0] at[6], left[6];
  logic [KW+7:0] entry[6];
  logic [RA-1:0] address_of[6];
  logic readable[6];
  always_comb begin
    for (int c = 0; c < 6; c++) begin
      entry[c] = '0;
      address_of[c] = '0;
      readable[c] = 1'b0;
      if (sending_now) begin
        case (c % 3)
          0: entry[c] = part0[at[c][IW-1:0]];
          1: entry[c] = part1[at[c][IW-1:0]];
          default: entry[c] = part2[at[c][IW-1:0]];
        endcase
        address_of[c] = {half, c >= 3, 2'(c % 3), base + SA'(entry[c][KW-1:0])};
        readable[c] = row_ready[c / 3] && left[c] != '0 && free[c];
      end
    end
  end
  // The candidate to read: of those readable, the one with the most words left (so that the
  // pair's last words are not all in one memory, the one the join may be reading), the lowest
  // first on a tie. Picked by a tree, and once per memory `taken` may name, so that the late
  // `taken` only selects among finished picks. A candidate as a word: readable, words left,
  // index.
  localparam int CW = 1 + PW + 3;
  function automatic logic [CW-1:0] better(input logic [CW-1:0] a, input logic [CW-1:0] b);
    better = b[CW-1] && (!a[CW-1] || b[CW-2:3] > a[CW-2:3]) ? b : a;
  endfunction
  function automatic logic [CW-1:0] pick_without(input logic [6*CW-1:0] c, input int skip);
    logic [CW-1:0] k[6];
    for (int i = 0; i < 6; i++) begin
      k[i] = c[i*CW+:CW];
      if (i == skip) k[i][CW-1] = 1'b0;
    end
    pick_without = better(better(better(k[0], k[1]), better(k[2], k[3])), better(k[4], k[5]));
  endfunction
  logic [6*CW-1:0] candidates;
  logic [CW-1:0] pick_free, pick_taken[6], picked_one;
  always_comb begin
    for (int c = 0; c < 6; c++) candidates[c*CW+:CW] = {readable[c], left[c], 3'(c)};
    pick_free = '0;
    for (int m = 0; m < 6; m++) pick_taken[m] = '0;
    picked_one = '0;
    if (sending_now) begin
      pick_free = pick_without(candidates, 6);
      for (int m = 0; m < 6; m++) pick_taken[m] = pick_without(candidates, m);
      picked_one = pick_free;
      if (taken_valid) begin
        for (int m = 0; m < 6; m++) if (taken == 3'(m)) picked_one = pick_taken[m];
      end
    end
  end
  logic [2:0] pick;
  assign pick = picked_one[2:0];
  logic [7:0] picked_to;  // the PE the picked column moves to
  assign picked_to = entry[pick][KW+:8];
  assign read_address = address_of[pick];
  logic [2:0] queued;
  logic read_valid;
  assign read_wanted = state == Send && picked_one[CW-1] && queued + 3'(read_valid) < 3'd3;
  logic reading;
  assign reading = read_wanted;
  // Were candidate c read now, it would be the pair's last: every other row and part is through
  // (a row past the window's last has nothing to send).
  logic complete_if[6], pair_complete;
  always_comb begin
    for (int c = 0; c < 6; c++) begin
      complete_if[c] = 1'b1;
      if (sending_now) begin
        for (int o = 0; o < 6; o++) begin
          if (row[o / 3] < rows_l && left[o] != (o == c ? PW'(1) : PW'(0))) complete_if[c] = 1'b0;
        end
      end
    end
    pair_complete = complete_if[pick];
  end

  logic [2:0] memory;
  logic [7:0] to;
  logic [RA-1:0] address;
  logic tag;
  always_ff @(posedge ap_clk) begin
    if (reading) begin
      memory <= pick;
      to <= picked_to;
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

  // The leaving column's third of the window and its part (column mod 3).
  logic [KW-1:0] third;
  logic [1:0] part;
  constant_divider #(
      .WIDTH(KW),
      .DIVISOR(3)
  ) thirds_of (
      .value(leave_data[KW-1:0]),
      .quotient(third),
      .remainder(part)
  );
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
          case (part)
            2'd0: part0[count[0][IW-1:0]] <= {leave_data[KW+:8], third};
            2'd1: part1[count[1][IW-1:0]] <= {leave_data[KW+:8], third};
            default: part2[count[2][IW-1:0]] <= {leave_data[KW+:8], third};
          endcase
          count[part] <= count[part] + PW'(1);
        end else if (scan_done) begin
          state <= count[0] == 0 && count[1] == 0 && count[2] == 0 ? Sent : Send;
          for (int c = 0; c < 6; c++) begin
            at[c] <= '0;
            left[c] <= count[c%3];
          end
          sending <= 0;
          pair <= pair_of(0, pairs_before, pairs_before + pairs_after, (old_y_last >> 1) + 1);
          rows_l <= rows;
          y_first_l <= old_y_first;
          y_last_l <= old_y_last;
          written_base_l <= old_row_base - old_y_first;
          has_rays_l <= old_has_rays;
          pairs_l <= pairs;
          run_start_l <= pairs_before;
          after_end_l <= pairs_before + pairs_after;
          after_start_l <= (old_y_last >> 1) + 1;
        end
        Send:
        if (reading) begin
          if (pair_complete) begin
            for (int c = 0; c < 6; c++) begin
              at[c] <= '0;
              left[c] <= count[c%3];
            end
            sending <= sending + 1;
            pair <= pair_of(sending + 1, run_start_l, after_end_l, after_start_l);
            if (sending + 1 == pairs_l) state <= Sent;
          end else begin
            at[pick] <= at[pick] + PW'(1);
            left[pick] <= left[pick] - PW'(1);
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
