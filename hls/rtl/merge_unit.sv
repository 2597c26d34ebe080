// Merge unit, the resampler's back-to-front path, as hw::merge_unit: the back region's rays
// come in row by row (source), the front region's merged rays go out row by row (merged). It
// walks the union of the source window and the gathering grid (one ray either side of every
// window centre 2 * (first + j) - shift), reading a source ray wherever the walk is inside the
// source window and an empty ray elsewhere. Two line buffers hold the two grid rows above the
// walk and a 3x3 register the window; on every other grid column of every other grid row from
// the second, the window goes to the Bartlett filter (the resampler module), whose output is
// the merged stream. One grid step per clock, held while the source is not valid or the filter
// is not ready. Started by ap_ctrl_hs per region boundary; ap_done once the last merged ray
// has left. source_TDATA, merged_TDATA: r, g, b, a of ACCUM_BITS, r in the low bits.
module merge_unit #(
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
    input  logic [4*erp_formats_pkg::ACCUM_BITS-1:0] source_TDATA,
    input  logic                                     source_TVALID,
    output logic                                     source_TREADY,
    output logic [4*erp_formats_pkg::ACCUM_BITS-1:0] merged_TDATA,
    output logic                                     merged_TVALID,
    input  logic                                     merged_TREADY
);
  localparam int F = erp_formats_pkg::ACCUM_BITS;
  localparam int R = 4 * F;  // one ray
  localparam int LW = $clog2(MAX_LINE);

  typedef enum logic [1:0] {
    Idle,
    Walk,
    Drain
  } state_t;
  state_t state;
  assign ap_idle = state == Idle;

  // The walk's bounds, registered at the start: grid [u0, u1] x [v0, v1], source
  // [sx0, sx1] x [sy0, sy1], and their union [u_begin, u_end] x [v_begin, v_end].
  logic signed [31:0] u0, u1, v0, v1, sx0, sx1, sy0, sy1, u_begin, u_end, v_end;
  logic signed [31:0] u, v;
  logic [31:0] outstanding;  // windows in the filter

  logic [R-1:0] line_above[MAX_LINE], line_middle[MAX_LINE];
  logic [R-1:0] window[3][3];

  logic in_source, in_grid, emit, filter_ready, step, window_valid;
  logic signed [31:0] gu, gv;
  logic [R-1:0] value, column[3];
  always_comb begin
    in_source = u >= sx0 && u <= sx1 && v >= sy0 && v <= sy1;
    in_grid = u >= u0 && u <= u1 && v >= v0 && v <= v1;
    gu = u - u0;
    gv = v - v0;
    emit = in_grid && gu >= 2 && gv >= 2 && !gu[0] && !gv[0];
    value = in_source ? source_TDATA : '0;
    column[0] = line_above[gu[LW-1:0]];
    column[1] = line_middle[gu[LW-1:0]];
    column[2] = value;
    step = state == Walk && (!in_source || source_TVALID) && (!emit || filter_ready);
    window_valid = state == Walk && emit && (!in_source || source_TVALID);
  end
  assign source_TREADY = state == Walk && in_source && (!emit || filter_ready);

  // The window as it stands after this step: shifted left, the new column on the right (zero
  // outside the walk, where the filter does not take it, so that a simulator skips it there).
  logic [36*F-1:0] taps;
  always_comb begin
    taps = '0;
    if (state == Walk) begin
      for (int r = 0; r < 3; r++) begin
        taps[(3*r+0)*R+:R] = window[r][1];
        taps[(3*r+1)*R+:R] = window[r][2];
        taps[(3*r+2)*R+:R] = column[r];
      end
    end
  end

  always_ff @(posedge ap_clk) begin
    if (step && in_grid) begin
      line_above[gu[LW-1:0]] <= line_middle[gu[LW-1:0]];
      line_middle[gu[LW-1:0]] <= value;
      for (int r = 0; r < 3; r++) begin
        window[r][0] <= window[r][1];
        window[r][1] <= window[r][2];
        window[r][2] <= column[r];
      end
    end
  end

  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) begin
      state <= Idle;
      ap_done <= 1'b0;
      ap_ready <= 1'b0;
      outstanding <= '0;
    end else begin
      ap_done <= 1'b0;
      ap_ready <= 1'b0;
      outstanding <= outstanding + 32'(window_valid && filter_ready) -
                     32'(merged_TVALID && merged_TREADY);
      case (state)
        Idle:
        if (ap_start) begin
          logic signed [31:0] a0, a1, b0, b1, c1, d1;
          a0 = 2 * dst_x_first - shift_x - 1;
          a1 = a0 + 2 * dst_x_count;
          b0 = 2 * dst_y_first - shift_y - 1;
          b1 = b0 + 2 * dst_y_count;
          c1 = src_x_first + src_x_count - 1;
          d1 = src_y_first + src_y_count - 1;
          u0 <= a0;
          u1 <= a1;
          v0 <= b0;
          v1 <= b1;
          sx0 <= src_x_first;
          sx1 <= c1;
          sy0 <= src_y_first;
          sy1 <= d1;
          u_begin <= a0 < src_x_first ? a0 : src_x_first;
          u_end <= a1 > c1 ? a1 : c1;
          v_end <= b1 > d1 ? b1 : d1;
          u <= a0 < src_x_first ? a0 : src_x_first;
          v <= b0 < src_y_first ? b0 : src_y_first;
          state <= Walk;
        end
        Walk:
        if (step) begin
          if (u == u_end) begin
            u <= u_begin;
            v <= v + 1;
            if (v == v_end) state <= Drain;
          end else begin
            u <= u + 1;
          end
        end
        Drain:
        if (outstanding == 0 || (outstanding == 1 && merged_TVALID && merged_TREADY)) begin
          state <= Idle;
          ap_done <= 1'b1;
          ap_ready <= 1'b1;
        end
        default: state <= Idle;
      endcase
    end
  end

  resampler filter (
      .ap_clk,
      .ap_rst_n,
      .windows_TDATA (taps),
      .windows_TVALID(window_valid),
      .windows_TREADY(filter_ready),
      .rays_TDATA    (merged_TDATA),
      .rays_TVALID   (merged_TVALID),
      .rays_TREADY   (merged_TREADY)
  );
endmodule
