// The slice store's RTL and its Yosys netlist side by side on the same inputs, for
// slice_store_lockstep.cpp: every ready and valid, and the data under a valid, side by side.
module slice_store_top #(
    parameter int P = 1,
    parameter int ID = 0,
    parameter int MAX_COLUMNS = 8,
    parameter int MAX_ROWS = 8,
    localparam int G = erp_formats_pkg::VOXEL_BITS + 2
) (
    input  logic           clk,
    input  logic           rst_n,
    input  logic           phong,
    input  logic           descending,
    input  logic [31:0]    nx,
    input  logic [31:0]    ny,
    input  logic [31:0]    columns,
    input  logic [31:0]    slices,
    input  logic [31:0]    window_data,
    input  logic           window_valid,
    input  logic [15:0]    own_data,
    input  logic [15:0]    left_data,
    input  logic [15:0]    right_data,
    input  logic           own_valid,
    input  logic           left_valid,
    input  logic           right_valid,
    input  logic [3*G-1:0] right_gradients_data,
    input  logic           right_gradients_valid,
    input  logic           gradients_ready,
    input  logic [64:0]    requests_data,
    input  logic           requests_valid,
    input  logic           samples_ready,
    output logic [161:0]   rtl,
    output logic [161:0]   netlist
);
  logic [3*G-1:0] gradients[2];
  logic [111:0] samples[2];
  logic [7:0] handshakes[2];
  // One port list for both sides: the same inputs, each side's own outputs.
`define SLICE_STORE_PORTS(side) \
      .ap_clk(clk), .ap_rst_n(rst_n), .id(8'(ID)), .nx, .ny, .columns, .slices, .descending, \
      .phong, .frame_start(1'b0), .window_TDATA(window_data), .window_TVALID(window_valid), \
      .window_TREADY(handshakes[side][7]), \
      .own_TDATA(own_data), .own_TVALID(own_valid), .own_TREADY(handshakes[side][0]), \
      .left_TDATA(left_data), .left_TVALID(left_valid), .left_TREADY(handshakes[side][1]), \
      .right_TDATA(right_data), .right_TVALID(right_valid), \
      .right_TREADY(handshakes[side][2]), .right_gradients_TDATA(right_gradients_data), \
      .right_gradients_TVALID(right_gradients_valid), \
      .right_gradients_TREADY(handshakes[side][3]), .gradients_TDATA(gradients[side]), \
      .gradients_TVALID(handshakes[side][4]), .gradients_TREADY(gradients_ready), \
      .requests_TDATA(requests_data), .requests_TVALID(requests_valid), \
      .requests_TREADY(handshakes[side][5]), .samples_TDATA(samples[side]), \
      .samples_TVALID(handshakes[side][6]), .samples_TREADY(samples_ready)
  slice_store #(
      .P(P),
      .MAX_COLUMNS(MAX_COLUMNS),
      .MAX_ROWS(MAX_ROWS)
  ) rtl_store (
      `SLICE_STORE_PORTS(0)
  );
  slice_store_netlist netlist_store (`SLICE_STORE_PORTS(1));
`undef SLICE_STORE_PORTS
  // {handshakes, gradient beat, sample beat}: data only under its valid.
  assign rtl = {handshakes[0], handshakes[0][4] ? gradients[0] : '0,
                handshakes[0][6] ? samples[0] : '0};
  assign netlist = {handshakes[1], handshakes[1][4] ? gradients[1] : '0,
                    handshakes[1][6] ? samples[1] : '0};
endmodule
