// One processing element: its column banks, gradient unit, ray stepper and the stages of its
// ray path, chained by AXI4-Stream, around its compositing-buffer bank.
//   columns -> slice_store (column banks, gradient unit, gradient planes)
//   ray_issuer (two ray steppers, the in-volume window, this PE's rays)
//        -> slice_store's sampler (voxel and gradient filters) -> shader
//        -> join with the ray's partial from the buffer bank -> sample_gate
//        -> compositor -> back into the buffer bank
//   resample_lane between regions: the old window's half of the bank into the new one's
//   (merged back to front, split front to back)
// A ray beat carries the ray's bank address; the address travels beside the samples in a
// queue as deep as the column banks and the shader hold, so the stages keep their own
// handshakes. The slice's end beat follows its rays through the queue: once every ray of the
// slice is written back it counts the slice done, so the next slice never reads a partial that
// is still in the compositor.
// ap_start starts a frame; the PE is idle again once every slice it issued is written back.
// Buffer words: r, g, b, a, then the opacity in front of the region (front to back),
// ACCUM_BITS each, r in the low bits. The bank (ray_bank.sv) holds two windows of up to
// MAX_RAYS rays in six memories: a buffer address is the region's parity, the row's parity, the
// column mod 3, then (row >> 1) * ceil(columns / 3) + column / 3 in SA bits.
// The PE's place in the ring (id) is an input that pe_array straps, not a parameter: the P
// PEs are one design, laid out once and repeated, and one model in a simulator.
module pe #(
    parameter int P = 1,
    parameter int MAX_COLUMNS = 256,
    parameter int MAX_ROWS = 256,
    parameter int MAX_RAYS = 65536,
    parameter int MAX_WINDOW = 256,
    parameter int MAX_REGIONS = 16,
    localparam int Gradient = erp_formats_pkg::VOXEL_BITS + 2,
    // a window in one memory: a sixth of it, and up to a column and a row more
    localparam int SA = $clog2((MAX_RAYS + 5) / 6 + MAX_WINDOW),
    localparam int Migration = 13 + SA + 5 * erp_formats_pkg::ACCUM_BITS
) (
    input  logic                                     ap_clk,
    input  logic                                     ap_rst_n,
    input  logic [7:0]                               id,  // strapped by pe_array
    input  logic                                     ap_start,
    output logic                                     ap_idle,
    // registers
    input  logic [31:0]                              nx,
    input  logic [31:0]                              ny,
    input  logic [31:0]                              columns,
    input  logic [31:0]                              slices,
    input  logic                                     descending,
    input  logic                                     phong,
    input  logic signed [31:0]                       light_x,
    input  logic signed [31:0]                       light_y,
    input  logic signed [31:0]                       light_z,
    input  logic signed [31:0]                       anisotropy_x,
    input  logic signed [31:0]                       anisotropy_y,
    input  logic signed [31:0]                       anisotropy_z,
    input  logic [63:0]                              fade_reciprocal,
    input  logic                                     front_to_back,
    input  logic [31:0]                              termination_opacity,
    input  logic                                     table_we,
    input  logic                                     table_select,
    input  logic [15:0]                              table_address,
    input  logic [63:0]                              table_data,
    input  logic [31:0]                              regions,
    input  logic                                     region_we,
    input  logic [$clog2(MAX_REGIONS)-1:0]           region_address,
    input  logic [3:0]                               region_field,
    input  logic [63:0]                              region_data,
    input  logic [31:0]                              slices_allowed,
    output logic                                     ready,  // for the slice barrier
    input  logic                                     go,
    // each slice's row window (slice_store.sv), then its voxel columns: the distributor's share
    // of this PE, and its neighbours' over the ring; the right neighbour's gradient planes in,
    // this PE's out to the left neighbour
    input  logic [31:0]                              window_TDATA,
    input  logic                                     window_TVALID,
    output logic                                     window_TREADY,
    input  logic [15:0]                              own_TDATA,
    input  logic                                     own_TVALID,
    output logic                                     own_TREADY,
    input  logic [15:0]                              left_TDATA,
    input  logic                                     left_TVALID,
    output logic                                     left_TREADY,
    input  logic [15:0]                              right_TDATA,
    input  logic                                     right_TVALID,
    output logic                                     right_TREADY,
    input  logic [3*Gradient-1:0]                    right_gradients_TDATA,
    input  logic                                     right_gradients_TVALID,
    output logic                                     right_gradients_TREADY,
    output logic [3*Gradient-1:0]                    gradients_TDATA,
    output logic                                     gradients_TVALID,
    input  logic                                     gradients_TREADY,
    // the compositing-buffer bank, from outside while buffer_select is high (the PE idle)
    input  logic                                     buffer_select,
    input  logic                                     buffer_we,
    input  logic [SA+3:0]                            buffer_address,
    input  logic [5*erp_formats_pkg::ACCUM_BITS-1:0] buffer_wdata,
    output logic [5*erp_formats_pkg::ACCUM_BITS-1:0] buffer_rdata,
    output logic [31:0]                              slices_done,
    // ray columns that change owner between slices, to and from the neighbours: the parity of
    // the slice they move into, the PE they move to, the ray's buffer address, then its word
    output logic [Migration-1:0]                     to_left_TDATA,
    output logic                                     to_left_TVALID,
    input  logic                                     to_left_TREADY,
    output logic [Migration-1:0]                     to_right_TDATA,
    output logic                                     to_right_TVALID,
    input  logic                                     to_right_TREADY,
    input  logic [Migration-1:0]                     from_left_TDATA,
    input  logic                                     from_left_TVALID,
    output logic                                     from_left_TREADY,
    input  logic [Migration-1:0]                     from_right_TDATA,
    input  logic                                     from_right_TVALID,
    output logic                                     from_right_TREADY,
    output logic [31:0]                              far_migrations
);
  localparam int F = erp_formats_pkg::ACCUM_BITS;
  localparam int RA = SA + 4;  // a buffer address
  // Rays in flight from the issue to the join: the sampler's and the shader's stages and a
  // clock either side, in a power of two. Fewer and the issue waits on the queue (at 16 the 64^3
  // checker at P = 3 took 14% more clocks, at 32 and 64 none).
  localparam int InFlight =
      1 << $clog2(erp_pipeline_pkg::SAMPLER_LATENCY + erp_pipeline_pkg::SHADER_LATENCY + 2);

  // ---------------------------------------------------------------- rays
  // The rays this PE owns, scanline by scanline, each slice closed by an end beat: x position
  // (bits 31:0), y position (63:32), end of slice (64), last ray of its row (65), the ray's
  // buffer address above.
  logic [65+RA:0] rays_TDATA;
  logic rays_TVALID, rays_TREADY, issuer_idle;
  logic [31:0] issued;
  logic [$clog2(MAX_WINDOW)+8:0] leave;
  logic leave_valid, leave_ready, sender_idle, scan_done, old_has_rays;
  logic [31:0] old_y_first, old_y_last, old_row_base;
  logic [SA-1:0] send_thirds;
  logic [31:0] send_rows, received;
  logic send_half, quiet;
  logic issuing;
  // The resample lane's side of the issuer, and the bank words it reads.
  logic lane_start, lane_clear, lane_done, lane_idle, lane_src_half, lane_dst_half;
  logic signed [31:0] lane_src_x_first, lane_src_x_count, lane_src_y_first, lane_src_y_count;
  logic signed [31:0] lane_dst_x_first, lane_dst_x_count, lane_dst_y_first, lane_dst_y_count;
  logic signed [31:0] lane_shift_x, lane_shift_y;
  logic [31:0] lane_src_thirds, lane_dst_thirds;
  logic [$clog2(MAX_WINDOW)-1:0] lane_column;
  logic [7:0] lane_owner;
  logic lane_read, lane_write;
  logic [6*(SA+1)-1:0] lane_read_address;
  logic [RA-1:0] lane_write_address;
  logic [5*F-1:0] lane_write_data;
  logic [30*F-1:0] bank_data;
  /* verilator lint_off PINCONNECTEMPTY */
  ray_issuer #(
      .P(P),
      .SA(SA),
      .MAX_WINDOW(MAX_WINDOW),
      .MAX_REGIONS(MAX_REGIONS),
      .MAX_COLUMNS(MAX_COLUMNS)
  ) issuer (
      .ap_clk,
      .ap_rst_n,
      .id,
      .ap_start,
      .ap_done(),
      .ap_idle(issuer_idle),
      .ap_ready(),
      .nx,
      .ny,
      .regions,
      .region_we,
      .region_address,
      .region_field,
      .region_data,
      .slices_allowed,
      .merging(!front_to_back),
      .settled(quiet),
      .issued,
      .leave_TDATA(leave),
      .leave_TVALID(leave_valid),
      .leave_TREADY(leave_ready),
      .send_thirds,
      .send_rows,
      .send_half,
      .sender_idle,
      .scan_done,
      .old_y_first,
      .old_y_last,
      .old_row_base,
      .old_has_rays,
      .received,
      .far_migrations,
      .issuing,
      .ready,
      .go,
      .lane_start,
      .lane_clear,
      .lane_done,
      .lane_src_x_first,
      .lane_src_x_count,
      .lane_src_y_first,
      .lane_src_y_count,
      .lane_src_thirds,
      .lane_dst_x_first,
      .lane_dst_x_count,
      .lane_dst_y_first,
      .lane_dst_y_count,
      .lane_dst_thirds,
      .lane_shift_x,
      .lane_shift_y,
      .lane_src_half,
      .lane_dst_half,
      .lane_column,
      .lane_owner,
      .rays_TDATA,
      .rays_TVALID,
      .rays_TREADY
  );
  /* verilator lint_on PINCONNECTEMPTY */
  assign ap_idle = issuer_idle && slices_done == issued && lane_idle;

  // ---------------------------------------------------------------- resample lane
  resample_lane #(
      .SA(SA),
      .MAX_WINDOW(MAX_WINDOW)
  ) lane (
      .ap_clk,
      .ap_rst_n,
      .id,
      .ap_start(lane_start),
      .ap_done(lane_done),
      .ap_idle(lane_idle),
      .clear(lane_clear),
      .front_to_back,
      .src_x_first(lane_src_x_first),
      .src_x_count(lane_src_x_count),
      .src_y_first(lane_src_y_first),
      .src_y_count(lane_src_y_count),
      .src_thirds(lane_src_thirds),
      .dst_x_first(lane_dst_x_first),
      .dst_x_count(lane_dst_x_count),
      .dst_y_first(lane_dst_y_first),
      .dst_y_count(lane_dst_y_count),
      .dst_thirds(lane_dst_thirds),
      .shift_x(lane_shift_x),
      .shift_y(lane_shift_y),
      .src_half(lane_src_half),
      .dst_half(lane_dst_half),
      .owner_column(lane_column),
      .owner(lane_owner),
      .read_enable(lane_read),
      .read_address(lane_read_address),
      .read_data(bank_data),
      .write_enable(lane_write),
      .write_address(lane_write_address),
      .write_data(lane_write_data)
  );

  // ---------------------------------------------------------------- column banks
  logic bank_ready, bank_valid, queue_room;
  logic [111:0] sample;
  logic shader_ready;
  logic [$clog2(InFlight):0] queued;
  assign queue_room = queued < ($clog2(InFlight) + 1)'(InFlight);
  assign rays_TREADY = bank_ready && queue_room;
  slice_store #(
      .P(P),
      .MAX_COLUMNS(MAX_COLUMNS),
      .MAX_ROWS(MAX_ROWS)
  ) banks (
      .ap_clk,
      .ap_rst_n,
      .id,
      .nx,
      .ny,
      .columns,
      .slices,
      .descending,
      .phong,
      .frame_start(ap_start && issuer_idle),
      .window_TDATA,
      .window_TVALID,
      .window_TREADY,
      .own_TDATA,
      .own_TVALID,
      .own_TREADY,
      .left_TDATA,
      .left_TVALID,
      .left_TREADY,
      .right_TDATA,
      .right_TVALID,
      .right_TREADY,
      .right_gradients_TDATA,
      .right_gradients_TVALID,
      .right_gradients_TREADY,
      .gradients_TDATA,
      .gradients_TVALID,
      .gradients_TREADY,
      .requests_TDATA(rays_TDATA[64:0]),
      .requests_TVALID(rays_TVALID && queue_room),
      .requests_TREADY(bank_ready),
      .samples_TDATA(sample),
      .samples_TVALID(bank_valid),
      .samples_TREADY(shader_ready)
  );

  // The rays in flight, in order: their addresses and row ends, and the slices' end beats.
  logic [RA+1:0] ray_head;
  logic take_ray;
  fifo #(
      .WIDTH(RA + 2),
      .DEPTH(InFlight)
  ) in_flight (
      .ap_clk,
      .ap_rst_n,
      .push(rays_TVALID && rays_TREADY),
      .data({rays_TDATA[66+:RA], rays_TDATA[65], rays_TDATA[64]}),
      .pop(take_ray),
      .head(ray_head),
      .count(queued)
  );

  // ---------------------------------------------------------------- shader
  logic [4*F-1:0] colour;
  logic colour_valid, colour_ready;
  shader shading (
      .ap_clk,
      .ap_rst_n,
      .table_we,
      .table_select,
      .table_address,
      .table_data,
      .light_x,
      .light_y,
      .light_z,
      .anisotropy_x,
      .anisotropy_y,
      .anisotropy_z,
      .fade_reciprocal,
      .phong,
      .requests_TDATA(sample),
      .requests_TVALID(bank_valid),
      .requests_TREADY(shader_ready),
      .colours_TDATA(colour),
      .colours_TVALID(colour_valid),
      .colours_TREADY(colour_ready)
  );

  // ---------------------------------------------------------------- join, gate, compositor
  // The stages after the join never stall: the buffer bank takes a write every clock.
  logic head_is_end, tail_busy;
  assign head_is_end = queued != 0 && ray_head[0];
  assign colour_ready = queued != 0 && !ray_head[0];
  assign take_ray = (colour_valid && colour_ready) || (head_is_end && !tail_busy);

  logic [5*F-1:0] partial;
  // The compositor's result and, beside it, where it goes (written back below).
  logic [4*F-1:0] composited;
  logic composited_valid;
  logic [RA+F+1:0] pending;
  logic j1_valid, j1_row_end;
  logic [4*F-1:0] j1_colour;
  logic [RA-1:0] j1_address;

  // ---------------------------------------------------------------- buffer bank
  // Its users: the host port (the PE idle), the resample lane (between regions), the join (the
  // head ray's partial, needed only when the head is taken) and the compositor's write-back;
  // beside them the migration's reads and arrivals, each served in a clock where it touches a
  // memory (row parity, column mod 3) the others leave free.
  function automatic logic [2:0] memory_of(input logic [RA-1:0] a);
    memory_of = (a[SA+2] ? 3'd3 : 3'd0) + 3'(a[SA+:2]);
  endfunction
  function automatic logic [SA:0] word_of(input logic [RA-1:0] a);
    word_of = {a[SA+3], a[SA-1:0]};
  endfunction
  logic [RA-1:0] single_address, write_address;
  logic single_read, write_enable;
  logic [5*F-1:0] write_data;
  // the two senders' reads (0 leftwards, 1 rightwards) and the two arrivals (0 from the left)
  // (scalars, not arrays: the rightward sender's choice depends on the leftward one's)
  logic [RA-1:0] send_address_left, send_address_right, arrival_address_left, arrival_address_right;
  logic send_wanted_left, send_wanted_right, from_left, from_right;
  logic [5*F-1:0] arrival_data_left, arrival_data_right;
  assign single_address = buffer_select ? buffer_address : ray_head[RA+1:2];
  assign single_read = buffer_select || take_ray;
  assign write_enable = buffer_select ? buffer_we :
      lane_write || (composited_valid && pending[0]);
`ifndef SYNTHESIS
  // The bank's one write port has one writer a clock: the lane runs between regions, once every
  // ray issued is written back, so a compositor write beside it would be lost.
  always_ff @(posedge ap_clk) begin
    if (ap_rst_n && !buffer_select) begin
      assert (!(lane_write && composited_valid && pending[0]))
      else $error("pe %0d: the resample lane and the compositor write the bank in one clock", id);
    end
  end
`endif
  assign write_address = buffer_select ? buffer_address : lane_write ? lane_write_address :
      pending[RA+F:F+1];
  assign write_data = buffer_select ? buffer_wdata : lane_write ? lane_write_data :
      {pending[F:1], composited};
  logic [6*(SA+1)-1:0] bank_read_address, bank_write_address;
  logic [5:0] bank_write_enable;
  logic [30*F-1:0] bank_write_data;
  // The memories a sender may read this clock: those the others leave free, and for the
  // rightward sender not the one the leftward sender reads. A sender reads only a memory it was
  // told is free, so a read it wants is granted.
  logic [5:0] send_free;
  logic [2:0] join_memory, left_send_memory;
  assign join_memory = memory_of(single_address);
  assign left_send_memory = memory_of(send_address_left);
  always_comb begin
    for (int m = 0; m < 6; m++) begin
      send_free[m] = !buffer_select && !lane_read && !(single_read && join_memory == 3'(m));
    end
  end
  always_comb begin
    for (int m = 0; m < 6; m++) begin
      bank_read_address[m*(SA+1)+:SA+1] = word_of(single_address);
      if (lane_read && !buffer_select) begin
        bank_read_address[m*(SA+1)+:SA+1] = lane_read_address[m*(SA+1)+:SA+1];
      end else if (!(single_read && memory_of(single_address) == 3'(m))) begin
        if (send_wanted_right && memory_of(send_address_right) == 3'(m)) begin
          bank_read_address[m*(SA+1)+:SA+1] = word_of(send_address_right);
        end
        if (send_wanted_left && memory_of(send_address_left) == 3'(m)) begin
          bank_read_address[m*(SA+1)+:SA+1] = word_of(send_address_left);
        end
      end
      bank_write_enable[m] = 1'b0;
      bank_write_address[m*(SA+1)+:SA+1] = word_of(write_address);
      bank_write_data[m*5*F+:5*F] = write_data;
      if (write_enable && memory_of(write_address) == 3'(m)) begin
        bank_write_enable[m] = 1'b1;
      end else begin
        if (from_right && memory_of(arrival_address_right) == 3'(m)) begin
          bank_write_enable[m] = 1'b1;
          bank_write_address[m*(SA+1)+:SA+1] = word_of(arrival_address_right);
          bank_write_data[m*5*F+:5*F] = arrival_data_right;
        end
        if (from_left && memory_of(arrival_address_left) == 3'(m)) begin
          bank_write_enable[m] = 1'b1;
          bank_write_address[m*(SA+1)+:SA+1] = word_of(arrival_address_left);
          bank_write_data[m*5*F+:5*F] = arrival_data_left;
        end
      end
    end
  end
  // What the single read's word comes out of, one-hot: each memory's word gated by its own bit
  // and or-ed, a select bit fanning out to one word's gates (a select by index was a 480-bit
  // shifter, the PE's slowest path at 16.1 ns).
  logic [5:0] single_memory;
  always_ff @(posedge ap_clk) single_memory <= 6'd1 << memory_of(single_address);
  ray_bank #(
      .SA(SA),
      .DEPTH((MAX_RAYS + 5) / 6 + MAX_WINDOW),
      .WIDTH(5 * F)
  ) bank (
      .ap_clk,
      .read_address(bank_read_address),
      .read_data(bank_data),
      .write_enable(bank_write_enable),
      .write_address(bank_write_address),
      .write_data(bank_write_data)
  );
  always_comb begin
    partial = '0;
    for (int m = 0; m < 6; m++) begin
      partial = partial | (bank_data[m*5*F+:5*F] & {5 * F{single_memory[m]}});
    end
  end
  // The host port's word is registered: the bank's read mux ends at a flip-flop, not a pin.
  always_ff @(posedge ap_clk) buffer_rdata <= partial;

  logic [6*F-1:0] gate_beat;
  assign gate_beat = {partial[3*F+:F], partial[4*F+:F], j1_colour};
  logic [4*F:0] gated;
  logic gated_valid;
  sample_gate gate (
      .ap_clk,
      .ap_rst_n,
      .front_to_back,
      .termination_opacity,
      .beats_TDATA(gate_beat),
      .beats_TVALID(j1_valid),
      /* verilator lint_off PINCONNECTEMPTY */
      .beats_TREADY(),
      /* verilator lint_on PINCONNECTEMPTY */
      .colours_TDATA(gated),
      .colours_TVALID(gated_valid),
      .colours_TREADY(1'b1)
  );
  logic [5*F-1:0] j2_partial;
  logic [RA-1:0] j2_address;
  logic j2_row_end;
  // Front to back the partial is in front of the sample: the same "over" with the two swapped.
  logic [8*F-1:0] over_beat;
  assign over_beat = front_to_back ? {gated[4*F-1:0], j2_partial[4*F-1:0]} :
                                     {j2_partial[4*F-1:0], gated[4*F-1:0]};
  compositor over (
      .ap_clk,
      .ap_rst_n,
      .beats_TDATA(over_beat),
      .beats_TVALID(gated_valid),
      /* verilator lint_off PINCONNECTEMPTY */
      .beats_TREADY(),
      /* verilator lint_on PINCONNECTEMPTY */
      .rays_TDATA(composited),
      .rays_TVALID(composited_valid),
      .rays_TREADY(1'b1)
  );
  // Beside the compositor: where its result goes, whether the gate kept the sample, and the
  // opacity in front, which the region keeps.
  // It holds the compositor's beats in flight: a beat enters as the oldest leaves, so its
  // latency's worth, in a power of two (a queue holds at least 2).
  localparam int Beside = 1 << $clog2(erp_pipeline_pkg::COMPOSITOR_LATENCY > 2 ?
                                      erp_pipeline_pkg::COMPOSITOR_LATENCY : 2);
  logic [$clog2(Beside):0] compositing;
  fifo #(
      .WIDTH(RA + F + 2),
      .DEPTH(Beside)
  ) beside (
      .ap_clk,
      .ap_rst_n,
      .push(gated_valid),
      .data({j2_row_end, j2_address, j2_partial[4*F+:F], gated[4*F]}),
      .pop(composited_valid),
      .head(pending),
      .count(compositing)
  );

  // ---------------------------------------------------------------- migration
  // Between two slices of a region the columns whose owner changes move; between regions the
  // same words carry the old window's columns a neighbour's lane taps, into the same addresses.
  // The issuer lists the columns leaving; a sender per direction (column_sender.sv) keeps its
  // list and sends it row by row as the slice's rows are written back, so the words flow while
  // the slice is still being composited. Arrivals from both sides are written beside the
  // compositor, each in a memory it leaves free; words for PEs further on are passed along the
  // way they were going. A word carries the parity of the slice its column moves into.
  localparam int KW = $clog2(MAX_WINDOW);
  // between slices: every ray issued is written back
  assign quiet = !issuing && slices_done == issued && !buffer_select;
  logic next_parity;  // of the slice the current transition moves into
  assign next_parity = issuing ? !issued[0] : issued[0];
  logic [31:0] rows_written;  // row ends written back this frame
  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n || (ap_start && issuer_idle)) rows_written <= 0;
    else if (composited_valid && pending[RA+F+1]) rows_written <= rows_written + 1;
  end

  logic slice_starts, clear_senders;
  assign slice_starts = ready && go;
  assign clear_senders = slice_starts || (ap_start && issuer_idle);
  logic [Migration-1:0] own_word[2];
  logic own_valid[2], own_ready[2], collecting[2], sent[2];
  assign leave_ready = collecting[0] && collecting[1];
  for (genvar d = 0; d < 2; d++) begin : g_sender
    logic [RA-1:0] address;
    logic wanted;
    column_sender #(
        .SA(SA),
        .MAX_WINDOW(MAX_WINDOW)
    ) sender (
        .ap_clk,
        .ap_rst_n,
        .clear(clear_senders),
        .leave_valid(leave_valid && leave_ready && leave[KW+8] == d[0]),
        .leave_data(leave[KW+7:0]),
        .collecting(collecting[d]),
        .scan_done,
        .rows(send_rows),
        .thirds(send_thirds),
        .half(send_half),
        .old_y_first,
        .old_y_last,
        .old_row_base,
        .old_has_rays,
        .rows_written,
        .parity(next_parity),
        .free(send_free),
        .taken_valid(d == 1 && send_wanted_left),
        .taken(left_send_memory),
        .read_wanted(wanted),
        .read_address(address),
        .bank_data,
        .words_TDATA(own_word[d]),
        .words_TVALID(own_valid[d]),
        .words_TREADY(own_ready[d]),
        .sent(sent[d])
    );
    if (d == 0) begin : g_left
      assign send_address_left = address;
      assign send_wanted_left = wanted;
    end else begin : g_right
      assign send_address_right = address;
      assign send_wanted_right = wanted;
    end
  end
  assign sender_idle = sent[0] && sent[1];

  // Words passing through, one queue per direction; they go before this PE's own.
  logic [Migration-1:0] pass_right_head, pass_left_head;
  logic [1:0] pass_right_count, pass_left_count;
  logic left_through, right_through;  // an input word for a PE further on
  assign left_through = from_left_TVALID && from_left_TDATA[5*F+RA+:8] != id;
  assign right_through = from_right_TVALID && from_right_TDATA[5*F+RA+:8] != id;
  logic pass_right_pop, pass_left_pop;
  assign pass_right_pop = pass_right_count != 0 && to_right_TREADY;
  assign pass_left_pop = pass_left_count != 0 && to_left_TREADY;
  assign own_ready[0] = pass_left_count == 0 && to_left_TREADY;
  assign own_ready[1] = pass_right_count == 0 && to_right_TREADY;
  fifo #(
      .WIDTH(Migration),
      .DEPTH(2)
  ) passing_right (
      .ap_clk,
      .ap_rst_n,
      .push(left_through && pass_right_count < 2),
      .data(from_left_TDATA),
      .pop(pass_right_pop),
      .head(pass_right_head),
      .count(pass_right_count)
  );
  fifo #(
      .WIDTH(Migration),
      .DEPTH(2)
  ) passing_left (
      .ap_clk,
      .ap_rst_n,
      .push(right_through && pass_left_count < 2),
      .data(from_right_TDATA),
      .pop(pass_left_pop),
      .head(pass_left_head),
      .count(pass_left_count)
  );
  assign to_right_TVALID = pass_right_count != 0 || own_valid[1];
  assign to_left_TVALID = pass_left_count != 0 || own_valid[0];
  assign to_right_TDATA = pass_right_count != 0 ? pass_right_head : own_word[1];
  assign to_left_TDATA = pass_left_count != 0 ? pass_left_head : own_word[0];
  // Only the columns moving into this PE's next slice, into the arrival slots of their side;
  // from there each once its memory is free (from the right only if not the memory the word
  // from the left takes).
  logic arriving_left, arriving_right, left_room, right_room;
  logic [5:0] arrival_free_left, arrival_free_right;
  assign arriving_left = from_left_TVALID && !left_through &&
      from_left_TDATA[Migration-1] == next_parity;
  assign arriving_right = from_right_TVALID && !right_through &&
      from_right_TDATA[Migration-1] == next_parity;
  logic [2:0] write_memory, left_arrival_memory;
  assign write_memory = memory_of(write_address);
  assign left_arrival_memory = memory_of(arrival_address_left);
  always_comb begin
    for (int m = 0; m < 6; m++) begin
      arrival_free_left[m] = !buffer_select && lane_idle && !(write_enable && write_memory == 3'(m));
    end
  end
  always_comb begin
    for (int m = 0; m < 6; m++) begin
      arrival_free_right[m] = arrival_free_left[m] && !(from_left && left_arrival_memory == 3'(m));
    end
  end
  arrival_slots #(
      .SA(SA)
  ) left_arrivals (
      .ap_clk,
      .ap_rst_n,
      .in_data(from_left_TDATA[RA+5*F-1:0]),
      .in_valid(arriving_left),
      .in_ready(left_room),
      .free(arrival_free_left),
      .write(from_left),
      .write_address(arrival_address_left),
      .write_data(arrival_data_left)
  );
  arrival_slots #(
      .SA(SA)
  ) right_arrivals (
      .ap_clk,
      .ap_rst_n,
      .in_data(from_right_TDATA[RA+5*F-1:0]),
      .in_valid(arriving_right),
      .in_ready(right_room),
      .free(arrival_free_right),
      .write(from_right),
      .write_address(arrival_address_right),
      .write_data(arrival_data_right)
  );
  assign from_left_TREADY = left_through ? pass_right_count < 2 :
      from_left_TDATA[Migration-1] == next_parity && left_room;
  assign from_right_TREADY = right_through ? pass_left_count < 2 :
      from_right_TDATA[Migration-1] == next_parity && right_room;
  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) begin
      received <= 0;
    end else if (ap_start && issuer_idle) begin
      received <= 0;
    end else begin
      received <= received + 32'(from_left) + 32'(from_right);
    end
  end
  assign tail_busy = j1_valid || gated_valid || compositing != 0;

  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) begin
      j1_valid <= 1'b0;
      slices_done <= 0;
    end else begin
      j1_valid <= colour_valid && colour_ready;
      if (ap_start && issuer_idle) slices_done <= 0;
      else if (head_is_end && !tail_busy) slices_done <= slices_done + 1;
    end
    j1_colour <= colour;
    j1_address <= ray_head[RA+1:2];
    j1_row_end <= ray_head[1];
    j2_partial <= partial;
    j2_address <= j1_address;
    j2_row_end <= j1_row_end;
  end
`ifndef SYNTHESIS
  // Nothing is valid while reset is held, from its second clock (every register has taken its
  // reset value by then): a word left from before would reach a neighbour, the shader or the
  // bank after reset.
  logic reset_held;
  initial reset_held = 1'b0;  // a simulation's first clock may be in reset: not yet checked
  always_ff @(posedge ap_clk) begin
    reset_held <= !ap_rst_n;
    if (!ap_rst_n && reset_held) begin
      assert (!(to_left_TVALID || to_right_TVALID || gradients_TVALID || rays_TVALID ||
                bank_valid || colour_valid || gated_valid || composited_valid || lane_write))
      else
        $error("pe %0d: a stream is valid during reset (%b)", id, {to_left_TVALID,
               to_right_TVALID, gradients_TVALID, rays_TVALID, bank_valid, colour_valid,
               gated_valid, composited_valid, lane_write});
    end
  end
`endif
endmodule
