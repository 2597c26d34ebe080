// Shader/classifier, as hw::shade_sample: the RGBA table classifies the sample; with Phong, the
// interpolated gradient is scaled per axis, normalised exactly (even shift to fill 62 bits,
// a 32-step square root, then two restoring divisions: |N.L| and the shading strength), the
// reflectance table gives shade and highlight, and the colour leaves premultiplied in
// ACCUM_BITS. Fully pipelined, one sample per clock, the whole pipeline holding while the
// output waits. Tables load through a simple write port; scalars are plain ports.
// requests_TDATA: sample (bits 15:0), gradient x, y, z (32 bits each, signed) above it.
// colours_TDATA: r, g, b, a, ACCUM_BITS each.
module shader (
    input  logic                                     ap_clk,
    input  logic                                     ap_rst_n,
    // table write port: select 0 = RGBA entry {a, b, g, r} x 16 bits, 1 = reflectance
    // entry {highlight, shade} x 16 bits
    input  logic                                     table_we,
    input  logic                                     table_select,
    /* verilator lint_off UNUSEDSIGNAL */  // 16-bit ports; the widths use their low bits
    input  logic [15:0]                              table_address,
    input  logic [63:0]                              table_data,
    input  logic signed [31:0]                       light_x,
    input  logic signed [31:0]                       light_y,
    input  logic signed [31:0]                       light_z,
    input  logic signed [31:0]                       anisotropy_x,
    input  logic signed [31:0]                       anisotropy_y,
    input  logic signed [31:0]                       anisotropy_z,
    input  logic [63:0]                              fade_length,
    input  logic                                     phong,
    input  logic [111:0]                             requests_TDATA,
    /* verilator lint_on UNUSEDSIGNAL */
    input  logic                                     requests_TVALID,
    output logic                                     requests_TREADY,
    output logic [4*erp_formats_pkg::ACCUM_BITS-1:0] colours_TDATA,
    output logic                                     colours_TVALID,
    input  logic                                     colours_TREADY
);
  localparam int VB = erp_formats_pkg::VOXEL_BITS;
  localparam int N = erp_formats_pkg::NORMAL_BITS;
  localparam int R = erp_formats_pkg::REFLECTANCE_BITS;
  localparam int C = erp_formats_pkg::COLOUR_BITS;
  localparam int A = erp_formats_pkg::ALPHA_BITS;
  localparam int F = erp_formats_pkg::ACCUM_BITS;
  localparam int LightFrac = 14;
  localparam int AnisoFrac = 15;
  localparam int Roots = 32;     // square-root steps
  localparam int Quotient = N + 2;  // division steps (quotients below 2^(N+1))
  localparam logic [63:0] NMax = (64'd1 << N) - 64'd1;
  localparam logic [63:0] NOne = 64'd1 << N;

  logic advance;
  assign advance = !colours_TVALID || colours_TREADY;
  assign requests_TREADY = advance;

  // ---------------------------------------------------------------- tables
  logic [63:0] rgba_table[1 << VB];
  logic [15:0] reflect_shade[1 << N], reflect_highlight[1 << N];  // read at facing and at |N.L|
  always_ff @(posedge ap_clk) begin
    if (table_we && !table_select) rgba_table[table_address[VB-1:0]] <= table_data;
    if (table_we && table_select) begin
      reflect_shade[table_address[N-1:0]] <= table_data[15:0];
      reflect_highlight[table_address[N-1:0]] <= table_data[31:16];
    end
  end

  // ---------------------------------------------------------------- stage 1: scale, read entry
  function automatic logic signed [63:0] scale(input logic signed [31:0] g,
                                               input logic signed [31:0] k);
    logic signed [63:0] p;
    p = 64'(g) * 64'(k) + (64'sd1 <<< (AnisoFrac - 1));
    scale = p >>> AnisoFrac;
  endfunction
  logic s1_valid;
  logic [63:0] s1_entry;
  logic signed [63:0] s1_g[3];
  // Every valid bit of the pipeline is reset; the data beside it need not be. A stage's data
  // registers load only with a valid beat, so an idle stage holds still (less switching, and a
  // simulator skips it).
  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) begin
      s1_valid <= 1'b0;
    end else if (advance) begin
      s1_valid <= requests_TVALID;
    end
  end
  always_ff @(posedge ap_clk) begin
    if (advance && requests_TVALID) begin
      s1_entry <= rgba_table[requests_TDATA[VB-1:0]];
      s1_g[0] <= scale(requests_TDATA[47:16], anisotropy_x);
      s1_g[1] <= scale(requests_TDATA[79:48], anisotropy_y);
      s1_g[2] <= scale(requests_TDATA[111:80], anisotropy_z);
    end
  end

  // ---------------------------------------------------------------- stage 2: the products
  // (a stage of their own: multiplies and the sums behind them do not fit one clock)
  logic p2_valid;
  logic [63:0] p2_entry;
  logic signed [63:0] p2_square[3], p2_lit[3];
  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) p2_valid <= 1'b0;
    else if (advance) p2_valid <= s1_valid;
  end
  always_ff @(posedge ap_clk) begin
    if (advance && s1_valid) begin
      p2_entry <= s1_entry;
      p2_square[0] <= s1_g[0] * s1_g[0];
      p2_square[1] <= s1_g[1] * s1_g[1];
      p2_square[2] <= s1_g[2] * s1_g[2];
      p2_lit[0] <= s1_g[0] * 64'(light_x);
      p2_lit[1] <= s1_g[1] * 64'(light_y);
      p2_lit[2] <= s1_g[2] * 64'(light_z);
    end
  end

  // ---------------------------------------------------------------- stage 3: length^2 and N.L
  logic s2_valid;
  logic [63:0] s2_entry, s2_length2, s2_dot;
  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) s2_valid <= 1'b0;
    else if (advance) s2_valid <= p2_valid;
  end
  always_ff @(posedge ap_clk) begin
    if (advance && p2_valid) begin
      logic signed [63:0] dot;
      s2_entry <= p2_entry;
      s2_length2 <= 64'(p2_square[0]) + 64'(p2_square[1]) + 64'(p2_square[2]);
      dot = p2_lit[0] + p2_lit[1] + p2_lit[2];
      s2_dot <= dot < 0 ? 64'(-dot) : 64'(dot);
    end
  end

  // ---------------------------------------------------------------- stage 4: even normalising shift
  logic [6:0] top;
  always_comb begin
    top = 0;
    for (int i = 0; i < 64; i++) if (s2_length2[i]) top = 7'(i);
  end
  // The pipelines below keep one flat vector per field, bits [W*i +: W] the value after step i.
  // Flat, not arrays: Yosys 0.23 reads no packed 2-D arrays, and in an unpacked array the
  // simulator stages every element a clock writes through a delayed-assignment flag, which
  // cost the shader's Verilator model a third of its speed.
  logic [Roots:0] rs_valid, rs_zero;
  logic [64*(Roots+1)-1:0] rs_entry, rs_dot, rs_root;
  /* verilator lint_off UNUSEDSIGNAL */  // the remainder after the last step is not needed
  logic [64*(Roots+1)-1:0] rs_x;  // square-root remainder
  /* verilator lint_on UNUSEDSIGNAL */
  logic [6*(Roots+1)-1:0] rs_half_shift;
  always_ff @(posedge ap_clk) begin
    if (advance && s2_valid) begin
      logic [6:0] shift;
      shift = top < 61 ? ((7'd61 - top) & 7'b1111110) : 7'd0;
      rs_entry[0+:64] <= s2_entry;
      rs_zero[0] <= s2_length2 == 0;
      rs_half_shift[0+:6] <= 6'(shift >> 1);
      rs_dot[0+:64] <= s2_dot;
      rs_x[0+:64] <= s2_length2 << shift;
      rs_root[0+:64] <= 0;
    end
  end

  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) rs_valid <= '0;
    else if (advance) rs_valid <= {rs_valid[Roots-1:0], s2_valid};
  end

  // ---------------------------------------------------------------- 32 square-root steps
  for (genvar i = 0; i < Roots; i++) begin : g_root
    localparam logic [63:0] Bit = 64'd1 << (62 - 2 * i);
    always_ff @(posedge ap_clk) begin
      if (advance && rs_valid[i]) begin
        rs_entry[64*(i+1)+:64] <= rs_entry[64*i+:64];
        rs_zero[i+1] <= rs_zero[i];
        rs_half_shift[6*(i+1)+:6] <= rs_half_shift[6*i+:6];
        rs_dot[64*(i+1)+:64] <= rs_dot[64*i+:64];
        if (rs_x[64*i+:64] >= rs_root[64*i+:64] + Bit) begin
          rs_x[64*(i+1)+:64] <= rs_x[64*i+:64] - (rs_root[64*i+:64] + Bit);
          rs_root[64*(i+1)+:64] <= (rs_root[64*i+:64] >> 1) + Bit;
        end else begin
          rs_x[64*(i+1)+:64] <= rs_x[64*i+:64];
          rs_root[64*(i+1)+:64] <= rs_root[64*i+:64] >> 1;
        end
      end
    end
  end

  // ---------------------------------------------------------------- two restoring divisions
  // n: |N.L|, s: the shading strength (saturating at one): remainder, divisor, quotient each.
  // 64 bits, the golden model's arithmetic: its operands are formed modulo 2^64 as here. A step
  // compares the remainder shifted down with the divisor, never the divisor shifted up, so no
  // step needs more than the operands' 64 bits.
  logic [Quotient:0] ds_valid, ds_zero, ds_s_full;
  logic [64*(Quotient+1)-1:0] ds_entry;
  /* verilator lint_off UNUSEDSIGNAL */  // the last step's remainders and divisors are not needed
  logic [64*(Quotient+1)-1:0] ds_n_rem, ds_n_div, ds_s_rem;
  logic [64*(Quotient+1)-1:0] ds_s_div;
  /* verilator lint_on UNUSEDSIGNAL */
  logic [(N+2)*(Quotient+1)-1:0] ds_n_q, ds_s_q;
  // The shifts first, a stage of their own; then the operands.
  logic dp_valid, dp_zero;
  logic [63:0] dp_entry, dp_root;
  logic [63:0] dp_dot, dp_reference, dp_strength_num;
  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) dp_valid <= 1'b0;
    else if (advance) dp_valid <= rs_valid[Roots];
  end
  always_ff @(posedge ap_clk) begin
    if (advance && rs_valid[Roots]) begin
      logic [63:0] reference;
      reference = fade_length << rs_half_shift[6*Roots+:6];
      dp_entry <= rs_entry[64*Roots+:64];
      dp_zero <= rs_zero[Roots];
      dp_root <= rs_root[64*Roots+:64];
      dp_dot <= rs_dot[64*Roots+:64] << rs_half_shift[6*Roots+:6];
      dp_reference <= reference;
      dp_strength_num <= (rs_root[64*Roots+:64] << N) + (reference >> 1);
    end
  end
  always_ff @(posedge ap_clk) begin
    if (advance && dp_valid) begin
      logic [63:0] denominator;
      denominator = dp_root << LightFrac;
      ds_entry[0+:64] <= dp_entry;
      ds_zero[0] <= dp_zero;
      ds_n_rem[0+:64] <= dp_dot * NMax + (denominator >> 1);
      ds_n_div[0+:64] <= denominator;
      ds_n_q[0+:(N+2)] <= '0;
      ds_s_rem[0+:64] <= dp_strength_num;
      ds_s_div[0+:64] <= dp_reference;
      ds_s_q[0+:(N+2)] <= '0;
      ds_s_full[0] <= (dp_strength_num >> (N + 1)) >= dp_reference;
    end
  end
  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) ds_valid <= '0;
    else if (advance) ds_valid <= {ds_valid[Quotient-1:0], dp_valid};
  end
  for (genvar j = 0; j < Quotient; j++) begin : g_divide
    localparam int Bit = Quotient - 1 - j;
    always_ff @(posedge ap_clk) begin
      if (advance && ds_valid[j]) begin
        ds_entry[64*(j+1)+:64] <= ds_entry[64*j+:64];
        ds_zero[j+1] <= ds_zero[j];
        ds_s_full[j+1] <= ds_s_full[j];
        ds_n_div[64*(j+1)+:64] <= ds_n_div[64*j+:64];
        ds_s_div[64*(j+1)+:64] <= ds_s_div[64*j+:64];
        if ((ds_n_rem[64*j+:64] >> Bit) >= ds_n_div[64*j+:64]) begin
          ds_n_rem[64*(j+1)+:64] <= ds_n_rem[64*j+:64] - (ds_n_div[64*j+:64] << Bit);
          ds_n_q[(N+2)*(j+1)+:(N+2)] <= ds_n_q[(N+2)*j+:(N+2)] | ((N + 2)'(1) << Bit);
        end else begin
          ds_n_rem[64*(j+1)+:64] <= ds_n_rem[64*j+:64];
          ds_n_q[(N+2)*(j+1)+:(N+2)] <= ds_n_q[(N+2)*j+:(N+2)];
        end
        if (!ds_s_full[j] && (ds_s_rem[64*j+:64] >> Bit) >= ds_s_div[64*j+:64]) begin
          ds_s_rem[64*(j+1)+:64] <= ds_s_rem[64*j+:64] - (ds_s_div[64*j+:64] << Bit);
          ds_s_q[(N+2)*(j+1)+:(N+2)] <= ds_s_q[(N+2)*j+:(N+2)] | ((N + 2)'(1) << Bit);
        end else begin
          ds_s_rem[64*(j+1)+:64] <= ds_s_rem[64*j+:64];
          ds_s_q[(N+2)*(j+1)+:(N+2)] <= ds_s_q[(N+2)*j+:(N+2)];
        end
      end
    end
  end

  // ---------------------------------------------------------------- facing, table reads
  logic [N:0] ndotl, strength;
  always_comb begin
    logic [63:0] n, s;
    n = 64'(ds_n_q[(N+2)*Quotient+:(N+2)]);
    s = 64'(ds_s_q[(N+2)*Quotient+:(N+2)]);
    ndotl = ds_zero[Quotient] ? '0 : (n > NMax ? NMax[N:0] : n[N:0]);
    strength = ds_zero[Quotient] ? '0 : (ds_s_full[Quotient] || s > NOne ? NOne[N:0] : s[N:0]);
  end
  logic t_valid;
  logic [63:0] t_entry;
  logic [N:0] t_strength;
  logic [15:0] t_shade, t_highlight;
  // facing = ndotl + (1 - ndotl) * (1 - strength), rounded: below 2^N, so N bits.
  logic [N:0] towards, weakness;
  /* verilator lint_off UNUSEDSIGNAL */  // rounding drops the low N bits; the top two stay 0
  logic [2*N+1:0] blend;
  /* verilator lint_on UNUSEDSIGNAL */
  logic [N-1:0] facing;
  always_comb begin
    towards = NMax[N:0] - ndotl;
    weakness = NOne[N:0] - strength;
    blend = (2 * N + 2)'(towards) * (2 * N + 2)'(weakness) + ((2 * N + 2)'(1) << (N - 1));
    facing = ndotl[N-1:0] + blend[2*N-1:N];
  end
  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) t_valid <= 1'b0;
    else if (advance) t_valid <= ds_valid[Quotient];
  end
  always_ff @(posedge ap_clk) begin
    if (advance && ds_valid[Quotient]) begin
      t_entry <= ds_entry[64*Quotient+:64];
      t_strength <= strength;
      t_shade <= reflect_shade[facing];
      t_highlight <= reflect_highlight[ndotl[N-1:0]];
    end
  end

  // ---------------------------------------------------------------- light the colour
  logic l_valid;
  logic [15:0] l_lit[3], l_alpha;
  always_ff @(posedge ap_clk) begin
    if (advance && t_valid) begin
      logic [63:0] shade, highlight;
      shade = 64'(t_shade);
      highlight = (64'(t_highlight) * 64'(t_strength) + (64'd1 << (N - 1))) >> N;
      l_alpha <= t_entry[63:48];
      for (int c = 0; c < 3; c++) begin
        logic [63:0] lit;
        lit = (64'(t_entry[16*c+:16]) * shade + (highlight << C) + (64'd1 << (R - 1))) >> R;
        l_lit[c] <= !phong ? t_entry[16*c+:16] : (lit > 64'((1 << C) - 1) ? 16'((1 << C) - 1) : lit[15:0]);
      end
    end
  end

  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) l_valid <= 1'b0;
    else if (advance) l_valid <= t_valid;
  end

  // ---------------------------------------------------------------- premultiply, out
  localparam int ToAccum = C + A - F;
  // Functions assign their result to their name (no `return`): Yosys reads them too.
  function automatic logic [F-1:0] saturate(input logic [63:0] v);
    saturate = v > 64'((1 << F) - 1) ? {F{1'b1}} : v[F-1:0];
  endfunction
  function automatic logic [63:0] round_shift(input logic [63:0] v, input int s);
    if (s > 0) round_shift = (v + (64'd1 << (s - 1))) >> s;
    else round_shift = v << (-s);
  endfunction
  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) begin
      colours_TVALID <= 1'b0;
    end else if (advance) begin
      colours_TVALID <= l_valid;
      if (l_valid) begin
        for (int c = 0; c < 3; c++) begin
          colours_TDATA[c*F+:F] <= l_alpha == 0 ? '0 : saturate(round_shift(64'(l_lit[c]) * 64'(l_alpha), ToAccum));
        end
        colours_TDATA[3*F+:F] <= l_alpha == 0 ? '0 : saturate(round_shift(64'(l_alpha), A - F));
      end
    end
  end
endmodule
