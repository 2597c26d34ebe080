// Split unit, the resampler's front-to-back path, as hw::split_unit: the front region's rays
// come in row by row (source), the back region's split rays go out row by row (split). Split
// ray k of an axis has parents floor(t / 2) and ceil(t / 2), t = first + k + shift. For every
// source row p of the union of the parent grid and the source window, the unit first loads
// the row (a source ray where the walk is inside the source window, an empty ray elsewhere)
// into the line buffer of p's parity, then sends the split rows t = 2p - 1 and t = 2p that lie
// in the back window, one ray per clock: (sum of the four parents + 2) >> 2, saturated. Each
// line buffer has two read ports. Started by ap_ctrl_hs per region boundary; ap_done once the
// last split ray has left. source_TDATA, split_TDATA: r, g, b, a of ACCUM_BITS, r low.
module split_unit #(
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
    output logic [4*erp_formats_pkg::ACCUM_BITS-1:0] split_TDATA,
    output logic                                     split_TVALID,
    input  logic                                     split_TREADY
);
  localparam int F = erp_formats_pkg::ACCUM_BITS;
  localparam int R = 4 * F;  // one ray
  localparam int LW = $clog2(MAX_LINE);
  localparam logic [F+2:0] Max = {3'b000, {F{1'b1}}};

  typedef enum logic [1:0] {
    Idle,
    Load,
    Emit,
    Drain
  } state_t;
  state_t state;
  assign ap_idle = state == Idle;

  // Registered at the start: the parent grid [q0, q1] x [p0 .. p1] (rows through ty0, ty1),
  // the source window, the walk's columns [u_begin, u_end] and last row p_end.
  logic signed [31:0] tx0, ty0, ty1, q0, q1, sx0, sx1, sy0, sy1, u_begin, u_end, p_end, kx_last;
  logic signed [31:0] u, p, t, kx;

  logic [R-1:0] line0[MAX_LINE], line1[MAX_LINE];  // source rows of even and odd p

  logic in_source, load_step, row_in_window, advance;
  logic [R-1:0] value;
  always_comb begin
    in_source = u >= sx0 && u <= sx1 && p >= sy0 && p <= sy1;
    value = in_source ? source_TDATA : '0;
    load_step = state == Load && (!in_source || source_TVALID);
    row_in_window = t >= ty0 && t <= ty1 && kx_last >= 0;
    advance = !split_TVALID || split_TREADY;
  end
  assign source_TREADY = state == Load && in_source;

  /* verilator lint_off UNUSEDSIGNAL */  // lower and right: only the parity and address bits
  logic signed [31:0] upper, lower, tx, left, right;
  /* verilator lint_on UNUSEDSIGNAL */
  logic [R-1:0] tap[4];
  always_comb begin
    upper = t >>> 1;
    lower = upper + 32'(t[0]);
    tx = tx0 + kx;
    left = (tx >>> 1) - q0;
    right = left + 32'(tx[0]);
    tap[0] = upper[0] ? line1[left[LW-1:0]] : line0[left[LW-1:0]];
    tap[1] = upper[0] ? line1[right[LW-1:0]] : line0[right[LW-1:0]];
    tap[2] = lower[0] ? line1[left[LW-1:0]] : line0[left[LW-1:0]];
    tap[3] = lower[0] ? line1[right[LW-1:0]] : line0[right[LW-1:0]];
  end
  logic [F-1:0] mean[4];
  always_comb begin
    for (int c = 0; c < 4; c++) begin
      logic [F+2:0] sum;
      sum = (F + 3)'(tap[0][c*F+:F]) + (F + 3)'(tap[1][c*F+:F]) +
            (F + 3)'(tap[2][c*F+:F]) + (F + 3)'(tap[3][c*F+:F]) + (F + 3)'(2);
      sum = sum >> 2;
      mean[c] = sum > Max ? Max[F-1:0] : sum[F-1:0];
    end
  end

  /* verilator lint_off UNUSEDSIGNAL */  // the low LW bits address the line buffer
  logic signed [31:0] q_load;
  /* verilator lint_on UNUSEDSIGNAL */
  assign q_load = u - q0;
  always_ff @(posedge ap_clk) begin
    if (load_step && u >= q0 && u <= q1) begin
      if (p[0]) line1[q_load[LW-1:0]] <= value;
      else line0[q_load[LW-1:0]] <= value;
    end
  end

  // In Emit: the current split row ends this clock (skipped, or its last ray sent); then the
  // next row of this source row follows, or the next source row, or the end.
  logic leave_row;
  assign leave_row = state == Emit && (!row_in_window || (advance && kx == kx_last));

  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) begin
      state <= Idle;
      split_TVALID <= 1'b0;
      ap_done <= 1'b0;
      ap_ready <= 1'b0;
    end else begin
      ap_done <= 1'b0;
      ap_ready <= 1'b0;
      if (advance) split_TVALID <= 1'b0;
      case (state)
        Idle:
        if (ap_start) begin
          logic signed [31:0] a0, a1, b0, b1, c1, d1, e0, e1, f0, f1;
          a0 = dst_x_first + shift_x;
          a1 = a0 + dst_x_count - 1;
          b0 = dst_y_first + shift_y;
          b1 = b0 + dst_y_count - 1;
          e0 = a0 >>> 1;
          e1 = (a1 >>> 1) + $signed({31'b0, a1[0]});  // a signed sum: >>> stays arithmetic
          f0 = b0 >>> 1;
          f1 = (b1 >>> 1) + $signed({31'b0, b1[0]});
          c1 = src_x_first + src_x_count - 1;
          d1 = src_y_first + src_y_count - 1;
          tx0 <= a0;
          ty0 <= b0;
          ty1 <= b1;
          q0 <= e0;
          q1 <= e1;
          sx0 <= src_x_first;
          sx1 <= c1;
          sy0 <= src_y_first;
          sy1 <= d1;
          u_begin <= e0 < src_x_first ? e0 : src_x_first;
          u_end <= e1 > c1 ? e1 : c1;
          u <= e0 < src_x_first ? e0 : src_x_first;
          p <= f0 < src_y_first ? f0 : src_y_first;
          p_end <= f1 > d1 ? f1 : d1;
          kx_last <= dst_x_count - 1;
          state <= Load;
        end
        Load:
        if (load_step) begin
          if (u == u_end) begin
            state <= Emit;
            t <= 2 * p - 1;
            kx <= 0;
          end else begin
            u <= u + 1;
          end
        end
        Emit: begin
          if (row_in_window && advance) begin
            split_TVALID <= 1'b1;
            for (int c = 0; c < 4; c++) split_TDATA[c*F+:F] <= mean[c];
            kx <= kx + 1;
          end
          if (leave_row) begin
            kx <= 0;
            if (t != 2 * p) begin
              t <= t + 1;
            end else if (p == p_end) begin
              state <= Drain;
            end else begin
              p <= p + 1;
              u <= u_begin;
              state <= Load;
            end
          end
        end
        Drain:
        if (!split_TVALID || split_TREADY) begin
          state <= Idle;
          ap_done <= 1'b1;
          ap_ready <= 1'b1;
        end
        default: state <= Idle;
      endcase
    end
  end
endmodule
