// The array's voxel side: the distributor, P PEs and the ring links between them. The slice
// path delivers P voxels per clock; the distributor hands voxel x to PE x mod P and, over the
// ring, to its neighbours either side, whose link ports line the columns up with their own;
// each PE's gradient planes travel to its left neighbour the same way. Every link is one hop
// between adjacent PEs (PE P - 1 and PE 0 are adjacent across the seam). Each PE steps its own
// rays from the region registers, written into every PE at once. Control is ap_ctrl_hs: a frame
// is done when every PE has written back every slice. `slices_allowed` is the slice barrier:
// no PE issues a slice at or beyond it. Between slices of a region the ray columns that change
// owner move over the ring to the neighbour that owns them next; between regions each PE's
// resample lane merges (back to front) or splits (front to back) the old window into the new
// one, the old columns its neighbours tap crossing the ring the same way. The
// compositing-buffer banks are ports of the array for the host while it is idle: the baseplane
// is read back through them, and front to back each region's part, at the slice barrier after
// the region's last slice. Front to back the frame ends in the combine unit, started once per
// region boundary from the back (ap_ctrl_hs on combine_*): it streams region `combine_region`'s
// part (behind) and the part of the region in front of it (front) from DRAM and returns the
// front part combined over the merge of the one behind. The parts lie in DRAM column by column,
// so the unit walks both windows transposed, x for y; the Bartlett filter's weights are the
// same either way round, and so are its sums.
// Per-PE ports are packed, PE p's field at p * width. `link_fault` is for verification only:
// while it is high, the first migrating ray with a non-zero opacity that PE 0 sends rightwards
// has bit ACCUM_BITS - 2 of its red flipped on the wire to PE 1 (a forced link word), and
// `link_fault_fired` rises once that word has been taken.
module pe_array #(
    parameter int P = 2,
    parameter int MAX_COLUMNS = 256,
    parameter int MAX_ROWS = 256,
    parameter int MAX_RAYS = 65536,
    parameter int MAX_WINDOW = 256,
    parameter int MAX_REGIONS = 16,
    localparam int SA = $clog2((MAX_RAYS + 5) / 6 + MAX_WINDOW),  // as in pe.sv
    localparam int RA = SA + 4,  // a buffer address
    localparam int Word = 5 * erp_formats_pkg::ACCUM_BITS,
    localparam int Gradient = 3 * (erp_formats_pkg::VOXEL_BITS + 2),
    localparam int Migration = 9 + RA + Word,
    localparam int Ray = 4 * erp_formats_pkg::ACCUM_BITS
) (
    input  logic                 ap_clk,
    input  logic                 ap_rst_n,
    input  logic                 ap_start,
    output logic                 ap_done,
    output logic                 ap_idle,
    output logic                 ap_ready,
    // registers
    input  logic [31:0]          nx,
    input  logic [31:0]          ny,
    input  logic [31:0]          slices,
    input  logic                 descending,
    input  logic                 phong,
    input  logic signed [31:0]   light_x,
    input  logic signed [31:0]   light_y,
    input  logic signed [31:0]   light_z,
    input  logic signed [31:0]   anisotropy_x,
    input  logic signed [31:0]   anisotropy_y,
    input  logic signed [31:0]   anisotropy_z,
    input  logic [63:0]          fade_reciprocal,
    input  logic                 front_to_back,
    input  logic [31:0]          termination_opacity,
    input  logic                 table_we,
    input  logic                 table_select,
    input  logic [15:0]          table_address,
    input  logic [63:0]          table_data,
    input  logic [31:0]          regions,
    input  logic                 region_we,
    input  logic [$clog2(MAX_REGIONS)-1:0] region_address,
    input  logic [3:0]           region_field,
    input  logic [63:0]          region_data,
    input  logic [31:0]          slices_allowed,
    // the slice path: each slice's row window (slice_store.sv) to every PE, a beat a slice
    // before its voxels; then P voxels of a row per beat
    input  logic [31:0]          window_TDATA,
    input  logic                 window_TVALID,
    output logic                 window_TREADY,
    input  logic [16*P-1:0]      slice_TDATA,
    input  logic                 slice_TVALID,
    output logic                 slice_TREADY,
    // per PE: its buffer bank, its slices done and the words into it over the ring
    input  logic                 buffer_select,
    input  logic [P-1:0]         buffer_we,
    input  logic [RA*P-1:0]      buffer_address,
    input  logic [Word*P-1:0]    buffer_wdata,
    output logic [Word*P-1:0]    buffer_rdata,
    output logic [32*P-1:0]      slices_done,
    output logic [64*P-1:0]      link_words,
    output logic [32*P-1:0]      far_migrations,
    input  logic                 link_fault,
    output logic                 link_fault_fired,
    // the front-to-back combine: rays r, g, b, a of ACCUM_BITS, r in the low bits
    input  logic                 combine_start,
    input  logic [$clog2(MAX_REGIONS)-1:0] combine_region,
    output logic                 combine_done,
    output logic                 combine_idle,
    input  logic [Ray-1:0]       behind_TDATA,
    input  logic                 behind_TVALID,
    output logic                 behind_TREADY,
    input  logic [Ray-1:0]       front_TDATA,
    input  logic                 front_TVALID,
    output logic                 front_TREADY,
    output logic [Ray-1:0]       combined_TDATA,
    output logic                 combined_TVALID,
    input  logic                 combined_TREADY
);
  // The host's inputs, the frame's registers, the slice barrier and the buffer banks' port, are
  // registered here first, so the logic behind them hangs off flip-flops rather than pins: no
  // path from an input pin into a PE, and a simulator evaluates that logic once a clock instead
  // of at every change of a pin. A register takes effect a clock after it is set; a bank word
  // is read out two clocks after its address is given.
  logic [31:0] nx_q, ny_q, slices_q, termination_opacity_q, regions_q, slices_allowed_q;
  logic descending_q, phong_q, front_to_back_q;
  logic signed [31:0] light_x_q, light_y_q, light_z_q;
  logic signed [31:0] anisotropy_x_q, anisotropy_y_q, anisotropy_z_q;
  logic [63:0] fade_reciprocal_q;
  logic buffer_select_q;
  logic [P-1:0] buffer_we_q;
  logic [RA*P-1:0] buffer_address_q;
  logic [Word*P-1:0] buffer_wdata_q;
  always_ff @(posedge ap_clk) begin
    nx_q <= nx;
    ny_q <= ny;
    slices_q <= slices;
    descending_q <= descending;
    phong_q <= phong;
    light_x_q <= light_x;
    light_y_q <= light_y;
    light_z_q <= light_z;
    anisotropy_x_q <= anisotropy_x;
    anisotropy_y_q <= anisotropy_y;
    anisotropy_z_q <= anisotropy_z;
    fade_reciprocal_q <= fade_reciprocal;
    front_to_back_q <= front_to_back;
    termination_opacity_q <= termination_opacity;
    regions_q <= regions;
    slices_allowed_q <= slices_allowed;
    buffer_select_q <= buffer_select;
    buffer_we_q <= buffer_we;
    buffer_address_q <= buffer_address;
    buffer_wdata_q <= buffer_wdata;
  end
  // PE p's columns of a slice, ceil((nx - p) / P): with nx = q P + r, q and one more below r.
  localparam int NW = $clog2(P * MAX_COLUMNS + 1);
  logic [NW-1:0] nx_quotient;
  logic [(P > 1 ? $clog2(P) : 1)-1:0] nx_remainder;
  constant_divider #(
      .WIDTH(NW),
      .DIVISOR(P)
  ) shares (
      .value(NW'(nx_q)),
      .quotient(nx_quotient),
      .remainder(nx_remainder)
  );
  function automatic logic [31:0] columns_of(input int p);
    columns_of = 32'(nx_quotient) + (32'(p) < 32'(nx_remainder) ? 32'd1 : 32'd0);
  endfunction

  logic [P-1:0] window_ready;  // every PE takes each window together
  assign window_TREADY = &window_ready;
  logic [16*P-1:0] voxel;
  logic [P-1:0] own_valid, own_ready, to_left_valid, to_left_ready, to_right_valid, to_right_ready;
  distributor #(.P(P)) distribute (
      .ap_clk,
      .ap_rst_n,
      .nx(nx_q),
      .phong(phong_q),
      .slice_TDATA,
      .slice_TVALID,
      .slice_TREADY,
      .voxel_TDATA(voxel),
      .own_TVALID(own_valid),
      .own_TREADY(own_ready),
      .to_left_TVALID(to_left_valid),
      .to_left_TREADY(to_left_ready),
      .to_right_TVALID(to_right_valid),
      .to_right_TREADY(to_right_ready)
  );

  // ap_ctrl_hs over the PEs: busy from ap_start until every PE is idle again.
  logic [P-1:0] pe_idle, pe_ready;  // every PE starts each slice together
  logic busy;
  assign ap_idle = !busy;
  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) begin
      busy <= 1'b0;
      ap_done <= 1'b0;
    end else begin
      ap_done <= busy && !ap_start && &pe_idle;
      if (ap_start && !busy) busy <= 1'b1;
      else if (busy && &pe_idle) busy <= 1'b0;
    end
  end
  assign ap_ready = ap_done;

  logic [Migration-1:0] to_left[P], to_right[P];
  logic [P-1:0] to_left_valid_m, to_left_ready_m, to_right_valid_m, to_right_ready_m;
  logic [Gradient-1:0] gradient[P];
  logic [P-1:0] gradient_valid, gradient_ready;
  // The forced link word: PE 0's rightward migration wire, as PE 1 sees it.
  localparam int F = erp_formats_pkg::ACCUM_BITS;
  logic forcing;
  assign forcing = P > 1 && link_fault && !link_fault_fired && to_right_valid_m[0] &&
      to_right[0][3*F+:F] != '0;
  logic [Migration-1:0] forced_right;
  assign forced_right = to_right[0] ^ (forcing ? Migration'(1) << (F - 2) : '0);
  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) link_fault_fired <= 1'b0;
    else if (forcing && to_right_ready_m[0]) link_fault_fired <= 1'b1;
  end
  // The combine's copy of each region's window, from the same register writes as the PEs'
  // (fields 1, 2: counts; 11, 12: firsts; 13, 14: shifts).
  localparam int RG = $clog2(MAX_REGIONS);
  logic signed [31:0] window_x_first[MAX_REGIONS], window_x_count[MAX_REGIONS];
  logic signed [31:0] window_y_first[MAX_REGIONS], window_y_count[MAX_REGIONS];
  logic signed [31:0] window_shift_x[MAX_REGIONS], window_shift_y[MAX_REGIONS];
  always_ff @(posedge ap_clk) begin
    if (region_we) begin
      case (region_field)
        4'd1: window_x_count[region_address] <= region_data[31:0];
        4'd2: window_y_count[region_address] <= region_data[31:0];
        4'd11: window_x_first[region_address] <= region_data[31:0];
        4'd12: window_y_first[region_address] <= region_data[31:0];
        4'd13: window_shift_x[region_address] <= region_data[31:0];
        4'd14: window_shift_y[region_address] <= region_data[31:0];
        default: ;
      endcase
    end
  end
  logic [RG-1:0] combine_front;
  assign combine_front = combine_region - RG'(1);
  // The combine unit runs on the array's clock; its start is registered here, a clock of
  // latency per region boundary, so the decode of the boundary does not reach into the unit.
  // osu018 has no clock-gating cell, and a gate of a latch and an AND is not one a timing tool
  // checks, so the unit is not gated.
  logic combine_started;
  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) combine_started <= 1'b0;
    else combine_started <= combine_start;
  end
  /* verilator lint_off PINCONNECTEMPTY */
  combine_unit #(
      .MAX_LINE(2 * MAX_WINDOW + 1)
  ) combine (
      .ap_clk,
      .ap_rst_n,
      .ap_start(combine_started),
      .ap_done(combine_done),
      .ap_idle(combine_idle),
      .ap_ready(),
      // transposed: the stream's rows are the windows' columns
      .src_x_first(window_y_first[combine_region]),
      .src_x_count(window_y_count[combine_region]),
      .src_y_first(window_x_first[combine_region]),
      .src_y_count(window_x_count[combine_region]),
      .dst_x_first(window_y_first[combine_front]),
      .dst_x_count(window_y_count[combine_front]),
      .dst_y_first(window_x_first[combine_front]),
      .dst_y_count(window_x_count[combine_front]),
      .shift_x(window_shift_y[combine_region]),
      .shift_y(window_shift_x[combine_region]),
      .behind_TDATA,
      .behind_TVALID,
      .behind_TREADY,
      .front_TDATA,
      .front_TVALID,
      .front_TREADY,
      .combined_TDATA,
      .combined_TVALID,
      .combined_TREADY
  );
  /* verilator lint_on PINCONNECTEMPTY */

  for (genvar p = 0; p < P; p++) begin : g_pe
    localparam int Left = (p + P - 1) % P, Right = (p + 1) % P;
    logic [15:0] left_data, right_data;
    logic left_valid, left_ready, right_valid, right_ready;
    logic [Gradient-1:0] rgrad_data;
    logic rgrad_valid, rgrad_ready;
    logic [63:0] left_words, right_words, gradient_words;
    // x - 1 from the left neighbour, x + 1 and its gradients from the right one.
    link_port #(.WIDTH(16), .INSERT_FIRST(p == 0)) left_link (
        .ap_clk,
        .ap_rst_n,
        .sender_columns(columns_of(Left)),
        .columns(columns_of(p)),
        .in_TDATA(voxel[16*Left+:16]),
        .in_TVALID(to_right_valid[Left]),
        .in_TREADY(to_right_ready[Left]),
        .out_TDATA(left_data),
        .out_TVALID(left_valid),
        .out_TREADY(left_ready),
        .words(left_words)
    );
    link_port #(.WIDTH(16), .DROP_FIRST(p == P - 1)) right_link (
        .ap_clk,
        .ap_rst_n,
        .sender_columns(columns_of(Right)),
        .columns(columns_of(p)),
        .in_TDATA(voxel[16*Right+:16]),
        .in_TVALID(to_left_valid[Right]),
        .in_TREADY(to_left_ready[Right]),
        .out_TDATA(right_data),
        .out_TVALID(right_valid),
        .out_TREADY(right_ready),
        .words(right_words)
    );
    link_port #(.WIDTH(Gradient), .DROP_FIRST(p == P - 1)) gradient_link (
        .ap_clk,
        .ap_rst_n,
        .sender_columns(columns_of(Right)),
        .columns(columns_of(p)),
        .in_TDATA(gradient[Right]),
        .in_TVALID(gradient_valid[Right]),
        .in_TREADY(gradient_ready[Right]),
        .out_TDATA(rgrad_data),
        .out_TVALID(rgrad_valid),
        .out_TREADY(rgrad_ready),
        .words(gradient_words)
    );
    assign link_words[64*p+:64] = left_words + right_words + gradient_words;
    pe #(
        .P(P),
        .MAX_COLUMNS(MAX_COLUMNS),
        .MAX_ROWS(MAX_ROWS),
        .MAX_RAYS(MAX_RAYS),
        .MAX_WINDOW(MAX_WINDOW),
        .MAX_REGIONS(MAX_REGIONS)
    ) element (
        .ap_clk,
        .ap_rst_n,
        .id(8'(p)),
        .ap_start,
        .ap_idle(pe_idle[p]),
        .nx(nx_q),
        .ny(ny_q),
        .columns(columns_of(p)),
        .slices(slices_q),
        .descending(descending_q),
        .phong(phong_q),
        .light_x(light_x_q),
        .light_y(light_y_q),
        .light_z(light_z_q),
        .anisotropy_x(anisotropy_x_q),
        .anisotropy_y(anisotropy_y_q),
        .anisotropy_z(anisotropy_z_q),
        .fade_reciprocal(fade_reciprocal_q),
        .front_to_back(front_to_back_q),
        .termination_opacity(termination_opacity_q),
        .table_we,
        .table_select,
        .table_address,
        .table_data,
        .regions(regions_q),
        .region_we,
        .region_address,
        .region_field,
        .region_data,
        .slices_allowed(slices_allowed_q),
        .ready(pe_ready[p]),
        .go(&pe_ready),
        .window_TDATA,
        .window_TVALID(window_TVALID && window_TREADY),
        .window_TREADY(window_ready[p]),
        .own_TDATA(voxel[16*p+:16]),
        .own_TVALID(own_valid[p]),
        .own_TREADY(own_ready[p]),
        .left_TDATA(left_data),
        .left_TVALID(left_valid),
        .left_TREADY(left_ready),
        .right_TDATA(right_data),
        .right_TVALID(right_valid),
        .right_TREADY(right_ready),
        .right_gradients_TDATA(rgrad_data),
        .right_gradients_TVALID(rgrad_valid),
        .right_gradients_TREADY(rgrad_ready),
        .gradients_TDATA(gradient[p]),
        .gradients_TVALID(gradient_valid[p]),
        .gradients_TREADY(gradient_ready[p]),
        .buffer_select(buffer_select_q),
        .buffer_we(buffer_we_q[p]),
        .buffer_address(buffer_address_q[RA*p+:RA]),
        .buffer_wdata(buffer_wdata_q[Word*p+:Word]),
        .buffer_rdata(buffer_rdata[Word*p+:Word]),
        .slices_done(slices_done[32*p+:32]),
        .to_left_TDATA(to_left[p]),
        .to_left_TVALID(to_left_valid_m[p]),
        .to_left_TREADY(to_left_ready_m[p]),
        .to_right_TDATA(to_right[p]),
        .to_right_TVALID(to_right_valid_m[p]),
        .to_right_TREADY(to_right_ready_m[p]),
        // the left neighbour's rightward columns, the right neighbour's leftward ones
        .from_left_TDATA(p == 1 ? forced_right : to_right[Left]),
        .from_left_TVALID(to_right_valid_m[Left]),
        .from_left_TREADY(to_right_ready_m[Left]),
        .from_right_TDATA(to_left[Right]),
        .from_right_TVALID(to_left_valid_m[Right]),
        .from_right_TREADY(to_left_ready_m[Right]),
        .far_migrations(far_migrations[32*p+:32])
    );
  end
endmodule
