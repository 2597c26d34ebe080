// The column banks of one PE, its gradient unit and its sampler. The PE holds only its own
// voxel columns of a slice (x = lx * P + id) and, lined up with them, the columns either side
// (x - 1 and x + 1, from its neighbours over the ring); every bank is split by row parity, so a
// bilinear footprint reads one word of each parity per clock.
//   own columns     3 slots: the slice being sampled, the gradient unit's slice and the one
//                   after it (its z neighbour), so loading overlaps both
//   right columns   3 slots (the sampler's x + 1 corner and the stencil's x + 1)
//   left columns    2 slots (the stencil's x - 1)
//   gradient planes 2 slots, this PE's, written by the gradient unit, which also streams each
//                   plane to the left neighbour
//   right gradients 2 slots, the right neighbour's planes lined up (the gradient's x + 1 corner)
// Each stream fills its slots in slice order and waits while the next slot still holds a slice
// a reader needs. The gradient unit runs over slice g as slice g + 1 arrives (the stencil's z
// neighbours; the frame's first and last slices are the volume's z borders), streaming behind
// its arrival, while the sampler works on slice g - 1: every memory has a sampler read port and
// a gradient-unit read port.
// Without Phong the left columns and gradients are not used and the gradient is zero.
// A slot holds a row window of its slice (a sectioned frame's strip reads only the rows its rays
// reach): the window stream gives each slice's first row and row count, in slice order, before
// its voxels. A slot stores rows first .. first + rows - 1 from word 0; a row's bank is the parity
// of its absolute row, so every slot puts a row in the same bank. A slice of no rows takes no
// beats. Unsectioned, every window is the whole slice. frame_start clears the slice counters.
// Voxel streams: voxel words row after row, as the slice leaves DRAM, lx fastest. Gradient
// streams: x, y, z, G bits each (two's complement), in the same order.
// requests_TDATA: x position (bits 31:0), y position (63:32), 2^-WEIGHT_BITS voxels, of a ray
// this PE owns; bit 64 marks the slice's end beat, which samples nothing.
// samples_TDATA: the sample (bits 15:0), then the gradient x, y, z, 32 bits each.
module slice_store #(
    parameter int P = 1,
    parameter int MAX_COLUMNS = 256,
    parameter int MAX_ROWS = 256,
    localparam int G = erp_formats_pkg::VOXEL_BITS + 2
) (
    input  logic          ap_clk,
    input  logic          ap_rst_n,
    input  logic [7:0]    id,  // the PE's place in the ring, strapped by pe_array
    input  logic [31:0]   nx,
    input  logic [31:0]   ny,
    input  logic [31:0]   columns,     // this PE's columns of a slice: ceil((nx - id) / P)
    input  logic [31:0]   slices,      // slices in the frame, the volume's whole depth
    input  logic          descending,  // z falls slice after slice (back to front)
    input  logic          phong,
    input  logic          frame_start,
    input  logic [31:0]   window_TDATA,  // a slice's rows: its first (15:0), how many (31:16)
    input  logic          window_TVALID,
    output logic          window_TREADY,
    input  logic [15:0]   own_TDATA,
    input  logic          own_TVALID,
    output logic          own_TREADY,
    input  logic [15:0]   left_TDATA,
    input  logic          left_TVALID,
    output logic          left_TREADY,
    input  logic [15:0]   right_TDATA,
    input  logic          right_TVALID,
    output logic          right_TREADY,
    input  logic [3*G-1:0] right_gradients_TDATA,
    input  logic          right_gradients_TVALID,
    output logic          right_gradients_TREADY,
    output logic [3*G-1:0] gradients_TDATA,
    output logic          gradients_TVALID,
    input  logic          gradients_TREADY,
    input  logic [64:0]   requests_TDATA,
    input  logic          requests_TVALID,
    output logic          requests_TREADY,
    output logic [111:0]  samples_TDATA,
    output logic          samples_TVALID,
    input  logic          samples_TREADY
);
  localparam int V = erp_formats_pkg::VOXEL_BITS;
  localparam int W = erp_formats_pkg::WEIGHT_BITS;
  localparam int HalfRows = (MAX_ROWS + 1) / 2;
  localparam int SW = MAX_COLUMNS * HalfRows;  // words of one parity of one slot
  localparam int AW = $clog2(SW);
  localparam int CW = $clog2(MAX_COLUMNS);
  localparam int RW = $clog2(HalfRows);

  // Column lx, row y of a slot: in the bank of y's parity at lx * HalfRows + y / 2, so a slot of
  // any row count is its words and no more (HalfRows is a constant: shifts and adds).
  /* verilator lint_off UNUSEDSIGNAL */  // the columns and rows fit the address's fields
  function automatic logic [AW-1:0] address(input logic [31:0] lx, input logic [31:0] y);
    address = AW'(lx[CW-1:0]) * AW'(HalfRows) + AW'(y[RW:1]);
  endfunction
  /* verilator lint_on UNUSEDSIGNAL */
  // The next word of a stream's share of a slice of `rows` rows: {last word of the slice, x, y},
  // y counted from the window's first row.
  function automatic logic [64:0] next_word(input logic [31:0] x, input logic [31:0] y,
                                            input logic [15:0] rows);
    if (x == columns - 1) next_word = {y == 32'(rows) - 1, 32'd0, y + 32'd1};
    else next_word = {1'b0, x + 32'd1, y};
  endfunction
  function automatic logic [1:0] next3(input logic [1:0] s);
    next3 = s == 2'd2 ? 2'd0 : s + 2'd1;
  endfunction

  // ---------------------------------------------------------------- row windows
  // Slices in use run from the stencil's z neighbour before the sampler's slice to the streams'
  // loading slice, at most five; the table holds eight, each until its slice is out of use.
  localparam int Windows = 8;
  logic [15:0] window_first[Windows], window_rows[Windows];
  logic [31:0] windows_loaded;
  /* verilator lint_off UNUSEDSIGNAL */  // a slice's place in the table is its count mod 8
  function automatic logic [15:0] first_of(input logic [31:0] k);
    first_of = window_first[k[2:0]];
  endfunction
  function automatic logic [15:0] rows_of(input logic [31:0] k);
    rows_of = window_rows[k[2:0]];
  endfunction
  // Whether row y of slice k's window is an odd row of the slice.
  function automatic logic odd_row(input logic [31:0] y, input logic [31:0] k);
    odd_row = y[0] ^ window_first[k[2:0]][0];
  endfunction
  /* verilator lint_on UNUSEDSIGNAL */

  // ---------------------------------------------------------------- counters
  logic [31:0] sampled, grad_done;  // slices the sampler and the gradient unit are done with
  logic [31:0] own_loaded, right_loaded, left_loaded, rgrad_loaded;
  logic [1:0] own_slot, right_slot, sample_slot3, here;
  logic left_slot, rgrad_slot, sample_slot2, plane;
  logic [31:0] own_x, own_y, right_x, right_y, left_x, left_y, rgrad_x, rgrad_y;
  logic [64:0] own_step, right_step, left_step, rgrad_step;
  assign own_step = next_word(own_x, own_y, rows_of(own_loaded));
  assign right_step = next_word(right_x, right_y, rows_of(right_loaded));
  assign left_step = next_word(left_x, left_y, rows_of(left_loaded));
  assign rgrad_step = next_word(rgrad_x, rgrad_y, rows_of(rgrad_loaded));
  assign window_TREADY = windows_loaded < sampled + 6;
  logic window_we;
  assign window_we = window_TVALID && window_TREADY;

  // A slot is free once every reader of the slice it holds is done with it, and a stream takes
  // a slice's words once its window is known; a slice of no rows it passes in a clock.
  logic own_free, right_free, left_free, rgrad_free;
  assign own_free = windows_loaded > own_loaded && (own_loaded < 3 ||
      (sampled + 2 >= own_loaded && (!phong || grad_done + 1 >= own_loaded)));
  assign right_free = windows_loaded > right_loaded &&
      (right_loaded < 3 || sampled + 2 >= right_loaded);
  assign left_free = phong && windows_loaded > left_loaded &&
      (left_loaded < 2 || grad_done + 1 >= left_loaded);
  assign rgrad_free = phong && windows_loaded > rgrad_loaded &&
      (rgrad_loaded < 2 || sampled + 1 >= rgrad_loaded);
  logic own_skip, right_skip, left_skip, rgrad_skip;
  assign own_skip = own_free && rows_of(own_loaded) == 0;
  assign right_skip = right_free && rows_of(right_loaded) == 0;
  assign left_skip = left_free && rows_of(left_loaded) == 0;
  assign rgrad_skip = rgrad_free && rows_of(rgrad_loaded) == 0;
  assign own_TREADY = own_free && !own_skip;
  assign right_TREADY = right_free && !right_skip;
  assign left_TREADY = left_free && !left_skip;
  assign right_gradients_TREADY = rgrad_free && !rgrad_skip;
  // Each word's bank: the parity of its absolute row.
  logic own_odd, right_odd, left_odd, rgrad_odd;
  assign own_odd = odd_row(own_y, own_loaded);
  assign right_odd = odd_row(right_y, right_loaded);
  assign left_odd = odd_row(left_y, left_loaded);
  assign rgrad_odd = odd_row(rgrad_y, rgrad_loaded);
  logic own_we, right_we, left_we, rgrad_we;
  assign own_we = own_TVALID && own_TREADY;
  assign right_we = right_TVALID && right_TREADY;
  assign left_we = left_TVALID && left_TREADY;
  assign rgrad_we = right_gradients_TVALID && right_gradients_TREADY;

  // ---------------------------------------------------------------- gradient unit
  logic g_reading, g_busy;
  logic [31:0] g_lx, g_y, w_lx, w_y;
  logic [64:0] g_step, w_step;
  assign g_step = next_word(g_lx, g_y, rows_of(grad_done));
  assign w_step = next_word(w_lx, w_y, rows_of(grad_done));
  // The stencil's row, absolute, and each z neighbour's slot's first row (slot next holds slice
  // grad_done + 1, slot prev grad_done - 1).
  logic [31:0] g_row, n_row;
  assign g_row = g_y + 32'(first_of(grad_done));
  logic g_odd, w_odd;
  assign g_odd = g_row[0];
  assign w_odd = odd_row(w_y, grad_done);
  logic [1:0] prev, next;
  assign prev = here == 2'd0 ? 2'd2 : here - 2'd1;
  assign next = next3(here);
  logic has_prev, has_next;
  assign has_prev = grad_done != 0;
  assign has_next = grad_done + 1 < slices;
  // The stencil of slice grad_done streams behind the arrival of the slice after it: it starts
  // once that slice has begun to arrive, and reads each voxel of it only once it is written.
  logic g_start, g_empty;
  assign g_start = phong && !g_busy && grad_done < slices && own_loaded > grad_done &&
      left_loaded > grad_done && right_loaded > grad_done && sampled + 1 >= grad_done;
  assign g_empty = rows_of(grad_done) == 0;  // a slice of no rows has no gradients
  logic stencil_in;  // the z neighbour after the stencil's voxel is in its bank
  logic [31:0] own_row;
  assign own_row = own_y + 32'(first_of(own_loaded));
  assign stencil_in = !has_next || own_loaded > grad_done + 1 ||
      (own_loaded == grad_done + 1 && windows_loaded > own_loaded &&
       (own_row > g_row || (own_row == g_row && own_x > g_lx)));
  logic gu_ready, n_valid, g_advance;
  assign g_advance = !n_valid || gu_ready;
  logic g_issue;
  assign g_issue = g_reading && g_advance && stencil_in;
  // The stencil's z neighbours: slice grad_done - 1 and + 1 in processing order.
  logic [1:0] before_slot, after_slot;
  logic before_border, after_border;
  assign before_slot = descending ? next : prev;
  assign after_slot = descending ? prev : next;
  assign before_border = descending ? !has_next : !has_prev;
  assign after_border = descending ? !has_prev : !has_next;

  // ---------------------------------------------------------------- sampler
  logic advance;
  assign advance = !samples_TVALID || samples_TREADY;
  logic sample_ready;
  assign sample_ready = own_loaded > sampled && right_loaded > sampled &&
      (!phong || (grad_done > sampled && rgrad_loaded > sampled));
  assign requests_TREADY = advance && sample_ready;
  logic accepted, end_beat;
  assign accepted = requests_TVALID && requests_TREADY;
  assign end_beat = requests_TDATA[64];
  logic [31:0] ix, iy, lx;
  logic [W:0] wx, wy;
  axis_tap tap_x (
      .position(requests_TDATA[31:0]),
      .voxels(nx),
      .index(ix),
      .weight(wx)
  );
  axis_tap tap_y (
      .position(requests_TDATA[63:32]),
      .voxels(ny),
      .index(iy),
      .weight(wy)
  );
  // The column within this PE's share: x = lx * P + id, so x - id is a multiple of P.
  localparam int XW = $clog2(MAX_COLUMNS * P);
  logic [XW-1:0] share_column;
  /* verilator lint_off PINCONNECTEMPTY */
  constant_divider #(
      .WIDTH(XW),
      .DIVISOR(P)
  ) share (
      .value(XW'(ix - 32'(id))),
      .quotient(share_column),
      .remainder()
  );
  /* verilator lint_on PINCONNECTEMPTY */
  assign lx = 32'(share_column);
  logic [AW-1:0] sample_address[2];  // per parity: the footprint's row of that parity
  always_comb begin
    for (int b = 0; b < 2; b++) begin
      sample_address[b] =
          address(lx, iy + 32'((iy[0] != b[0]) ? 1 : 0) - 32'(first_of(sampled)));
    end
  end

  // ---------------------------------------------------------------- memories
  // The voxel banks are VOXEL_BITS wide: a voxel stream word carries its voxel in the low bits.
  logic [V-1:0] own_a[3][2], own_b[3][2], right_a[3][2], right_b[3][2];
  logic [V-1:0] left_b[2][2];
  if (V < 16) begin : g_voxel_padding
    /* verilator lint_off UNUSEDSIGNAL */  // the stream word's bits above a voxel are zero
    logic unused_padding;
    assign unused_padding = ^{own_TDATA[15:V], left_TDATA[15:V], right_TDATA[15:V]};
    /* verilator lint_on UNUSEDSIGNAL */
  end
  logic [3*G-1:0] grad_a[2][2], rgrad_a[2][2];
  logic [3*G-1:0] gradient_word;
  logic gradient_out;
  assign gradient_out = gradients_TVALID && gradients_TREADY;
  /* verilator lint_off PINCONNECTEMPTY */
  for (genvar s = 0; s < 3; s++) begin : g_slot3
    // The slice this slot holds for the stencil, and so the stencil row's place in it.
    logic [31:0] stencil_y;
    assign stencil_y = 32'(s) == 32'(here) ? g_y :
        g_row - 32'(first_of(32'(s) == 32'(next) ? grad_done + 1 : grad_done - 1));
    for (genvar b = 0; b < 2; b++) begin : g_parity
      logic stencil_read;
      assign stencil_read = g_issue && g_odd == b[0] && (32'(s) == 32'(here) ||
          (32'(s) == 32'(before_slot) && !before_border) ||
          (32'(s) == 32'(after_slot) && !after_border));
      bank_memory #(.WIDTH(V), .WORDS(SW)) own (
          .ap_clk,
          .we(own_we && 32'(own_slot) == s && own_odd == b[0]),
          .waddr(address(own_x, own_y)),
          .wdata(own_TDATA[V-1:0]),
          .re_a(advance && 32'(sample_slot3) == s),
          .raddr_a(sample_address[b]),
          .rdata_a(own_a[s][b]),
          // the stencil row y from every slot it needs, and row y + 1 from its own slice
          .re_b(stencil_read || (g_issue && 32'(s) == 32'(here) && g_odd != b[0])),
          .raddr_b(g_odd == b[0] ? address(g_lx, stencil_y) : address(g_lx, g_y + 1)),
          .rdata_b(own_b[s][b])
      );
      bank_memory #(.WIDTH(V), .WORDS(SW)) right (
          .ap_clk,
          .we(right_we && 32'(right_slot) == s && right_odd == b[0]),
          .waddr(address(right_x, right_y)),
          .wdata(right_TDATA[V-1:0]),
          .re_a(advance && 32'(sample_slot3) == s),
          .raddr_a(sample_address[b]),
          .rdata_a(right_a[s][b]),
          .re_b(g_issue && 32'(s) == 32'(here) && g_odd == b[0]),
          .raddr_b(address(g_lx, g_y)),
          .rdata_b(right_b[s][b])
      );
    end
  end
  for (genvar s = 0; s < 2; s++) begin : g_slot2
    for (genvar b = 0; b < 2; b++) begin : g_parity
      bank_memory #(.WIDTH(V), .WORDS(SW)) left (
          .ap_clk,
          .we(left_we && left_slot == s[0] && left_odd == b[0]),
          .waddr(address(left_x, left_y)),
          .wdata(left_TDATA[V-1:0]),
          .re_a(1'b0),
          .raddr_a('0),
          .rdata_a(),
          .re_b(g_issue && plane == s[0] && g_odd == b[0]),
          .raddr_b(address(g_lx, g_y)),
          .rdata_b(left_b[s][b])
      );
      bank_memory #(.WIDTH(3 * G), .WORDS(SW)) gradients (
          .ap_clk,
          .we(gradient_out && plane == s[0] && w_odd == b[0]),
          .waddr(address(w_lx, w_y)),
          .wdata(gradient_word),
          .re_a(advance && sample_slot2 == s[0]),
          .raddr_a(sample_address[b]),
          .rdata_a(grad_a[s][b]),
          .re_b(1'b0),
          .raddr_b('0),
          .rdata_b()
      );
      bank_memory #(.WIDTH(3 * G), .WORDS(SW)) right_gradients (
          .ap_clk,
          .we(rgrad_we && rgrad_slot == s[0] && rgrad_odd == b[0]),
          .waddr(address(rgrad_x, rgrad_y)),
          .wdata(right_gradients_TDATA),
          .re_a(advance && sample_slot2 == s[0]),
          .raddr_a(sample_address[b]),
          .rdata_a(rgrad_a[s][b]),
          .re_b(1'b0),
          .raddr_b('0),
          .rdata_b()
      );
    end
  end
  /* verilator lint_on PINCONNECTEMPTY */

  // ---------------------------------------------------------------- the stencil
  logic [31:0] n_lx;
  logic [1:0] n_here, n_before, n_after;
  logic n_before_border, n_after_border, n_odd, n_plane;
  // Row y - 1 of the stencil's slice: each row's voxels, kept for the row after it.
  logic [V-1:0] row_above[MAX_COLUMNS];
  logic [V-1:0] above;
  logic [V-1:0] here_y, here_y1, z_before, z_after, x_before, x_after, y_before, y_after;
  logic [31:0] n_x;
  logic x_border, y_border, z_border;
  always_comb begin
    here_y = own_b[n_here][n_odd][V-1:0];
    here_y1 = own_b[n_here][!n_odd][V-1:0];
    z_before = n_before_border ? here_y : own_b[n_before][n_odd][V-1:0];
    z_after = n_after_border ? here_y : own_b[n_after][n_odd][V-1:0];
    n_x = n_lx * 32'(P) + 32'(id);
    x_border = n_x == 0 || n_x == nx - 1;
    x_before = n_x == 0 ? here_y : left_b[n_plane][n_odd][V-1:0];
    x_after = n_x == nx - 1 ? here_y : right_b[n_here][n_odd][V-1:0];
    y_border = n_row == 0 || n_row == ny - 1;
    y_before = n_row == 0 ? here_y : above;
    y_after = n_row == ny - 1 ? here_y : here_y1;
    z_border = n_before_border || n_after_border;
  end
  /* verilator lint_off UNUSEDSIGNAL */  // each exact component fits G bits
  logic [95:0] unit_gradient;
  /* verilator lint_on UNUSEDSIGNAL */
  gradient_unit stencil (
      .ap_clk,
      .ap_rst_n,
      .neighbours_TDATA({z_border, y_border, x_border, z_after, y_after, x_after, z_before,
                         y_before, x_before}),
      .neighbours_TVALID(n_valid),
      .neighbours_TREADY(gu_ready),
      .gradients_TDATA(unit_gradient),
      .gradients_TVALID(gradients_TVALID),
      .gradients_TREADY(gradients_TREADY)
  );
  assign gradient_word = {unit_gradient[64+:G], unit_gradient[32+:G], unit_gradient[0+:G]};
  assign gradients_TDATA = gradient_word;

  // ---------------------------------------------------------------- the sampler's filters
  logic s1_valid, s1_odd, s1_slot2;
  logic [1:0] s1_slot3;
  logic [W:0] s1_wx, s1_wy;
  logic [15:0] sample;
  logic [95:0] gradient;
  bilinear voxels (
      .ap_clk,
      .ap_rst_n,
      .advance,
      .in_valid(s1_valid),
      .v00(16'(own_a[s1_slot3][s1_odd])),
      .v10(16'(right_a[s1_slot3][s1_odd])),
      .v01(16'(own_a[s1_slot3][!s1_odd])),
      .v11(16'(right_a[s1_slot3][!s1_odd])),
      .wx(s1_wx),
      .wy(s1_wy),
      .out_valid(samples_TVALID),
      .sample
  );
  gradient_filter gradients (
      .ap_clk,
      .advance,
      .g00(grad_a[s1_slot2][s1_odd]),
      .g10(rgrad_a[s1_slot2][s1_odd]),
      .g01(grad_a[s1_slot2][!s1_odd]),
      .g11(rgrad_a[s1_slot2][!s1_odd]),
      .wx(s1_wx),
      .wy(s1_wy),
      .gradient
  );
  // Without Phong the gradient banks hold nothing meaningful: the gradient is zero.
  assign samples_TDATA = {phong ? gradient : 96'b0, sample};

  always_ff @(posedge ap_clk) begin
    if (window_we) begin
      window_first[windows_loaded[2:0]] <= window_TDATA[15:0];
      window_rows[windows_loaded[2:0]] <= window_TDATA[31:16];
    end
  end
  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n || frame_start) begin
      windows_loaded <= 0;
      sampled <= 0;
      grad_done <= 0;
      own_loaded <= 0;
      right_loaded <= 0;
      left_loaded <= 0;
      rgrad_loaded <= 0;
      own_slot <= 0;
      right_slot <= 0;
      left_slot <= 0;
      rgrad_slot <= 0;
      sample_slot3 <= 0;
      sample_slot2 <= 0;
      here <= 0;
      plane <= 0;
      own_x <= 0;
      own_y <= 0;
      right_x <= 0;
      right_y <= 0;
      left_x <= 0;
      left_y <= 0;
      rgrad_x <= 0;
      rgrad_y <= 0;
      g_reading <= 1'b0;
      g_busy <= 1'b0;
      n_valid <= 1'b0;
      s1_valid <= 1'b0;
    end else begin
      if (window_we) windows_loaded <= windows_loaded + 1;
      // Loading: each stream's position in its share of the slice, and its slot.
      if (own_skip) begin
        own_loaded <= own_loaded + 1;
        own_slot <= next3(own_slot);
      end
      if (right_skip) begin
        right_loaded <= right_loaded + 1;
        right_slot <= next3(right_slot);
      end
      if (left_skip) begin
        left_loaded <= left_loaded + 1;
        left_slot <= !left_slot;
      end
      if (rgrad_skip) begin
        rgrad_loaded <= rgrad_loaded + 1;
        rgrad_slot <= !rgrad_slot;
      end
      if (own_we) begin
        if (own_step[64]) begin
          {own_x, own_y} <= 64'd0;
          own_loaded <= own_loaded + 1;
          own_slot <= next3(own_slot);
        end else {own_x, own_y} <= own_step[63:0];
      end
      if (right_we) begin
        if (right_step[64]) begin
          {right_x, right_y} <= 64'd0;
          right_loaded <= right_loaded + 1;
          right_slot <= next3(right_slot);
        end else {right_x, right_y} <= right_step[63:0];
      end
      if (left_we) begin
        if (left_step[64]) begin
          {left_x, left_y} <= 64'd0;
          left_loaded <= left_loaded + 1;
          left_slot <= !left_slot;
        end else {left_x, left_y} <= left_step[63:0];
      end
      if (rgrad_we) begin
        if (rgrad_step[64]) begin
          {rgrad_x, rgrad_y} <= 64'd0;
          rgrad_loaded <= rgrad_loaded + 1;
          rgrad_slot <= !rgrad_slot;
        end else {rgrad_x, rgrad_y} <= rgrad_step[63:0];
      end
      // The gradient unit: a pass of reads over its slice, and its writes as they leave.
      if (g_start && g_empty) begin
        grad_done <= grad_done + 1;
        here <= next3(here);
        plane <= !plane;
      end else if (g_start) begin
        g_busy <= 1'b1;
        g_reading <= 1'b1;
        {g_lx, g_y} <= 64'd0;
        {w_lx, w_y} <= 64'd0;
      end
      if (g_issue) begin
        if (g_step[64]) g_reading <= 1'b0;
        else {g_lx, g_y} <= g_step[63:0];
      end
      if (g_advance) n_valid <= g_issue;
      if (gradient_out) begin
        if (w_step[64]) begin
          g_busy <= 1'b0;
          grad_done <= grad_done + 1;
          here <= next3(here);
          plane <= !plane;
        end else {w_lx, w_y} <= w_step[63:0];
      end
      // The sampler: an end beat moves it to the next slice's slots.
      if (accepted && end_beat) begin
        sampled <= sampled + 1;
        sample_slot3 <= next3(sample_slot3);
        sample_slot2 <= !sample_slot2;
      end
      if (advance) s1_valid <= accepted && !end_beat;
    end
  end
  always_ff @(posedge ap_clk) begin
    if (g_advance) begin
      n_lx <= g_lx;
      n_row <= g_row;
      n_here <= here;
      n_before <= before_slot;
      n_after <= after_slot;
      n_before_border <= before_border;
      n_after_border <= after_border;
      n_odd <= g_odd;
      n_plane <= plane;
    end
    if (g_issue) above <= row_above[g_lx[CW-1:0]];
    if (n_valid && gu_ready) row_above[n_lx[CW-1:0]] <= here_y;
    if (advance) begin
      s1_odd <= iy[0];  // absolute, as the banks are
      s1_wx <= wx;
      s1_wy <= wy;
      s1_slot3 <= sample_slot3;
      s1_slot2 <= sample_slot2;
    end
  end
endmodule
