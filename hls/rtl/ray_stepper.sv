// Ray stepper: every ray position of `slices` slices of one axis, by incremental addition from
// the region's registers, as hw::ray_stepper: per ray position += spacing, per slice
// first_position += position_step and spacing += spacing_step, all in Q(POSITION_FRAC_BITS);
// each position leaves rounded to the weight grid with its in-volume flag. One position per
// clock; the stepper holds while the output waits. Scalars are plain ports, ap_ctrl_hs.
// positions_TDATA: weighted position (bits 31:0, clamped to +-2^30), in_volume (bit 32).
module ray_stepper (
    input  logic               ap_clk,
    input  logic               ap_rst_n,
    input  logic               ap_start,
    output logic               ap_done,
    output logic               ap_idle,
    output logic               ap_ready,
    input  logic signed [63:0] first_position,
    input  logic signed [63:0] first_spacing,
    input  logic signed [63:0] position_step,
    input  logic signed [63:0] spacing_step,
    input  logic        [31:0] rays,
    input  logic        [31:0] voxels,
    input  logic        [31:0] slices,
    output logic        [39:0] positions_TDATA,
    output logic               positions_TVALID,
    input  logic               positions_TREADY
);
  localparam int P = erp_formats_pkg::POSITION_FRAC_BITS;
  localparam int W = erp_formats_pkg::WEIGHT_BITS;
  localparam int Shift = P - W;
  localparam logic signed [63:0] Bias = 64'sd1 <<< (Shift - 1);
  localparam logic signed [63:0] Limit = 64'sd1 <<< 30;

  logic running;
  logic [31:0] slice, ray;
  logic signed [63:0] slice_start, spacing, position;
  logic advance;
  assign advance = !positions_TVALID || positions_TREADY;
  assign ap_idle = !running && !positions_TVALID;

  // Round to the weight grid, test against the volume, clamp for the 32-bit port.
  logic signed [63:0] weighted, last;
  logic signed [31:0] clamped;
  always_comb begin
    weighted = (position + Bias) >>> Shift;
    last = $signed({32'd0, voxels - 32'd1}) <<< W;
    clamped = weighted < -Limit ? -(32'sd1 <<< 30) : (weighted > Limit ? (32'sd1 <<< 30) : weighted[31:0]);
  end

  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) begin
      running <= 1'b0;
      positions_TVALID <= 1'b0;
      ap_done <= 1'b0;
      ap_ready <= 1'b0;
    end else begin
      ap_done <= 1'b0;
      ap_ready <= 1'b0;
      if (!running && ap_start && slices != 0 && rays != 0) begin
        running <= 1'b1;
        slice <= 0;
        ray <= 0;
        slice_start <= first_position;
        spacing <= first_spacing;
        position <= first_position;
      end else if (!running && ap_start) begin
        ap_done <= 1'b1;  // nothing to step
        ap_ready <= 1'b1;
      end
      if (advance) begin
        positions_TVALID <= running;
        if (running) begin
          positions_TDATA <= {7'd0, weighted >= 0 && weighted <= last, clamped};
          if (ray + 1 == rays) begin
            ray <= 0;
            slice <= slice + 1;
            slice_start <= slice_start + position_step;
            spacing <= spacing + spacing_step;
            position <= slice_start + position_step;
            if (slice + 1 == slices) begin
              running <= 1'b0;
              ap_done <= 1'b1;
              ap_ready <= 1'b1;
            end
          end else begin
            ray <= ray + 1;
            position <= position + spacing;
          end
        end
      end
    end
  end
endmodule
