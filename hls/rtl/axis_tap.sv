// One axis of a bilinear footprint, as hw::axis_tap: the voxel index below the position and the
// weight of the one above, in 2^-WEIGHT_BITS; the last voxel interpolates from its left
// neighbour at full weight. Combinational; the sampler and the PE's banks share it.
module axis_tap (
    input  logic [31:0]                           position,  // weighted, in volume
    input  logic [31:0]                           voxels,
    output logic [31:0]                           index,
    output logic [erp_formats_pkg::WEIGHT_BITS:0] weight
);
  localparam int W = erp_formats_pkg::WEIGHT_BITS;
  always_comb begin
    index = position >> W;
    weight = {1'b0, position[W-1:0]};
    if (index >= voxels - 1) begin
      index = voxels - 2;
      weight = {1'b1, {W{1'b0}}};
    end
  end
endmodule
