// Sampler: loads a slice into a slice buffer of four banks by (y parity, x parity), then
// answers `count` requests with the bilinear sample of the four voxels around each position,
// as hw::sampler: index = position >> WEIGHT_BITS (the last voxel interpolates from its left
// neighbour at full weight), (sum of v * wx * wy + half) >> 2 * WEIGHT_BITS. Every footprint
// reads one voxel from each bank, so a request enters every clock. Scalars are plain ports and
// the block handshake is ap_ctrl_hs, as Vitis makes them for ap_none scalars.
// requests_TDATA: x position (low 32 bits) and y position, both in 2^-WEIGHT_BITS voxels.
module sampler #(
    parameter int MAX_SIDE = 256
) (
    input  logic        ap_clk,
    input  logic        ap_rst_n,
    input  logic        ap_start,
    output logic        ap_done,
    output logic        ap_idle,
    output logic        ap_ready,
    input  logic [31:0] nx,
    input  logic [31:0] ny,
    input  logic [31:0] count,
    input  logic [15:0] voxels_TDATA,
    input  logic        voxels_TVALID,
    output logic        voxels_TREADY,
    input  logic [63:0] requests_TDATA,
    input  logic        requests_TVALID,
    output logic        requests_TREADY,
    output logic [15:0] samples_TDATA,
    output logic        samples_TVALID,
    input  logic        samples_TREADY
);
  localparam int V = 16;  // voxel words as volume memory holds them (VOXEL_BITS used)
  localparam int W = erp_formats_pkg::WEIGHT_BITS;
  localparam int Half = MAX_SIDE / 2;
  localparam int BankWords = Half * Half;
  localparam int AW = $clog2(BankWords);

  typedef enum logic [1:0] {
    Idle,
    Load,
    Run
  } state_t;
  state_t state;
  logic [31:0] load_x, load_y, issued, delivered;

  // The four banks: written while loading, read once per request.
  logic [V-1:0] bank[4][BankWords];
  logic [V-1:0] rdata[4];

  logic advance;
  assign advance = !samples_TVALID || samples_TREADY;
  assign voxels_TREADY = state == Load;
  assign requests_TREADY = state == Run && issued != count && advance;
  assign ap_idle = state == Idle;

  // Functions assign their result to their name (no `return`): Yosys reads them too.
  function automatic logic [AW-1:0] address(input logic [31:0] x, input logic [31:0] y);
    /* verilator lint_off UNUSEDSIGNAL */  // the bank address is the low AW bits
    logic [31:0] word;
    /* verilator lint_on UNUSEDSIGNAL */
    word = (y >> 1) * 32'(Half) + (x >> 1);
    address = word[AW-1:0];
  endfunction

  // Stage 0: the footprint of a request, one address per bank.
  logic [31:0] ix, iy;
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
  logic [AW-1:0] raddr[4];
  always_comb begin
    for (int b = 0; b < 4; b++) begin
      // Bank b holds (y parity, x parity) = (b[1], b[0]); the footprint has one voxel of each.
      logic [31:0] x, y;
      x = ix + 32'((ix[0] != b[0]) ? 1 : 0);
      y = iy + 32'((iy[0] != b[1]) ? 1 : 0);
      raddr[b] = address(x, y);
    end
  end

  logic s1_valid;
  logic [1:0] s1_parity;
  logic [W:0] s1_wx, s1_wy;
  always_ff @(posedge ap_clk) begin
    if (state == Load && voxels_TVALID) begin
      for (int b = 0; b < 4; b++) begin
        if (2'(b) == {load_y[0], load_x[0]}) bank[b][address(load_x, load_y)] <= voxels_TDATA;
      end
    end
    if (advance) begin
      for (int b = 0; b < 4; b++) rdata[b] <= bank[b][raddr[b]];
    end
  end

  // Stage 1: route the banks to the footprint's corners; the filter takes two more stages.
  logic [V-1:0] v00, v10, v01, v11;
  always_comb begin
    v00 = rdata[s1_parity];
    v10 = rdata[{s1_parity[1], ~s1_parity[0]}];
    v01 = rdata[{~s1_parity[1], s1_parity[0]}];
    v11 = rdata[{~s1_parity[1], ~s1_parity[0]}];
  end
  bilinear filter (
      .ap_clk,
      .ap_rst_n,
      .advance,
      .in_valid(s1_valid),
      .v00,
      .v10,
      .v01,
      .v11,
      .wx(s1_wx),
      .wy(s1_wy),
      .out_valid(samples_TVALID),
      .sample(samples_TDATA)
  );

  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) begin
      state <= Idle;
      s1_valid <= 1'b0;
      ap_done <= 1'b0;
      ap_ready <= 1'b0;
    end else begin
      ap_done <= 1'b0;
      ap_ready <= 1'b0;
      case (state)
        Idle:
        if (ap_start) begin
          state <= Load;
          load_x <= 0;
          load_y <= 0;
          issued <= 0;
          delivered <= 0;
        end
        Load:
        if (voxels_TVALID) begin
          if (load_x == nx - 1) begin
            load_x <= 0;
            load_y <= load_y + 1;
            if (load_y == ny - 1) state <= Run;
          end else begin
            load_x <= load_x + 1;
          end
        end
        Run: begin
          if (requests_TVALID && requests_TREADY) issued <= issued + 1;
          if (samples_TVALID && samples_TREADY) delivered <= delivered + 1;
          if (delivered == count || (delivered + 1 == count && samples_TVALID && samples_TREADY)) begin
            state <= Idle;
            ap_done <= 1'b1;
            ap_ready <= 1'b1;
          end
        end
        default: state <= Idle;
      endcase
      if (advance) begin
        s1_valid <= requests_TVALID && requests_TREADY;
        s1_parity <= {iy[0], ix[0]};
        s1_wx <= wx;
        s1_wy <= wy;
      end
    end
  end
endmodule
