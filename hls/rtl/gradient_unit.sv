// Gradient unit: the central differences of one voxel, as hw::central_differences. For each
// axis, after - before, doubled where the axis is at a border (the neighbour there is the
// voxel itself), so every component is an exact integer. One pipeline stage, one beat per
// clock; the stage holds when the output is not accepted.
// neighbours_TDATA: before x, y, z, after x, y, z (VOXEL_BITS each, x in the low bits), then
// the border flags of x, y, z. gradients_TDATA: gx, gy, gz, 32-bit two's complement each.
module gradient_unit (
    input  logic                                     ap_clk,
    input  logic                                     ap_rst_n,
    input  logic [6*erp_formats_pkg::VOXEL_BITS+2:0] neighbours_TDATA,
    input  logic                                     neighbours_TVALID,
    output logic                                     neighbours_TREADY,
    output logic [95:0]                              gradients_TDATA,
    output logic                                     gradients_TVALID,
    input  logic                                     gradients_TREADY
);
  localparam int V = erp_formats_pkg::VOXEL_BITS;

  logic advance;
  assign advance = !gradients_TVALID || gradients_TREADY;
  assign neighbours_TREADY = advance;

  logic signed [31:0] component[3];
  always_comb begin
    for (int a = 0; a < 3; a++) begin
      logic signed [31:0] difference;
      difference = $signed({{(32 - V) {1'b0}}, neighbours_TDATA[(3+a)*V+:V]}) -
                   $signed({{(32 - V) {1'b0}}, neighbours_TDATA[a*V+:V]});
      component[a] = neighbours_TDATA[6*V+a] ? difference <<< 1 : difference;
    end
  end
  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) begin
      gradients_TVALID <= 1'b0;
    end else if (advance) begin
      gradients_TVALID <= neighbours_TVALID;
      for (int a = 0; a < 3; a++) gradients_TDATA[32*a+:32] <= component[a];
    end
  end
endmodule
