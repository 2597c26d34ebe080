// Shader/classifier, as hw::shade_sample: the RGBA table classifies the sample; with Phong, the
// interpolated gradient is scaled per axis and normalised without a square root or a divider
// (hw::normal_terms): its squared length, brought by an even shift to [1/4, 1), indexes a ROM
// of reciprocal-square-root seeds, one Newton step refines the seed, and |N.L| and the shading
// strength are products with it (the strength through the fade length's reciprocal, a
// register). The reflectance table gives shade and highlight, and the colour leaves
// premultiplied in ACCUM_BITS. Every operand is as wide as the formats make it. Fully
// pipelined, one sample per clock, the whole pipeline holding while the output waits. Tables
// load through a simple write port, between frames: the RGBA table is read beside the
// reflectance table at the end, so the sample's VOXEL_BITS wait out the normalisation rather
// than its entry. Scalars are plain ports.
// requests_TDATA: sample (bits 15:0), gradient x, y, z (32 bits each, signed) above it.
// colours_TDATA: r, g, b, a, ACCUM_BITS each.
module shader (
    input  logic                                     ap_clk,
    input  logic                                     ap_rst_n,
    // table write port: select 0 = RGBA entry {a, b, g, r} x 16 bits, 1 = reflectance
    // entry {highlight, shade} x 16 bits
    input  logic                                     table_we,
    input  logic                                     table_select,
    /* verilator lint_off UNUSEDSIGNAL */  // wide ports; the formats use their low bits
    input  logic [15:0]                              table_address,
    input  logic [63:0]                              table_data,
    input  logic signed [31:0]                       light_x,
    input  logic signed [31:0]                       light_y,
    input  logic signed [31:0]                       light_z,
    input  logic signed [31:0]                       anisotropy_x,
    input  logic signed [31:0]                       anisotropy_y,
    input  logic signed [31:0]                       anisotropy_z,
    input  logic [63:0]                              fade_reciprocal,  // mantissa 24:0, shift 39:32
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
  localparam int GF = erp_formats_pkg::GRADIENT_FRAC_BITS;
  localparam int I = erp_formats_pkg::RSQRT_INDEX_BITS;
  localparam int Y = erp_formats_pkg::RSQRT_BITS;
  localparam int LightFrac = 14;
  localparam int AnisoFrac = 15;
  localparam int DotGuard = 8;  // hw::kDotGuardBits
  localparam int K = N + 6;  // the cosine's fraction bits (hw::kCosineGuardBits)
  localparam int FadeMantissa = 25;  // hw::kFadeMantissaBits
  // Widths: a gradient component (2 x a voxel difference, GF fraction bits, and a bit for the
  // interpolation's full scale), the squared length, |g.L|, u, and the products after it.
  localparam int GI = VB + 3 + GF;
  localparam int LW = 2 * GI + 1;
  localparam int DW = GI + 16;
  localparam int UB = Y + 2;
  localparam int HW = $clog2(GI + 2);  // half: up to GI + 1
  localparam int NearW = 25;  // below 2^(23 + 1), plus the light's rounding
  localparam int ScaledW = Y + 2 + FadeMantissa;
  localparam logic [N:0] NMax = (N + 1)'((1 << N) - 1);
  localparam logic [N:0] NOne = (N + 1)'(1 << N);

  logic advance;
  assign advance = !colours_TVALID || colours_TREADY;
  assign requests_TREADY = advance;

  // ---------------------------------------------------------------- tables
  // Entries as wide as the formats (rule 7): r, g, b of COLOUR_BITS and alpha of ALPHA_BITS from
  // the table port's 16-bit lanes; shade and highlight of REFLECTANCE_BITS.
  localparam int Entry = 3 * C + A;
  logic [Entry-1:0] rgba_table[1 << VB];
  logic [R-1:0] reflect_shade[1 << N], reflect_highlight[1 << N];  // read at facing and at |N.L|
  always_ff @(posedge ap_clk) begin
    if (table_we && !table_select) begin
      rgba_table[table_address[VB-1:0]] <=
          {table_data[48+:A], table_data[32+:C], table_data[16+:C], table_data[0+:C]};
    end
    if (table_we && table_select) begin
      reflect_shade[table_address[N-1:0]] <= table_data[0+:R];
      reflect_highlight[table_address[N-1:0]] <= table_data[16+:R];
    end
  end

  // ---------------------------------------------------------------- the seed ROM
  // Entry i = floor(2^Y / sqrt((i + 1/2) / 2^I)) for i >= 2^(I-2) (hw::rsqrt_seed), built at
  // elaboration; the lowest quarter is never read.
  function automatic logic [63:0] root_of(input logic [63:0] x);
    logic [63:0] root, rest, step;
    root = 0;
    rest = x;
    step = 64'd1 << 62;
    for (int k = 0; k < 32; k++) begin
      if (rest >= root + step) begin
        rest = rest - (root + step);
        root = (root >> 1) + step;
      end else begin
        root = root >> 1;
      end
      step = step >> 2;
    end
    root_of = root;
  endfunction
  function automatic logic [Y:0] seed_of(input int i);
    seed_of = i < (1 << (I - 2)) ? '0 :
        (Y + 1)'(root_of((64'd1 << (2 * Y + I + 1)) / 64'(2 * i + 1)));
  endfunction
  logic [Y:0] seeds[1 << I];
  initial begin
    for (int i = 0; i < (1 << I); i++) seeds[i] = seed_of(i);
  end

  // Every valid bit of the pipeline is reset; the data beside it need not be. A stage's data
  // registers load only with a valid beat, so an idle stage holds still (less switching, and a
  // simulator skips it). valid[k] is stage k's.
  localparam int Stages = 12;
  logic [Stages:1] valid;
  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) valid <= '0;
    else if (advance) valid <= {valid[Stages-1:1], requests_TVALID};
  end
  logic [Stages:1] load;  // stage k takes a beat this clock
  assign load = advance ? {valid[Stages-1:1], requests_TVALID} : '0;

  // ---------------------------------------------------------------- 1: scale
  function automatic logic signed [GI-1:0] scale(input logic signed [GI-1:0] g,
                                                 input logic signed [16:0] k);
    logic signed [GI+16:0] p;
    p = (GI + 17)'(g) * (GI + 17)'(k) +
        ((GI + 17)'(1) <<< (AnisoFrac - 1));
    scale = GI'(p >>> AnisoFrac);
  endfunction
  logic [VB-1:0] s1_sample;
  logic signed [GI-1:0] s1_g[3];
  always_ff @(posedge ap_clk) begin
    if (load[1]) begin
      s1_sample <= requests_TDATA[VB-1:0];
      s1_g[0] <= scale(requests_TDATA[16+:GI], anisotropy_x[16:0]);
      s1_g[1] <= scale(requests_TDATA[48+:GI], anisotropy_y[16:0]);
      s1_g[2] <= scale(requests_TDATA[80+:GI], anisotropy_z[16:0]);
    end
  end

  // ---------------------------------------------------------------- 2: the products
  logic [VB-1:0] s2_sample;
  logic [2*GI-2:0] s2_square[3];
  logic signed [GI+15:0] s2_lit[3];
  function automatic logic signed [GI+15:0] lit_of(input logic signed [GI-1:0] g,
                                                   input logic signed [15:0] l);
    lit_of = (GI + 16)'(g) * (GI + 16)'(l);
  endfunction
  function automatic logic [2*GI-2:0] square(input logic signed [GI-1:0] g);
    logic signed [2*GI-2:0] p;  // a square below 2^(2 GI - 2): read unsigned
    p = (2 * GI - 1)'(g) * (2 * GI - 1)'(g);
    square = p;
  endfunction
  always_ff @(posedge ap_clk) begin
    if (load[2]) begin
      s2_sample <= s1_sample;
      for (int a = 0; a < 3; a++) s2_square[a] <= square(s1_g[a]);
      s2_lit[0] <= lit_of(s1_g[0], light_x[15:0]);
      s2_lit[1] <= lit_of(s1_g[1], light_y[15:0]);
      s2_lit[2] <= lit_of(s1_g[2], light_z[15:0]);
    end
  end

  // ---------------------------------------------------------------- 3: length^2 and |g.L|
  logic [VB-1:0] s3_sample;
  logic [LW-1:0] s3_length2;
  logic [DW-1:0] s3_dot;
  always_ff @(posedge ap_clk) begin
    if (load[3]) begin
      logic signed [GI+17:0] dot;
      s3_sample <= s2_sample;
      s3_length2 <= LW'(s2_square[0]) + LW'(s2_square[1]) + LW'(s2_square[2]);
      dot = (GI + 18)'(s2_lit[0]) + (GI + 18)'(s2_lit[1]) + (GI + 18)'(s2_lit[2]);
      s3_dot <= DW'(dot < 0 ? -dot : dot);
    end
  end
  // The sample and whether the gradient is zero wait beside stages 4 to 12 (out mirrors 12).
  logic [VB-1:0] sample_out;
  logic zero_out;
  delay_line #(
      .WIDTH  (VB + 1),
      .LATENCY(Stages - 4)
  ) sample_side (
      .ap_clk  (ap_clk),
      .ap_rst_n(ap_rst_n),
      .advance (advance),
      .write   (valid[3]),
      .in      ({s3_length2 == 0, s3_sample}),
      .out     ({zero_out, sample_out})
  );

  // ---------------------------------------------------------------- 4: half = top / 2 + 1
  // The highest set bit of length^2 (0 for 0), a halving search: a few levels of logic.
  logic [HW-1:0] top_half;
  always_comb begin
    logic [LW-1:0] v;
    logic [7:0] top;
    v = s3_length2;
    top = 0;
    for (int level = 5; level >= 0; level--) begin
      if ((1 << level) < LW && (v >> (1 << level)) != 0) begin
        top[level] = 1'b1;
        v = v >> (1 << level);
      end
    end
    top_half = HW'(top >> 1) + 1'b1;
  end
  logic [LW-1:0] s4_length2;
  logic [DW-1:0] s4_dot;
  logic [HW-1:0] s4_half;
  always_ff @(posedge ap_clk) begin
    if (load[4]) begin
      s4_length2 <= s3_length2;
      s4_dot <= s3_dot;
      s4_half <= top_half;
    end
  end

  // ---------------------------------------------------------------- 5: u and the dot's scale
  // u = length^2 / 4^half in UB fraction bits; near = |g.L| 2^(8 - half), below 2^24.
  logic [UB-1:0] s5_u;
  logic [NearW-1:0] s5_near;
  logic [HW-1:0] s5_half;
  always_ff @(posedge ap_clk) begin
    if (load[5]) begin
      logic [LW+UB-1:0] wide;
      logic [DW+DotGuard-1:0] dot;
      wide = (LW + UB)'(s4_length2) << UB;
      s5_u <= UB'(wide >> (32'(2 * s4_half)));
      dot = (DW + DotGuard)'(s4_dot) << DotGuard;
      s5_near <= NearW'(dot >> (s4_half - 1'b1));
      s5_half <= s4_half;
    end
  end

  // ---------------------------------------------------------------- 6: the seed
  logic [Y:0] s6_y0;
  logic [UB-1:0] s6_u;
  logic [NearW-1:0] s6_near;
  logic [HW-1:0] s6_half;
  always_ff @(posedge ap_clk) begin
    if (load[6]) begin
      s6_y0 <= seeds[s5_u[UB-1-:I]];
      s6_u <= s5_u;
      s6_near <= s5_near;
      s6_half <= s5_half;
    end
  end

  // ---------------------------------------------------------------- 7, 8, 9: one Newton step
  // y1 = y0 (3 - u y0^2) / 2: y0^2, then u y0^2, then the step, each Y fraction bits.
  logic [Y+1:0] s7_square, s8_product;
  logic [Y:0] s7_y0, s8_y0;
  logic [UB-1:0] s7_u, s8_u, s9_u;
  logic [NearW-1:0] s7_near, s8_near, s9_near;
  logic [HW-1:0] s7_half, s8_half, s9_half;
  logic [Y+1:0] s9_y1;
  always_ff @(posedge ap_clk) begin
    if (load[7]) begin
      logic [2*Y+1:0] p;
      p = (2 * Y + 2)'(s6_y0) * (2 * Y + 2)'(s6_y0);
      s7_square <= (Y + 2)'(p >> Y);
      s7_y0 <= s6_y0;
      s7_u <= s6_u;
      s7_near <= s6_near;
      s7_half <= s6_half;
    end
    if (load[8]) begin
      logic [UB+Y+1:0] p;
      p = (UB + Y + 2)'(s7_u) * (UB + Y + 2)'(s7_square);
      s8_product <= (Y + 2)'(p >> UB);
      s8_y0 <= s7_y0;
      s8_u <= s7_u;
      s8_near <= s7_near;
      s8_half <= s7_half;
    end
    if (load[9]) begin
      logic [2*Y+2:0] p;
      logic [Y+1:0] step;
      step = ((Y + 2)'(3) << Y) - s8_product;
      p = (2 * Y + 3)'(s8_y0) * (2 * Y + 3)'(step);
      s9_y1 <= (Y + 2)'(p >> (Y + 1));
      s9_u <= s8_u;
      s9_near <= s8_near;
      s9_half <= s8_half;
    end
  end

  // ---------------------------------------------------------------- 10: cosine and sqrt(u)
  logic [K+1:0] s10_cosine;
  logic [Y+1:0] s10_root;
  logic [HW-1:0] s10_half;
  always_ff @(posedge ap_clk) begin
    if (load[10]) begin
      logic [NearW+Y+1:0] c;
      logic [UB+Y+1:0] r;
      c = (NearW + Y + 2)'(s9_near) * (NearW + Y + 2)'(s9_y1);
      s10_cosine <= (K + 2)'(c >> (LightFrac + 1 + DotGuard + Y - K));
      r = (UB + Y + 2)'(s9_u) * (UB + Y + 2)'(s9_y1);
      s10_root <= (Y + 2)'(r >> UB);
      s10_half <= s9_half;
    end
  end

  // ---------------------------------------------------------------- 11: |N.L|, |g| / fade
  logic [N:0] s11_ndotl;
  logic [ScaledW-1:0] s11_scaled;
  logic signed [9:0] s11_shift;
  always_ff @(posedge ap_clk) begin
    if (load[11]) begin
      logic [K+N+1:0] n;
      n = (K + N + 2)'(s10_cosine) * (K + N + 2)'(NMax) + ((K + N + 2)'(1) << (K - 1));
      s11_ndotl <= (n >> K) > (K + N + 2)'(NMax) ? NMax : (N + 1)'(n >> K);
      s11_scaled <= ScaledW'(s10_root) * ScaledW'(fade_reciprocal[FadeMantissa-1:0]);
      s11_shift <= $signed({2'b0, fade_reciprocal[39:32]}) + $signed(10'(Y - N)) -
                   $signed({{(10 - HW){1'b0}}, s10_half});
    end
  end

  // ---------------------------------------------------------------- 12: the strength
  logic [N:0] ndotl, strength;
  always_ff @(posedge ap_clk) begin
    if (load[12]) begin
      logic [ScaledW:0] rounded;
      ndotl <= s11_ndotl;
      if (s11_shift <= 0) begin
        strength <= NOne;
      end else if (s11_shift > $signed(10'(ScaledW))) begin
        strength <= '0;
      end else begin
        rounded = ((ScaledW + 1)'(s11_scaled) + ((ScaledW + 1)'(1) << (s11_shift - 1))) >>
                  s11_shift;
        strength <= rounded > (ScaledW + 1)'(NOne) ? NOne : (N + 1)'(rounded);
      end
    end
  end

  // ---------------------------------------------------------------- facing, table reads
  logic [N:0] t_ndotl, t_strength_in;
  assign t_ndotl = zero_out ? '0 : ndotl;
  assign t_strength_in = zero_out ? '0 : strength;
  logic t_valid;
  logic [Entry-1:0] t_entry;
  logic [N:0] t_strength;
  logic [R-1:0] t_shade, t_highlight;
  // facing = ndotl + (1 - ndotl) * (1 - strength), rounded: below 2^N, so N bits.
  logic [N:0] towards, weakness;
  /* verilator lint_off UNUSEDSIGNAL */  // rounding drops the low N bits; the top two stay 0
  logic [2*N+1:0] blend;
  /* verilator lint_on UNUSEDSIGNAL */
  logic [N-1:0] facing;
  always_comb begin
    towards = NMax - t_ndotl;
    weakness = NOne - t_strength_in;
    blend = (2 * N + 2)'(towards) * (2 * N + 2)'(weakness) + ((2 * N + 2)'(1) << (N - 1));
    facing = t_ndotl[N-1:0] + blend[2*N-1:N];
  end
  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) t_valid <= 1'b0;
    else if (advance) t_valid <= valid[Stages];
  end
  always_ff @(posedge ap_clk) begin
    if (advance && valid[Stages]) begin
      t_entry <= rgba_table[sample_out];
      t_strength <= t_strength_in;
      t_shade <= reflect_shade[facing];
      t_highlight <= reflect_highlight[t_ndotl[N-1:0]];
    end
  end

  // ---------------------------------------------------------------- light the colour
  // highlight = highlight entry x strength (a fraction of 2^N), then each channel
  // lit = entry x shade + highlight (fractions of 2^R), saturated to COLOUR_BITS.
  logic l_valid;
  logic [C-1:0] l_lit[3];
  logic [A-1:0] l_alpha;
  always_ff @(posedge ap_clk) begin
    if (advance && t_valid) begin
      logic [R+N:0] h;
      logic [R-1:0] highlight;
      h = (R + N + 1)'(t_highlight) * (R + N + 1)'(t_strength) + ((R + N + 1)'(1) << (N - 1));
      highlight = R'(h >> N);
      l_alpha <= t_entry[3*C+:A];
      for (int c = 0; c < 3; c++) begin
        logic [C+R+1:0] sum, lit;
        sum = (C + R + 2)'(t_entry[C*c+:C]) * (C + R + 2)'(t_shade) +
              ((C + R + 2)'(highlight) << C) + ((C + R + 2)'(1) << (R - 1));
        lit = sum >> R;
        l_lit[c] <= !phong ? t_entry[C*c+:C] : (lit > (C + R + 2)'((1 << C) - 1) ? C'((1 << C) - 1) : C'(lit));
      end
    end
  end

  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) l_valid <= 1'b0;
    else if (advance) l_valid <= t_valid;
  end

  // ---------------------------------------------------------------- premultiply, out
  // Each channel lit x alpha rounded into ACCUM_BITS (C + A - F fraction bits dropped, or
  // F - C - A appended), saturated; alpha likewise from its A bits.
  localparam int ToAccum = C + A - F;
  localparam int PW = C + A + 1 + (ToAccum < 0 ? -ToAccum : 0);
  function automatic logic [F-1:0] saturate(input logic [PW-1:0] v);
    saturate = v > PW'((1 << F) - 1) ? {F{1'b1}} : v[F-1:0];
  endfunction
  function automatic logic [PW-1:0] round_shift(input logic [PW-1:0] v, input int s);
    if (s > 0) round_shift = (v + (PW'(1) << (s - 1))) >> s;
    else round_shift = v << (-s);
  endfunction
  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) begin
      colours_TVALID <= 1'b0;
    end else if (advance) begin
      colours_TVALID <= l_valid;
      if (l_valid) begin
        for (int c = 0; c < 3; c++) begin
          colours_TDATA[c*F+:F] <= l_alpha == 0 ? '0 : saturate(round_shift(PW'(l_lit[c]) * PW'(l_alpha), ToAccum));
        end
        colours_TDATA[3*F+:F] <= l_alpha == 0 ? '0 : saturate(round_shift(PW'(l_alpha), A - F));
      end
    end
  end
endmodule
