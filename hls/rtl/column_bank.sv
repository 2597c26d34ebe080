// Column banks of one PE with the bilinear filter behind them. The PE holds only its own voxel
// columns of a slice (x = lx * P + ID) and, lined up with them, its right neighbour's (x + 1,
// over the ring), each split by row parity so that a footprint reads one word from each of four
// banks per clock. The banks are double-buffered: the distributor and the link fill one buffer
// while the rays of the slice before sample the other, so a slice costs max(load, rays), not
// their sum. A buffer is full when `columns` x `rows` words of both streams are in; it is
// released by the slice's end beat.
// own_TDATA, right_TDATA: voxel words, column after column (y fastest), lx = 0 first.
// requests_TDATA: x position (bits 31:0) and y position (63:32), 2^-WEIGHT_BITS voxels, of a
// ray this PE owns (floor(x), clamped to nx - 2, is one of its columns); bit 64 marks the
// slice's end beat, which samples nothing. samples_TDATA: the sample.
module column_bank #(
    parameter int P = 1,
    parameter int ID = 0,
    parameter int MAX_COLUMNS = 256,
    parameter int MAX_ROWS = 256
) (
    input  logic        ap_clk,
    input  logic        ap_rst_n,
    input  logic [31:0] nx,
    input  logic [31:0] ny,
    input  logic [31:0] columns,  // this PE's columns of a slice: ceil((nx - ID) / P)
    input  logic [15:0] own_TDATA,
    input  logic        own_TVALID,
    output logic        own_TREADY,
    input  logic [15:0] right_TDATA,
    input  logic        right_TVALID,
    output logic        right_TREADY,
    input  logic [64:0] requests_TDATA,
    input  logic        requests_TVALID,
    output logic        requests_TREADY,
    output logic [15:0] samples_TDATA,
    output logic        samples_TVALID,
    input  logic        samples_TREADY,
    // buffers holding a whole slice, for the PE's status
    output logic [1:0]  full
);
  localparam int V = 16;
  localparam int W = erp_formats_pkg::WEIGHT_BITS;
  localparam int HalfRows = (MAX_ROWS + 1) / 2;
  localparam int BankWords = 2 * MAX_COLUMNS * HalfRows;  // both buffers
  localparam int AW = $clog2(BankWords);
  localparam int CW = $clog2(MAX_COLUMNS);
  localparam int RW = $clog2(HalfRows);
  localparam logic [W:0] One = {1'b1, {W{1'b0}}};

  // Words of one buffer: column lx, row y lives in bank (y parity) at (buffer, lx, y / 2).
  /* verilator lint_off UNUSEDSIGNAL */  // the columns and rows fit the address's fields
  function automatic logic [AW-1:0] address(input logic buffer, input logic [31:0] lx,
                                            input logic [31:0] y);
    address = AW'({buffer, lx[CW-1:0], y[RW:1]});
  endfunction
  /* verilator lint_on UNUSEDSIGNAL */

  // ---------------------------------------------------------------- filling
  logic fill;  // the buffer being filled
  logic read;  // the buffer being sampled
  logic [31:0] own_x, own_y, right_x, right_y;
  logic own_in, right_in;  // this stream's share of the buffer is in
  assign own_TREADY = !own_in && !full[fill];
  assign right_TREADY = !right_in && !full[fill];
  logic [V-1:0] own_bank[2][BankWords], right_bank[2][BankWords];
  always_ff @(posedge ap_clk) begin
    if (own_TVALID && own_TREADY) own_bank[own_y[0]][address(fill, own_x, own_y)] <= own_TDATA;
    if (right_TVALID && right_TREADY) begin
      right_bank[right_y[0]][address(fill, right_x, right_y)] <= right_TDATA;
    end
  end
  // One stream's position in its share; `done` once the last word of the share is taken.
  function automatic logic [64:0] next_word(input logic [31:0] x, input logic [31:0] y);
    if (y == ny - 1) next_word = {x == columns - 1, x + 32'd1, 32'd0};
    else next_word = {1'b0, x, y + 32'd1};
  endfunction

  // ---------------------------------------------------------------- sampling
  logic advance;
  logic [64:0] own_step, right_step;
  assign own_step = next_word(own_x, own_y);
  assign right_step = next_word(right_x, right_y);
  assign advance = !samples_TVALID || samples_TREADY;
  assign requests_TREADY = full[read] && advance;
  logic accepted, end_beat;
  assign accepted = requests_TVALID && requests_TREADY;
  assign end_beat = requests_TDATA[64];

  // The footprint: as the sampler, then the column within this PE's share.
  logic [31:0] ix, iy, lx;
  logic [W:0] wx, wy;
  always_comb begin
    ix = requests_TDATA[31:0] >> W;
    iy = requests_TDATA[63:32] >> W;
    wx = {1'b0, requests_TDATA[W-1:0]};
    wy = {1'b0, requests_TDATA[32+:W]};
    if (ix >= nx - 1) begin
      ix = nx - 2;
      wx = One;
    end
    if (iy >= ny - 1) begin
      iy = ny - 2;
      wy = One;
    end
    lx = (ix - 32'(ID)) / 32'(P);
  end
  logic [AW-1:0] raddr[2];  // per row parity: the footprint's row of that parity
  always_comb begin
    for (int b = 0; b < 2; b++) raddr[b] = address(read, lx, iy + 32'((iy[0] != b[0]) ? 1 : 0));
  end
  logic [V-1:0] own_q[2], right_q[2];
  always_ff @(posedge ap_clk) begin
    if (advance) begin
      for (int b = 0; b < 2; b++) begin
        own_q[b] <= own_bank[b][raddr[b]];
        right_q[b] <= right_bank[b][raddr[b]];
      end
    end
  end
  logic s1_valid, s1_odd;
  logic [W:0] s1_wx, s1_wy;
  bilinear filter (
      .ap_clk,
      .ap_rst_n,
      .advance,
      .in_valid(s1_valid),
      .v00(own_q[s1_odd]),
      .v10(right_q[s1_odd]),
      .v01(own_q[!s1_odd]),
      .v11(right_q[!s1_odd]),
      .wx(s1_wx),
      .wy(s1_wy),
      .out_valid(samples_TVALID),
      .sample(samples_TDATA)
  );

  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) begin
      fill <= 1'b0;
      read <= 1'b0;
      full <= 2'b00;
      own_x <= 0;
      own_y <= 0;
      right_x <= 0;
      right_y <= 0;
      own_in <= 1'b0;
      right_in <= 1'b0;
      s1_valid <= 1'b0;
    end else begin
      // A buffer fills only while it is not full: the one being sampled is never written.
      logic own_last, right_last;
      own_last = own_TVALID && own_TREADY && own_step[64];
      right_last = right_TVALID && right_TREADY && right_step[64];
      if (own_TVALID && own_TREADY) {own_x, own_y} <= own_step[63:0];
      if (right_TVALID && right_TREADY) {right_x, right_y} <= right_step[63:0];
      if ((own_in || own_last) && (right_in || right_last)) begin
        full[fill] <= 1'b1;
        fill <= !fill;
        own_in <= 1'b0;
        right_in <= 1'b0;
        own_x <= 0;
        own_y <= 0;
        right_x <= 0;
        right_y <= 0;
      end else begin
        if (own_last) own_in <= 1'b1;
        if (right_last) right_in <= 1'b1;
      end
      if (accepted && end_beat) begin
        full[read] <= 1'b0;
        read <= !read;
      end
      if (advance) s1_valid <= accepted && !end_beat;
    end
  end
  always_ff @(posedge ap_clk) begin
    if (advance) begin
      s1_odd <= iy[0];
      s1_wx <= wx;
      s1_wy <= wy;
    end
  end
endmodule
