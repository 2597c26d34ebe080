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
    return p >>> AnisoFrac;
  endfunction
  logic s1_valid;
  logic [63:0] s1_entry;
  logic signed [63:0] s1_g[3];
  always_ff @(posedge ap_clk) begin
    if (advance) begin
      s1_valid <= requests_TVALID;
      s1_entry <= rgba_table[requests_TDATA[VB-1:0]];
      s1_g[0] <= scale(requests_TDATA[47:16], anisotropy_x);
      s1_g[1] <= scale(requests_TDATA[79:48], anisotropy_y);
      s1_g[2] <= scale(requests_TDATA[111:80], anisotropy_z);
    end
  end

  // ---------------------------------------------------------------- stage 2: length^2 and N.L
  logic s2_valid;
  logic [63:0] s2_entry, s2_length2, s2_dot;
  always_ff @(posedge ap_clk) begin
    if (advance) begin
      logic signed [63:0] dot;
      s2_valid <= s1_valid;
      s2_entry <= s1_entry;
      s2_length2 <= 64'(s1_g[0] * s1_g[0]) + 64'(s1_g[1] * s1_g[1]) + 64'(s1_g[2] * s1_g[2]);
      dot = s1_g[0] * 64'(light_x) + s1_g[1] * 64'(light_y) + s1_g[2] * 64'(light_z);
      s2_dot <= dot < 0 ? 64'(-dot) : 64'(dot);
    end
  end

  // ---------------------------------------------------------------- stage 3: even normalising shift
  logic [6:0] top;
  always_comb begin
    top = 0;
    for (int i = 0; i < 64; i++) if (s2_length2[i]) top = 7'(i);
  end
  typedef struct packed {
    logic        valid;
    logic [63:0] entry;
    logic        zero;
    logic [5:0]  half_shift;
    logic [63:0] dot;
    logic [63:0] x;     // square-root remainder
    logic [63:0] root;
  } root_stage_t;
  root_stage_t rs[Roots+1];
  always_ff @(posedge ap_clk) begin
    if (advance) begin
      logic [6:0] shift;
      shift = top < 61 ? ((7'd61 - top) & 7'b1111110) : 7'd0;
      rs[0].valid <= s2_valid;
      rs[0].entry <= s2_entry;
      rs[0].zero <= s2_length2 == 0;
      rs[0].half_shift <= 6'(shift >> 1);
      rs[0].dot <= s2_dot;
      rs[0].x <= s2_length2 << shift;
      rs[0].root <= 0;
    end
  end

  // ---------------------------------------------------------------- 32 square-root steps
  for (genvar i = 0; i < Roots; i++) begin : g_root
    localparam logic [63:0] Bit = 64'd1 << (62 - 2 * i);
    always_ff @(posedge ap_clk) begin
      if (advance) begin
        rs[i+1] <= rs[i];
        if (rs[i].x >= rs[i].root + Bit) begin
          rs[i+1].x <= rs[i].x - (rs[i].root + Bit);
          rs[i+1].root <= (rs[i].root >> 1) + Bit;
        end else begin
          rs[i+1].root <= rs[i].root >> 1;
        end
      end
    end
  end

  // ---------------------------------------------------------------- two restoring divisions
  typedef struct packed {
    logic        valid;
    logic [63:0] entry;
    logic        zero;
    logic [79:0] n_rem;    // |N.L|: remainder, divisor, quotient
    logic [79:0] n_div;
    logic [N+1:0] n_q;
    logic [79:0] s_rem;    // strength
    logic [79:0] s_div;
    logic [N+1:0] s_q;
    logic        s_full;   // strength saturates at one
  } div_stage_t;
  div_stage_t ds[Quotient+1];
  always_ff @(posedge ap_clk) begin
    if (advance) begin
      logic [79:0] numerator, denominator, reference, strength_num;
      numerator = (80'(rs[Roots].dot) << rs[Roots].half_shift) * 80'(NMax);
      denominator = 80'(rs[Roots].root) << LightFrac;
      reference = 80'(fade_length) << rs[Roots].half_shift;
      strength_num = (80'(rs[Roots].root) << N) + (reference >> 1);
      ds[0].valid <= rs[Roots].valid;
      ds[0].entry <= rs[Roots].entry;
      ds[0].zero <= rs[Roots].zero;
      ds[0].n_rem <= numerator + (denominator >> 1);
      ds[0].n_div <= denominator;
      ds[0].n_q <= '0;
      ds[0].s_rem <= strength_num;
      ds[0].s_div <= reference;
      ds[0].s_q <= '0;
      ds[0].s_full <= (strength_num >> (N + 1)) >= reference;
    end
  end
  for (genvar j = 0; j < Quotient; j++) begin : g_divide
    localparam int Bit = Quotient - 1 - j;
    always_ff @(posedge ap_clk) begin
      if (advance) begin
        ds[j+1] <= ds[j];
        if (ds[j].n_rem >= (ds[j].n_div << Bit)) begin
          ds[j+1].n_rem <= ds[j].n_rem - (ds[j].n_div << Bit);
          ds[j+1].n_q[Bit] <= 1'b1;
        end
        if (!ds[j].s_full && ds[j].s_rem >= (ds[j].s_div << Bit)) begin
          ds[j+1].s_rem <= ds[j].s_rem - (ds[j].s_div << Bit);
          ds[j+1].s_q[Bit] <= 1'b1;
        end
      end
    end
  end

  // ---------------------------------------------------------------- facing, table reads
  logic [N:0] ndotl, strength;
  always_comb begin
    logic [63:0] n;
    n = 64'(ds[Quotient].n_q);
    ndotl = ds[Quotient].zero ? '0 : (n > NMax ? NMax[N:0] : n[N:0]);
    strength = ds[Quotient].zero ? '0 : (ds[Quotient].s_full || 64'(ds[Quotient].s_q) > NOne
                                        ? NOne[N:0] : ds[Quotient].s_q[N:0]);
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
    if (advance) begin
      t_valid <= ds[Quotient].valid;
      t_entry <= ds[Quotient].entry;
      t_strength <= strength;
      t_shade <= reflect_shade[facing];
      t_highlight <= reflect_highlight[ndotl[N-1:0]];
    end
  end

  // ---------------------------------------------------------------- light the colour
  logic l_valid;
  logic [15:0] l_lit[3], l_alpha;
  always_ff @(posedge ap_clk) begin
    if (advance) begin
      logic [63:0] shade, highlight;
      shade = 64'(t_shade);
      highlight = (64'(t_highlight) * 64'(t_strength) + (64'd1 << (N - 1))) >> N;
      l_valid <= t_valid;
      l_alpha <= t_entry[63:48];
      for (int c = 0; c < 3; c++) begin
        logic [63:0] lit;
        lit = (64'(t_entry[16*c+:16]) * shade + (highlight << C) + (64'd1 << (R - 1))) >> R;
        l_lit[c] <= !phong ? t_entry[16*c+:16] : (lit > 64'((1 << C) - 1) ? 16'((1 << C) - 1) : lit[15:0]);
      end
    end
  end

  // ---------------------------------------------------------------- premultiply, out
  localparam int ToAccum = C + A - F;
  function automatic logic [F-1:0] saturate(input logic [63:0] v);
    return v > 64'((1 << F) - 1) ? F'((1 << F) - 1) : v[F-1:0];
  endfunction
  function automatic logic [63:0] round_shift(input logic [63:0] v, input int s);
    if (s > 0) return (v + (64'd1 << (s - 1))) >> s;
    return v << (-s);
  endfunction
  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) begin
      colours_TVALID <= 1'b0;
    end else if (advance) begin
      colours_TVALID <= l_valid;
      for (int c = 0; c < 3; c++) begin
        colours_TDATA[c*F+:F] <= l_alpha == 0 ? '0 : saturate(round_shift(64'(l_lit[c]) * 64'(l_alpha), ToAccum));
      end
      colours_TDATA[3*F+:F] <= l_alpha == 0 ? '0 : saturate(round_shift(64'(l_alpha), A - F));
    end
  end
endmodule
