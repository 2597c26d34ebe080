// Combine unit, the end of a front-to-back frame, as hw::combine_unit: the merge unit resamples
// the back part (behind) into the front region's window, and the compositor puts each ray of
// the front part (front) over its merged ray: combined = front + (1 - front.a) * merged. The
// two streams join into one compositor beat when both have a ray. Started by ap_ctrl_hs per
// region boundary; ap_done once the last combined ray has left. behind_TDATA, front_TDATA,
// combined_TDATA: r, g, b, a of ACCUM_BITS, r in the low bits.
module combine_unit #(
    parameter int MAX_LINE = 2048
) (
    input  logic                                     ap_clk,
    input  logic                                     ap_rst_n,
    input  logic                                     ap_start,
    output logic                                     ap_done,
    output logic                                     ap_idle,
    output logic                                     ap_ready,
    input  logic signed [31:0]                       src_x_first,
    input  logic signed [31:0]                       src_x_count,
    input  logic signed [31:0]                       src_y_first,
    input  logic signed [31:0]                       src_y_count,
    input  logic signed [31:0]                       dst_x_first,
    input  logic signed [31:0]                       dst_x_count,
    input  logic signed [31:0]                       dst_y_first,
    input  logic signed [31:0]                       dst_y_count,
    input  logic signed [31:0]                       shift_x,
    input  logic signed [31:0]                       shift_y,
    input  logic [4*erp_formats_pkg::ACCUM_BITS-1:0] behind_TDATA,
    input  logic                                     behind_TVALID,
    output logic                                     behind_TREADY,
    input  logic [4*erp_formats_pkg::ACCUM_BITS-1:0] front_TDATA,
    input  logic                                     front_TVALID,
    output logic                                     front_TREADY,
    output logic [4*erp_formats_pkg::ACCUM_BITS-1:0] combined_TDATA,
    output logic                                     combined_TVALID,
    input  logic                                     combined_TREADY
);
  localparam int R = 4 * erp_formats_pkg::ACCUM_BITS;

  logic [R-1:0] merged_data;
  logic merged_valid, merged_ready, merge_done, merge_idle, beat_ready;
  merge_unit #(
      .MAX_LINE(MAX_LINE)
  ) merge (
      .ap_clk,
      .ap_rst_n,
      .ap_start,
      .ap_done(merge_done),
      .ap_idle(merge_idle),
      .ap_ready,
      .src_x_first,
      .src_x_count,
      .src_y_first,
      .src_y_count,
      .dst_x_first,
      .dst_x_count,
      .dst_y_first,
      .dst_y_count,
      .shift_x,
      .shift_y,
      .source_TDATA(behind_TDATA),
      .source_TVALID(behind_TVALID),
      .source_TREADY(behind_TREADY),
      .merged_TDATA(merged_data),
      .merged_TVALID(merged_valid),
      .merged_TREADY(merged_ready)
  );

  // The join: a beat when both a merged ray and a front ray are there.
  logic beat_valid;
  assign beat_valid = merged_valid && front_TVALID;
  assign merged_ready = beat_ready && front_TVALID;
  assign front_TREADY = beat_ready && merged_valid;
  compositor over (
      .ap_clk,
      .ap_rst_n,
      .beats_TDATA ({merged_data, front_TDATA}),  // sample (the front part), then partial
      .beats_TVALID(beat_valid),
      .beats_TREADY(beat_ready),
      .rays_TDATA  (combined_TDATA),
      .rays_TVALID (combined_TVALID),
      .rays_TREADY (combined_TREADY)
  );

  // Done when the merge has finished and the compositor holds no beat.
  logic [1:0] in_compositor;
  logic merge_finished;
  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) begin
      in_compositor <= '0;
      merge_finished <= 1'b0;
      ap_done <= 1'b0;
    end else begin
      in_compositor <= in_compositor + 2'(beat_valid && beat_ready) -
                       2'(combined_TVALID && combined_TREADY);
      ap_done <= 1'b0;
      if (merge_done) merge_finished <= 1'b1;
      if ((merge_finished || merge_done) && (in_compositor == 0 ||
          (in_compositor == 1 && combined_TVALID && combined_TREADY)) &&
          !(beat_valid && beat_ready)) begin
        merge_finished <= 1'b0;
        ap_done <= 1'b1;
      end
    end
  end
  // Not idle from the merge's ap_done until this unit's: the compositor may still hold beats.
  assign ap_idle = merge_idle && !merge_done && !merge_finished;
endmodule
