// A PE's ray stepper and issue logic: per region, two ray steppers (x and y) step every window
// ray's position slice by slice from the region's registers. As a slice's positions arrive the
// in-volume run of each axis is found (the first in-volume position and the run after it) and
// the window columns of the x run this PE owns (the footprint's base column, clamped to nx - 2,
// mod P) are listed; then those rays leave scanline by scanline, one a clock, with their
// compositing-buffer address, the slice closed by an end beat. Three buffers of each, used in
// turn: the slice before (kept for the migration), the one issuing, and the next, which the
// steppers fill while this one issues, so the next transition's scan starts with the slice.
// A slice issues only below `slices_allowed`, and on every PE together: `ready` says this PE
// could start its next slice, and it starts once `go` (every PE ready) says so.
// Between two slices of a region the window columns whose owner changes move: the issuer lists
// the columns leaving this PE (with the PE that owns them next, and which way round the ring is
// shorter) for the PE's sender, counts the rays arriving, and issues the next slice once every
// column is out and in. A column whose next owner is not a neighbour takes several hops, and
// is counted in `far_migrations`.
// Between regions the resample lane merges (back to front) or splits (front to back) the old
// window into the new one: the issuer lists the old window's columns this PE holds that a
// neighbour's new columns tap, counts the columns it must receive itself, and starts the lane
// once they are in; the region's first slice issues once the lane is done. A merge's new column
// j reads the old columns around its centre 2 (x_first' + j) - shift - x_first, so an old
// column feeds at most two; a split's new column its parents (x_first' + j + shift') / 2 and
// the one after when that is odd, so an old column t feeds the three around 2 (x_first + t) -
// shift' - x_first' (shift' the new region's). At the frame's start the lane clears the first
// window. A ray's buffer address (ray_bank.sv): the region's parity (the lane reads one half
// and writes the other), the row's parity, the column mod 3, then
// (row >> 1) * ceil(columns / 3) + column / 3.
// Region registers, written before ap_start, one field per write: 0 slices, 1 window columns,
// 2 window rows, 3..6 the x stepper's first position, first spacing, position step and spacing
// step, 7..10 the y stepper's, 11 and 12 the window's first column and row, 13 and 14 the shift
// of its rays against the region after it. Regions run in the order written, 0 first.
module ray_issuer #(
    parameter int P = 1,
    parameter int SA = 12,  // a window's address bits in one of the bank's memories
    parameter int MAX_WINDOW = 256,  // window rays along one axis
    parameter int MAX_REGIONS = 16,
    parameter int MAX_COLUMNS = 256,  // a PE's columns of a slice (nx <= P * MAX_COLUMNS)
    localparam int RA = SA + 4,  // a buffer address
    localparam int RG = $clog2(MAX_REGIONS),
    localparam int KW = $clog2(MAX_WINDOW)
) (
    input  logic          ap_clk,
    input  logic          ap_rst_n,
    input  logic [7:0]    id,  // the PE's place in the ring, strapped by pe_array
    input  logic          ap_start,
    output logic          ap_done,
    output logic          ap_idle,
    output logic          ap_ready,
    input  logic [31:0]   nx,
    input  logic [31:0]   ny,
    input  logic [31:0]   regions,
    input  logic          region_we,
    input  logic [RG-1:0] region_address,
    input  logic [3:0]    region_field,
    input  logic [63:0]   region_data,
    input  logic [31:0]   slices_allowed,
    input  logic          merging,  // back to front: the lane merges between regions, else splits
    input  logic          settled,  // every ray issued is written back
    output logic [31:0]   issued,  // slices issued this frame
    // migration: the columns leaving ({rightwards, next owner, column}), the current window
    output logic [KW+8:0] leave_TDATA,
    output logic          leave_TVALID,
    input  logic          leave_TREADY,
    output logic [SA-1:0] send_thirds,  // the window the leaving columns are read from
    output logic [31:0]   send_rows,
    output logic          send_half,
    input  logic          sender_idle,  // the transition's leaving columns are all out
    output logic          scan_done,    // ... and all listed
    // the slice the leaving columns leave: its rows, and the row ends issued before it
    output logic [31:0]   old_y_first,
    output logic [31:0]   old_y_last,
    output logic [31:0]   old_row_base,
    output logic          old_has_rays,
    input  logic [31:0]   received,  // rays that arrived this frame
    output logic [31:0]   far_migrations,
    output logic          issuing,  // a slice's rays are leaving
    output logic          ready,
    input  logic          go,
    // the resample lane: started per region, the old and new windows, the new owners
    output logic          lane_start,
    output logic          lane_clear,  // the frame's first window: nothing to merge
    input  logic          lane_done,
    output logic signed [31:0] lane_src_x_first,
    output logic signed [31:0] lane_src_x_count,
    output logic signed [31:0] lane_src_y_first,
    output logic signed [31:0] lane_src_y_count,
    output logic [31:0]   lane_src_thirds,
    output logic signed [31:0] lane_dst_x_first,
    output logic signed [31:0] lane_dst_x_count,
    output logic signed [31:0] lane_dst_y_first,
    output logic signed [31:0] lane_dst_y_count,
    output logic [31:0]   lane_dst_thirds,
    output logic signed [31:0] lane_shift_x,
    output logic signed [31:0] lane_shift_y,
    output logic          lane_src_half,
    output logic          lane_dst_half,
    input  logic [KW-1:0] lane_column,
    output logic [7:0]    lane_owner,
    output logic [65+RA:0] rays_TDATA,
    output logic          rays_TVALID,
    input  logic          rays_TREADY
);
  localparam int W = erp_formats_pkg::WEIGHT_BITS;

  // ---------------------------------------------------------------- region registers
  logic [63:0] field[MAX_REGIONS][15];
  always_ff @(posedge ap_clk) begin
    if (region_we) field[region_address][region_field] <= region_data;
  end

  // ---------------------------------------------------------------- steppers
  logic [31:0] region;  // the stepping region, in the order written
  logic running, stepping;  // the frame; a region's steppers
  logic x_done, y_done, x_started, y_started;
  logic [31:0] region_slices, x_count, y_count;
  logic start_steppers;
  /* verilator lint_off UNUSEDSIGNAL */  // the position stream's pad bits
  logic [39:0] x_position, y_position;
  /* verilator lint_on UNUSEDSIGNAL */
  logic x_valid, y_valid, x_ready, y_ready;
  /* verilator lint_off PINCONNECTEMPTY */
  ray_stepper x_stepper (
      .ap_clk,
      .ap_rst_n,
      .ap_start(start_steppers),
      .ap_done(x_done),
      .ap_idle(),
      .ap_ready(),
      .first_position(field[region[RG-1:0]][3]),
      .first_spacing(field[region[RG-1:0]][4]),
      .position_step(field[region[RG-1:0]][5]),
      .spacing_step(field[region[RG-1:0]][6]),
      .rays(x_count),
      .voxels(nx),
      .slices(region_slices),
      .positions_TDATA(x_position),
      .positions_TVALID(x_valid),
      .positions_TREADY(x_ready)
  );
  ray_stepper y_stepper (
      .ap_clk,
      .ap_rst_n,
      .ap_start(start_steppers),
      .ap_done(y_done),
      .ap_idle(),
      .ap_ready(),
      .first_position(field[region[RG-1:0]][7]),
      .first_spacing(field[region[RG-1:0]][8]),
      .position_step(field[region[RG-1:0]][9]),
      .spacing_step(field[region[RG-1:0]][10]),
      .rays(y_count),
      .voxels(ny),
      .slices(region_slices),
      .positions_TDATA(y_position),
      .positions_TVALID(y_valid),
      .positions_TREADY(y_ready)
  );
  /* verilator lint_on PINCONNECTEMPTY */
  assign region_slices = field[region[RG-1:0]][0][31:0];
  assign x_count = field[region[RG-1:0]][1][31:0];
  assign y_count = field[region[RG-1:0]][2][31:0];

  // ---------------------------------------------------------------- collecting a slice
  // Per buffer: the y positions, the x run's columns this PE owns (column, position), and each
  // axis's in-volume run.
  logic [31:0] y_positions[3][MAX_WINDOW];
  logic [KW+33:0] own[3][MAX_WINDOW];  // column mod 3, column / 3, position
  logic [31:0] own_count[3], owning;  // listed, and being listed
  // Every window column's owner (outside the volume the interleave simply continues), the
  // window's rows, and whether the slice starts its region: what migration needs.
  logic [7:0] owners[3][MAX_WINDOW];
  logic [31:0] count_y[3], region_collected;
  logic [31:0] thirds[3];  // ceil(window columns / 3)
  logic [KW-1:0] x_third;  // x_at / 3 and x_at mod 3
  logic [1:0] x_mod;
  logic first_of_region[3];
  logic [RG-1:0] region_of[3];  // the region each buffer's slice is in
  logic [2:0] full;                      // a buffer holds both axes of a slice
  logic [31:0] y_first[3], y_last[3], count_x[3];
  logic x_filled, y_filled;              // this axis of the buffer being filled is in
  logic [1:0] fill;                      // the buffer being filled
  function automatic logic [1:0] next_of(input logic [1:0] b);
    next_of = b == 2'd2 ? 2'd0 : b + 2'd1;
  endfunction
  function automatic logic [1:0] previous_of(input logic [1:0] b);
    previous_of = b == 2'd0 ? 2'd2 : b - 2'd1;
  endfunction
  logic [31:0] x_at, y_at;               // the next position's index
  logic x_found, x_open, y_found, y_open;
  assign x_ready = !full[fill] && !x_filled;
  assign y_ready = !full[fill] && !y_filled;
  logic x_take, y_take;
  assign x_take = x_valid && x_ready;
  assign y_take = y_valid && y_ready;
  // The owner of every window column: its base column (inside the volume clamped to nx - 2)
  // mod P; outside, the interleave simply continues.
  // A window spans at most MAX_WINDOW voxels (a ray a voxel or more), and it meets the volume,
  // so a base column lies within MAX_WINDOW of the volume's columns: BW bits, signed. Offset by
  // a multiple of P to be positive, its remainder by P is the owner.
  localparam int BW = $clog2(P * MAX_COLUMNS + 2 * MAX_WINDOW + 2) + 1;
  localparam int Offset = P * ((1 << (BW - 1)) / P + 1);  // >= 2^(BW - 1), a multiple of P
  localparam int OW = $clog2(Offset + (1 << (BW - 1)));
  logic signed [31:0] base;
  logic [OW-1:0] offset_base;
  logic [7:0] any_owner;
  logic [(P > 1 ? $clog2(P) : 1)-1:0] base_remainder;
  logic x_owned;
  always_comb begin
    base = $signed(x_position[31:0]) >>> W;
    if (x_position[32] && base > $signed(nx - 2)) base = $signed(nx - 2);
    offset_base = OW'(base + 32'(Offset));
    any_owner = 8'(base_remainder);
    x_owned = x_position[32] && (!x_found || x_open) && any_owner == id;
  end
  /* verilator lint_off PINCONNECTEMPTY */
  constant_divider #(
      .WIDTH(OW),
      .DIVISOR(P)
  ) owner_of (
      .value(offset_base),
      .quotient(),
      .remainder(base_remainder)
  );
  /* verilator lint_on PINCONNECTEMPTY */
`ifndef SYNTHESIS
  always_ff @(posedge ap_clk) begin
    if (ap_rst_n && x_valid) begin
      assert (base >= -(32'sd1 <<< (BW - 1)) && base < (32'sd1 <<< (BW - 1)))
      else $error("ray issuer %0d: base column %0d beyond %0d bits", id, base, BW);
    end
  end
`endif
  always_ff @(posedge ap_clk) begin
    if (x_take && x_owned) own[fill][owning[KW-1:0]] <= {x_mod, x_third, x_position[31:0]};
    if (x_take) owners[fill][x_at[KW-1:0]] <= any_owner;
    if (y_take) y_positions[fill][y_at[KW-1:0]] <= y_position[31:0];
  end

  // ---------------------------------------------------------------- issuing
  logic [1:0] issue;  // the buffer being issued
  logic [31:0] frame_slices, total_slices;
  always_comb begin
    total_slices = 0;
    for (int r = 0; r < MAX_REGIONS; r++) begin
      if (32'(r) < regions) total_slices = total_slices + field[r][0][31:0];
    end
  end
  logic active;      // issuing the rays of buffer `issue`
  logic held;        // the slice before (buffer previous_of(issue)) is kept for the migration
  // The owner scan of a transition runs as soon as both slices are collected, mostly while the
  // first still issues: old and new are the two slices' buffers.
  logic scanning, scanned, scan_valid, boundary;
  logic [1:0] scan_old, scan_new;
  logic [31:0] scan, scan_end, expected;
  logic [7:0] was_owner, next_owner;
  logic [KW-1:0] scan_column;
  // At a boundary each old column t is looked at once for each new column that may tap it
  // (`look`): a merge's j = (t + offset + look) >> 1, offset = x_first + shift - 2 x_first'
  // (the second look is the same column when t + offset is even); a split's
  // j = 2 t + offset' + look - 1, offset' = 2 x_first - shift' - x_first'.
  logic signed [31:0] tap_offset, split_offset, tapped_by, old_column;
  logic [31:0] scan_column_at;  // the old column being looked at
  logic [1:0] look, looks;
  logic tap_second, tapped_valid;
  always_comb begin
    old_column = $signed(scan_column_at);
    tap_offset = $signed(field[region_of[scan_old]][11][31:0]) +
                 $signed(field[region_of[scan_old]][13][31:0]) -
                 2 * $signed(field[region_of[scan_new]][11][31:0]);
    split_offset = 2 * $signed(field[region_of[scan_old]][11][31:0]) -
                   $signed(field[region_of[scan_new]][13][31:0]) -
                   $signed(field[region_of[scan_new]][11][31:0]);
    tapped_by = merging ? (old_column + tap_offset + $signed({30'b0, look})) >>> 1 :
                          2 * old_column + split_offset + $signed({30'b0, look}) - 1;
  end
  logic parity;  // of t + offset
  assign parity = old_column[0] ^ tap_offset[0];
  always_ff @(posedge ap_clk) begin
    was_owner <= owners[scan_old][old_column[KW-1:0]];
    next_owner <= owners[scan_new][boundary ? tapped_by[KW-1:0] : old_column[KW-1:0]];
    scan_column <= old_column[KW-1:0];
    tap_second <= look != 0;
    tapped_valid <= !boundary || (tapped_by >= 0 && tapped_by < $signed(count_x[scan_new]) &&
                                  !(merging && look == 1 && !parity));
  end
  // Whether an earlier look at this old column sent it (and where: a split's third look need
  // only check the first two places) or needs it here.
  logic sent_once, sent_twice, needed, send_column, need_column;
  logic [7:0] sent_to[2];
  assign send_column = tapped_valid && was_owner == id && next_owner != id &&
      !(tap_second && ((sent_once && sent_to[0] == next_owner) ||
                       (sent_twice && sent_to[1] == next_owner)));
  assign need_column = tapped_valid && was_owner != id && next_owner == id &&
      !(tap_second && needed);
  always_ff @(posedge ap_clk) begin
    if (scan_valid) begin
      if (!tap_second) begin
        sent_once <= send_column;
        sent_twice <= 1'b0;
        sent_to[0] <= next_owner;
        needed <= need_column;
      end else begin
        if (send_column && !sent_once) begin
          sent_once <= 1'b1;
          sent_to[0] <= next_owner;
        end else if (send_column) begin
          sent_twice <= 1'b1;
          sent_to[1] <= next_owner;
        end
        needed <= needed || need_column;
      end
    end
  end
  // The slice to scan into: the one collected behind the active slice, or the next one once the
  // active slice is done.
  logic scan_start;
  assign scan_start = P > 1 && !scanning && !scanned &&
      (active ? full[next_of(issue)] : held && full[issue]);
  // The columns leaving, queued for the PE's sender.
  logic [KW+8:0] leaving_head;
  // Rightwards when the next owner is at most half the ring away that way.
  logic [7:0] hops_right;
  assign hops_right = next_owner >= id ? next_owner - id : next_owner + 8'(P) - id;
  logic [2:0] leaving;
  logic leave_push;
  assign leave_push = scan_valid && send_column;
  fifo #(
      .WIDTH(KW + 9),
      .DEPTH(4)
  ) departures (
      .ap_clk,
      .ap_rst_n,
      .push(leave_push),
      .data({32'(hops_right) <= 32'(P / 2), next_owner, scan_column}),
      .pop(leave_TVALID && leave_TREADY),
      .head(leaving_head),
      .count(leaving)
  );
  assign leave_TDATA = leaving_head;
  assign leave_TVALID = leaving != 0;
  logic [31:0] at, ky, row_address;  // the own-list entry and row being read
  logic [31:0] y_here;  // stage 1: the ray's y position
  logic s1_valid;    // stage 1: an own-list entry read, the row's address
  logic s1_row_end;  // ... the last ray of its row
  logic [KW+33:0] s1_entry;
  logic s1_odd;  // the row's parity
  logic [31:0] s1_row;
  logic [65+RA:0] queue_head;
  logic [3:0] queued;
  logic push, last_pushed;
  logic [65+RA:0] push_data;
  fifo #(
      .WIDTH(66 + RA),
      .DEPTH(8)
  ) out (
      .ap_clk,
      .ap_rst_n,
      .push,
      .data(push_data),
      .pop(rays_TVALID && rays_TREADY),
      .head(queue_head),
      .count(queued)
  );
  assign rays_TDATA = queue_head;
  assign rays_TVALID = queued != 0;
  logic room;
  assign room = 4'(queued) + 4'(s1_valid) < 4'd6;
  logic window_empty;
  assign window_empty = own_count[issue] == 0 || y_last[issue] < y_first[issue];
  logic read_x;  // stage 0: read the positions of ray (kx, ky)
  assign read_x = active && room && !last_pushed;
  logic [64:0] end_beat;
  assign end_beat = {1'b1, 64'd0};
  always_comb begin
    push = 1'b0;
    push_data = '0;
    if (s1_valid) begin
      push = 1'b1;
      push_data = {region_of[issue][0], s1_odd, s1_entry[32+KW+:2],
                   SA'(s1_row + 32'(s1_entry[32+:KW])), s1_row_end, 1'b0, y_here, s1_entry[31:0]};
    end else if (active && last_pushed && !s1_valid && room) begin
      push = 1'b1;
      push_data = {{(RA + 1){1'b0}}, end_beat};
    end
  end
  always_ff @(posedge ap_clk) begin
    if (read_x) begin
      s1_entry <= own[issue][at[KW-1:0]];
      y_here <= y_positions[issue][ky[KW-1:0]];
      s1_row <= row_address;
      s1_odd <= ky[0];
      s1_row_end <= at + 1 == own_count[issue];
    end
  end
  // The rows issued this frame, each closed by its last ray's row end (once that is written
  // back, the row is final), and the count before each slice.
  logic [31:0] rows_issued, row_base[3];
  always_ff @(posedge ap_clk) begin
    if (!running && ap_start) rows_issued <= 0;
    else if (read_x && at + 1 == own_count[issue]) rows_issued <= rows_issued + 1;
    if (ready && go) row_base[issue] <= rows_issued;
  end

  logic lane_started, lane_finished;  // this region's lane was started, is done
  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) begin
      running <= 1'b0;
      stepping <= 1'b0;
      start_steppers <= 1'b0;
      x_started <= 1'b0;
      y_started <= 1'b0;
      full <= 3'b000;
      fill <= 2'd0;
      x_filled <= 1'b0;
      y_filled <= 1'b0;
      issue <= 2'd0;
      active <= 1'b0;
      held <= 1'b0;
      scanning <= 1'b0;
      scanned <= 1'b0;
      scan_valid <= 1'b0;
      lane_started <= 1'b0;
      lane_finished <= 1'b0;
      s1_valid <= 1'b0;
      ap_done <= 1'b0;
      ap_ready <= 1'b0;
    end else begin
      ap_done <= 1'b0;
      ap_ready <= 1'b0;
      start_steppers <= 1'b0;
      // Frame: regions one after another, each once both steppers are done with the last.
      if (!running && ap_start) begin
        running <= 1'b1;
        region <= 0;
        region_collected <= 0;
        issued <= 0;
        far_migrations <= 0;
        expected <= 0;
        frame_slices <= total_slices;
        // The last frame's last slice is no longer held: the new frame's lane clears its window.
        held <= 1'b0;
        full <= 3'b000;
      end
      if (running && !stepping && region < regions && !start_steppers) begin
        stepping <= 1'b1;
        start_steppers <= 1'b1;
        x_started <= 1'b1;
        y_started <= 1'b1;
      end
      if (x_done) x_started <= 1'b0;
      if (y_done) y_started <= 1'b0;
      // The next region's counts apply once the last slice of this one is collected.
      if (stepping && !start_steppers && !x_started && !y_started && !x_valid && !y_valid &&
          !x_filled && !y_filled) begin
        stepping <= 1'b0;
        region <= region + 1;
        region_collected <= 0;
      end
      // Collecting: each axis's positions and in-volume run.
      if (x_take) begin
        if (x_position[32] && !x_found) begin
          x_found <= 1'b1;
          x_open <= 1'b1;
        end else if (!x_position[32]) begin
          x_open <= 1'b0;
        end
        if (x_owned) owning <= owning + 1;
        if (x_at + 1 == x_count) x_filled <= 1'b1;
        x_at <= x_at + 1;
        x_third <= x_mod == 2 ? x_third + 1 : x_third;
        x_mod <= x_mod == 2 ? 0 : x_mod + 1;
      end
      if (y_take) begin
        if (y_position[32] && !y_found) begin
          y_found <= 1'b1;
          y_open <= 1'b1;
          y_first[fill] <= y_at;
          y_last[fill] <= y_at;
        end else if (y_position[32] && y_open) begin
          y_last[fill] <= y_at;
        end else if (!y_position[32]) begin
          y_open <= 1'b0;
        end
        if (y_at + 1 == y_count) y_filled <= 1'b1;
        y_at <= y_at + 1;
      end
      if (x_filled && y_filled) begin
        full[fill] <= 1'b1;
        count_x[fill] <= x_count;
        thirds[fill] <= 32'(x_third) + 32'(x_mod != 0);  // x_at is x_count
        count_y[fill] <= y_count;
        own_count[fill] <= owning;
        first_of_region[fill] <= region_collected == 0;
        region_of[fill] <= region[RG-1:0];
        region_collected <= region_collected + 1;
        if (!y_found) begin
          y_first[fill] <= 1;
          y_last[fill] <= 0;
        end
        fill <= next_of(fill);
        x_filled <= 1'b0;
        y_filled <= 1'b0;
      end
      if ((x_filled && y_filled) || !running) begin
        x_at <= 0;
        x_third <= 0;
        x_mod <= 0;
        y_at <= 0;
        owning <= 0;
        x_found <= 1'b0;
        x_open <= 1'b0;
        y_found <= 1'b0;
        y_open <= 1'b0;
      end
      // Between slices of a region: the columns that change owner, out and in.
      if (scan_start) begin
        scanning <= 1'b1;
        scan <= 0;
        scan_column_at <= 0;
        look <= 0;
        looks <= !(active ? first_of_region[next_of(issue)] : first_of_region[issue]) ? 2'd1 :
            merging ? 2'd2 : 2'd3;
        scan_old <= active ? issue : previous_of(issue);
        scan_new <= active ? next_of(issue) : issue;
        boundary <= active ? first_of_region[next_of(issue)] : first_of_region[issue];
        scan_end <= (active ? first_of_region[next_of(issue)] : first_of_region[issue]) ?
            (merging ? 2 : 3) * count_x[active ? issue : previous_of(issue)] :
            count_x[active ? next_of(issue) : issue];
      end
      scan_valid <= scanning && scan < scan_end && leaving < 2;
      if (scanning && scan < scan_end && leaving < 2) begin
        scan <= scan + 1;
        if (look + 1 == looks) begin
          look <= 0;
          scan_column_at <= scan_column_at + 1;
        end else begin
          look <= look + 1;
        end
      end
      if (scan_valid) begin
        if (send_column) begin
          if (next_owner != (id == 8'(P - 1) ? 8'd0 : id + 8'd1) &&
              next_owner != (id == 8'd0 ? 8'(P - 1) : id - 8'd1)) begin
            far_migrations <= far_migrations + 1;
          end
        end
        if (need_column) expected <= expected + count_y[scan_old];
      end
      if (scanning && scan >= scan_end && !scan_valid) begin
        scanning <= 1'b0;
        scanned <= 1'b1;
      end
      // Issuing: row by row through the window, then the end beat.
      // A slice issues once the columns moving into it are in and those leaving are out.
      if (lane_start) lane_started <= 1'b1;
      if (lane_done) lane_finished <= 1'b1;
      if (ready && go) begin
        active <= 1'b1;
        scanned <= 1'b0;
        lane_started <= 1'b0;
        lane_finished <= 1'b0;
        held <= 1'b0;
        if (held) full[previous_of(issue)] <= 1'b0;
        at <= 0;
        ky <= y_first[issue];
        row_address <= (y_first[issue] >> 1) * thirds[issue];
        last_pushed <= window_empty;
      end
      s1_valid <= read_x;
      if (read_x) begin
        if (at + 1 == own_count[issue]) begin
          at <= 0;
          if (ky == y_last[issue]) begin
            last_pushed <= 1'b1;
          end else begin
            ky <= ky + 1;
            if (ky[0]) row_address <= row_address + thirds[issue];
          end
        end else begin
          at <= at + 1;
        end
      end
      if (active && last_pushed && !s1_valid && room) begin
        active <= 1'b0;
        held <= 1'b1;  // its owners stay until the next slice's migration
        issue <= next_of(issue);
        issued <= issued + 1;
        if (issued + 1 == frame_slices) begin
          running <= 1'b0;
          ap_done <= 1'b1;
          ap_ready <= 1'b1;
        end
      end
    end
  end
  assign ap_idle = !running;
  assign issuing = active;
  // The columns of the transition into the next slice are out and in; a region's first slice
  // also waits for the lane.
  logic moved;
  assign moved = !held || P == 1 ||
      (scanned && leaving == 0 && sender_idle && received == expected);
  assign lane_start = running && !active && full[issue] && first_of_region[issue] &&
      issued < slices_allowed && settled && moved && !lane_started;
  assign ready = running && !active && full[issue] && issued < slices_allowed && moved &&
      (!first_of_region[issue] || lane_finished);
  assign send_thirds = SA'(thirds[scan_old]);
  assign scan_done = scanned && leaving == 0;
  assign old_y_first = y_first[scan_old];
  assign old_y_last = y_last[scan_old];
  assign old_row_base = row_base[scan_old];
  assign old_has_rays = own_count[scan_old] != 0;
  assign send_rows = count_y[scan_old];
  assign send_half = region_of[scan_old][0];
  // The lane's windows: the old (the slice held) and the new (the next to issue).
  assign lane_clear = !held;
  assign lane_src_x_first = $signed(field[region_of[previous_of(issue)]][11][31:0]);
  assign lane_src_y_first = $signed(field[region_of[previous_of(issue)]][12][31:0]);
  // The shift is the farther region's (against the nearer): the old window's back to front,
  // the new one's front to back.
  assign lane_shift_x = $signed(field[region_of[merging ? previous_of(issue) : issue]][13][31:0]);
  assign lane_shift_y = $signed(field[region_of[merging ? previous_of(issue) : issue]][14][31:0]);
  assign lane_src_x_count = $signed(count_x[previous_of(issue)]);
  assign lane_src_y_count = $signed(count_y[previous_of(issue)]);
  assign lane_src_thirds = thirds[previous_of(issue)];
  assign lane_dst_x_first = $signed(field[region_of[issue]][11][31:0]);
  assign lane_dst_y_first = $signed(field[region_of[issue]][12][31:0]);
  assign lane_dst_x_count = $signed(count_x[issue]);
  assign lane_dst_y_count = $signed(count_y[issue]);
  assign lane_dst_thirds = thirds[issue];
  assign lane_src_half = region_of[previous_of(issue)][0];
  assign lane_dst_half = region_of[issue][0];
  assign lane_owner = owners[issue][lane_column];
endmodule
