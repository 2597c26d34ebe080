// A PE's resample lane, between regions: it fills the new window's columns this PE owns into
// the other half of its buffer bank, one new ray a clock. Back to front new ray (j, jy) is the
// Bartlett merge of the old rays around its centre (c, c_y), c = 2 (x_first' + j) - shift_x -
// x_first and c_y likewise: the lane walks down the new column reading two old rows a clock,
// the three columns c - 1 .. c + 1 of each (this PE's own old columns and those its neighbours
// sent over the ring into the same addresses). The bank's six memories (row parity, column
// mod 3) hold those six rays apart. Rows c_y and c_y + 1 with the row c_y - 1 read the clock
// before make the 3x3 window of the filter (the resampler module); old rays outside the old
// window are empty. Front to back new ray (j, jy) starts empty, with the opacity in front of
// it split from the old region's: its parents along x are (x_first' + j + shift_x) / 2 and,
// when that is odd, the column after (shift_x is the new region's); along y likewise. The lane
// reads the parents' row pair a clock (the pair moves on after each odd child row), takes each
// parent's opacity through the old region (its opacity in front and its own, the region's
// part) and writes (sum of the four + 2) >> 2 as the new ray's opacity in front. At the
// frame's start (clear) it writes the first window's columns empty. The lane owns the bank's
// ports while it runs, between the last slice of one region and the first of the next.
// Started by ap_ctrl_hs; ap_done once the last column is written.
// A buffer address: region half, row parity, column mod 3, then
// (row >> 1) * ceil(columns / 3) + column / 3 in SA bits.
module resample_lane #(
    parameter int SA = 12,
    parameter int MAX_WINDOW = 256,
    localparam int KW = $clog2(MAX_WINDOW)
) (
    input  logic                                     ap_clk,
    input  logic                                     ap_rst_n,
    input  logic [7:0]                               id,  // strapped by pe_array
    input  logic                                     ap_start,
    output logic                                     ap_done,
    output logic                                     ap_idle,
    input  logic                                     clear,
    input  logic                                     front_to_back,
    input  logic signed [31:0]                       src_x_first,
    input  logic signed [31:0]                       src_x_count,
    input  logic signed [31:0]                       src_y_first,
    input  logic signed [31:0]                       src_y_count,
    input  logic [31:0]                              src_thirds,  // ceil(columns / 3)
    input  logic signed [31:0]                       dst_x_first,
    input  logic signed [31:0]                       dst_x_count,
    input  logic signed [31:0]                       dst_y_first,
    input  logic signed [31:0]                       dst_y_count,
    input  logic [31:0]                              dst_thirds,
    input  logic signed [31:0]                       shift_x,
    input  logic signed [31:0]                       shift_y,
    input  logic                                     src_half,
    input  logic                                     dst_half,
    // the new window's owners
    output logic [KW-1:0]                            owner_column,
    input  logic [7:0]                               owner,
    // the bank's six memories: addresses, and the words a clock later
    output logic                                     read_enable,
    output logic [6*(SA+1)-1:0]                      read_address,
    input  logic [30*erp_formats_pkg::ACCUM_BITS-1:0] read_data,
    output logic                                     write_enable,
    output logic [SA+3:0]                            write_address,
    output logic [5*erp_formats_pkg::ACCUM_BITS-1:0] write_data
);
  localparam int F = erp_formats_pkg::ACCUM_BITS;
  localparam int R = 4 * F;  // one ray, without the opacity in front
  localparam int B = 5 * F;  // a bank word: the ray, then the opacity in front

  typedef enum logic [2:0] {
    Idle,
    Find,
    Clear,
    Walk,
    Drain
  } state_t;
  state_t state;
  assign ap_idle = state == Idle;

  logic [31:0] column, column_third;  // the new column, column / 3
  logic [1:0] column_mod;
  assign owner_column = column[KW-1:0];

  // The old columns the new column reads: back to front the three around its centre, front
  // to back its one or two parents (the third tap reads the second again, unused).
  logic clearing, splitting;
  logic signed [31:0] centre, twice_x, tap_column[3];
  logic [KW:0] tap_index[3];
  always_comb begin
    centre = 2 * (dst_x_first + $signed(column)) - shift_x - src_x_first;
    twice_x = dst_x_first + $signed(column) + shift_x;
    for (int k = 0; k < 3; k++) begin
      tap_column[k] = centre - 1 + k;
      if (front_to_back) begin
        tap_column[k] = (twice_x >>> 1) + $signed({31'b0, k != 0 && twice_x[0]}) - src_x_first;
      end
      tap_index[k] = tap_column[k][KW:0];
    end
  end
  logic tap_valid[3];
  logic [1:0] tap_mod[3];
  logic [KW:0] tap_third[3];
  logic [1:0] index_mod[3];  // each tap's column / 3 and mod 3, registered as tap_third, tap_mod
  logic [KW:0] index_third[3];
  for (genvar k = 0; k < 3; k++) begin : g_tap_thirds
    constant_divider #(
        .WIDTH(KW + 1),
        .DIVISOR(3)
    ) thirds_of (
        .value(tap_index[k]),
        .quotient(index_third[k]),
        .remainder(index_mod[k])
    );
  end

  // The walk: row pairs (a, a + 1). Back to front a = c_y(0) - 2 + 2 i for i = 0 .. rows, so
  // a's parity is the same all the way; front to back a = (y_first' + jy + shift_y) / 2 -
  // y_first for child row jy, moving on a row after each odd child. `pair_base` is
  // (a >> 1) * ceil(old columns / 3).
  logic signed [31:0] first_pair, pair_row, pair_base, first_base;
  logic [31:0] pairs_left, written, write_base;
  logic pair_odd, first_odd, child_odd, first_child_odd;
  // The first pair's row and base, the same for every new column.
  always_ff @(posedge ap_clk) begin
    if (ap_start && state == Idle) begin
      logic signed [31:0] a, twice_y;
      twice_y = dst_y_first + shift_y;
      a = front_to_back ? (twice_y >>> 1) - src_y_first :
                          2 * dst_y_first - shift_y - src_y_first - 2;
      first_pair <= a;
      first_base <= (a >>> 1) * $signed(src_thirds);
      first_odd <= a[0];
      first_child_odd <= twice_y[0];
    end
  end

  logic reading;
  assign reading = state == Walk && pairs_left != 0;
  assign read_enable = reading;
  // Row a lives in the memories of its parity, row a + 1 in the others'; column k in those of
  // its mod 3.
  always_comb begin
    read_address = '0;
    for (int k = 0; k < 3; k++) begin
      for (int r = 0; r < 2; r++) begin
        logic parity;
        logic signed [31:0] base;
        parity = pair_odd ^ r[0];
        base = r == 1 && pair_odd ? pair_base + $signed(src_thirds) : pair_base;
        read_address[(3 * 32'(parity) + 32'(tap_mod[k]))*(SA+1)+:SA+1] =
            {src_half, SA'(base + $signed(32'(tap_third[k])))};
      end
    end
  end

  // A clock later: the pair's six words, empty outside the old window.
  logic got_valid, got_first, got_child_odd;
  logic got_row_valid[2], got_tap_valid[3];
  logic got_odd;
  logic [1:0] got_mod[3];
  always_ff @(posedge ap_clk) begin
    got_row_valid[0] <= pair_row >= 0 && pair_row < src_y_count;
    got_row_valid[1] <= pair_row + 1 >= 0 && pair_row + 1 < src_y_count;
    for (int k = 0; k < 3; k++) begin
      got_tap_valid[k] <= tap_valid[k];
      got_mod[k] <= tap_mod[k];
    end
    got_odd <= pair_odd;
    got_first <= pair_row == first_pair;
    got_child_odd <= child_odd;
  end
  logic [B-1:0] got[2][3];  // rows a and a + 1
  logic [R-1:0] above[3];  // row a - 1
  always_comb begin
    for (int r = 0; r < 2; r++) begin
      for (int k = 0; k < 3; k++) begin
        logic [2:0] m;
        m = (got_odd ^ r[0] ? 3'd3 : 3'd0) + 3'(got_mod[k]);
        got[r][k] = got_valid && got_row_valid[r] && got_tap_valid[k] ? read_data[32'(m)*B+:B] :
            '0;
      end
    end
  end
  always_ff @(posedge ap_clk) begin
    if (got_valid) begin
      for (int k = 0; k < 3; k++) above[k] <= got[1][k][R-1:0];
    end
  end
  logic [36*F-1:0] taps;
  always_comb begin
    for (int k = 0; k < 3; k++) begin
      taps[k*R+:R] = above[k];
      taps[(3+k)*R+:R] = got[0][k][R-1:0];
      taps[(6+k)*R+:R] = got[1][k][R-1:0];
    end
  end

  // Front to back: each parent's opacity through the old region, registered, then the split.
  // An even child row reads its parent row twice.
  logic [F-1:0] through[4];
  for (genvar t = 0; t < 4; t++) begin : g_through
    logic [2*F-1:0] parent;  // its own opacity, then the opacity in front
    assign parent = got[t >= 2 && got_child_odd ? 1 : 0][t % 2][3*F+:2*F];
    opacity_through opacity (
        .front(parent[F+:F]),
        .own(parent[F-1:0]),
        .through(through[t])
    );
  end
  logic split_valid;
  logic [F-1:0] split_through[4];
  logic [F+1:0] split_sum;
  always_ff @(posedge ap_clk) begin
    if (got_valid && splitting) for (int t = 0; t < 4; t++) split_through[t] <= through[t];
  end
  always_comb begin
    split_sum = 2;
    for (int t = 0; t < 4; t++) split_sum = split_sum + (F + 2)'(split_through[t]);
  end

  logic [R-1:0] merged;
  logic merged_valid;
  /* verilator lint_off PINCONNECTEMPTY */
  resampler filter (
      .ap_clk,
      .ap_rst_n,
      .windows_TDATA(taps),
      .windows_TVALID(got_valid && !got_first && !splitting),
      .windows_TREADY(),
      .rays_TDATA(merged),
      .rays_TVALID(merged_valid),
      .rays_TREADY(1'b1)
  );
  /* verilator lint_on PINCONNECTEMPTY */

  // New ray (column, jy) at {dst half, jy parity, column mod 3, (jy >> 1) * thirds + column / 3}.
  logic [31:0] row;
  assign write_enable = state == Clear || merged_valid || split_valid;
  assign write_address = {dst_half, row[0], column_mod, SA'(write_base + column_third)};
  assign write_data = state == Clear ? '0 : splitting ? {split_sum[F+1:2], R'(0)} : {F'(0), merged};

  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) begin
      state <= Idle;
      ap_done <= 1'b0;
      got_valid <= 1'b0;
      split_valid <= 1'b0;
    end else begin
      ap_done <= 1'b0;
      got_valid <= reading;
      split_valid <= got_valid && splitting;
      if (reading) begin
        pairs_left <= pairs_left - 1;
        if (!splitting) begin
          pair_row <= pair_row + 2;
          pair_base <= pair_base + $signed(src_thirds);
        end else begin
          child_odd <= !child_odd;
          if (child_odd) begin
            pair_row <= pair_row + 1;
            pair_odd <= !pair_odd;
            if (pair_odd) pair_base <= pair_base + $signed(src_thirds);
          end
        end
      end
      if (write_enable) begin
        row <= row + 1;
        written <= written + 1;
        if (row[0]) write_base <= write_base + dst_thirds;
      end
      case (state)
        Idle:
        if (ap_start) begin
          clearing <= clear;
          splitting <= !clear && front_to_back;
          column <= 0;
          column_third <= 0;
          column_mod <= 0;
          state <= Find;
        end
        Find:
        if ($signed(column) == dst_x_count) begin
          state <= Idle;
          ap_done <= 1'b1;
        end else if (owner != id) begin
          column <= column + 1;
          column_third <= column_mod == 2 ? column_third + 1 : column_third;
          column_mod <= column_mod == 2 ? 0 : column_mod + 1;
        end else begin
          row <= 0;
          written <= 0;
          write_base <= 0;
          for (int k = 0; k < 3; k++) begin
            tap_valid[k] <= tap_column[k] >= 0 && tap_column[k] < src_x_count;
            tap_third[k] <= index_third[k];
            tap_mod[k] <= index_mod[k];
          end
          pair_row <= first_pair;
          pair_base <= first_base;
          pair_odd <= first_odd;
          child_odd <= first_child_odd;
          pairs_left <= 32'(dst_y_count) + (splitting ? 0 : 1);
          state <= clearing ? Clear : Walk;
        end
        Clear:
        if ($signed(row + 1) == dst_y_count) state <= Drain;
        Walk: if (pairs_left == 1) state <= Drain;
        Drain:
        if ($signed(written) == dst_y_count || (write_enable && $signed(written + 1) == dst_y_count))
        begin
          column <= column + 1;
          column_third <= column_mod == 2 ? column_third + 1 : column_third;
          column_mod <= column_mod == 2 ? 0 : column_mod + 1;
          state <= Find;
        end
        default: state <= Idle;
      endcase
    end
  end
endmodule
