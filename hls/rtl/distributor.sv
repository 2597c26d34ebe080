// The distributor: the slice path's beats of P voxels (x = b * P .. b * P + P - 1 of a row, as
// the slice fetcher reads them out of DRAM) split by column, voxel x to PE x mod P. Each voxel
// goes to three places at once: its PE's column banks, and over the ring to the neighbours
// either side (the left neighbour's x + 1, the right neighbour's x - 1; the latter only with
// Phong, for the stencil). A beat leaves once every place has taken its voxel; each place takes
// it on its own handshake. Lanes past the row's end carry nothing.
module distributor #(
    parameter int P = 1
) (
    input  logic          ap_clk,
    input  logic          ap_rst_n,
    input  logic [31:0]   nx,
    input  logic          phong,
    input  logic [16*P-1:0] slice_TDATA,
    input  logic          slice_TVALID,
    output logic          slice_TREADY,
    output logic [16*P-1:0] voxel_TDATA,  // lane p: the voxel of PE p, to all three places
    output logic [P-1:0]  own_TVALID,
    input  logic [P-1:0]  own_TREADY,
    output logic [P-1:0]  to_left_TVALID,
    input  logic [P-1:0]  to_left_TREADY,
    output logic [P-1:0]  to_right_TVALID,
    input  logic [P-1:0]  to_right_TREADY
);
  logic [31:0] first_x;  // x of the beat's lane 0
  logic [P-1:0] lane, own_taken, left_taken, right_taken;
  logic [P-1:0] own_done, left_done, right_done;
  // Separate assignments: no valid depends on a ready.
  for (genvar p = 0; p < P; p++) begin : g_lane
    assign lane[p] = first_x + 32'(p) < nx;
  end
  assign own_TVALID = {P{slice_TVALID}} & lane & ~own_taken;
  assign to_left_TVALID = {P{slice_TVALID}} & lane & ~left_taken;
  assign to_right_TVALID = {P{slice_TVALID && phong}} & lane & ~right_taken;
  assign own_done = ~lane | own_taken | own_TREADY;
  assign left_done = ~lane | left_taken | to_left_TREADY;
  assign right_done = ~lane | ~{P{phong}} | right_taken | to_right_TREADY;
  assign slice_TREADY = &{own_done, left_done, right_done};
  assign voxel_TDATA = slice_TDATA;
  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) begin
      first_x <= 0;
      own_taken <= '0;
      left_taken <= '0;
      right_taken <= '0;
    end else if (slice_TVALID && slice_TREADY) begin
      own_taken <= '0;
      left_taken <= '0;
      right_taken <= '0;
      first_x <= first_x + 32'(P) >= nx ? 32'd0 : first_x + 32'(P);
    end else begin
      own_taken <= own_taken | (own_TVALID & own_TREADY);
      left_taken <= left_taken | (to_left_TVALID & to_left_TREADY);
      right_taken <= right_taken | (to_right_TVALID & to_right_TREADY);
    end
  end
endmodule
