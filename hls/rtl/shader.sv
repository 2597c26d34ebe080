// Shader/classifier, as hw::shade_sample: the RGBA table classifies the sample; with Phong, the
// interpolated gradient is scaled per axis, normalised exactly (even shift to fill 62 bits,
// a 32-step square root, then two restoring divisions: |N.L| and the shading strength), the
// reflectance table gives shade and highlight, and the colour leaves premultiplied in
// ACCUM_BITS. Fully pipelined, one sample per clock, the whole pipeline holding while the
// output waits. Tables load through a simple write port, between frames: the RGBA table is
// read beside the reflectance table at the end, so the sample's VOXEL_BITS wait out the
// normalisation rather than its 64-bit entry. Scalars are plain ports.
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

  // ---------------------------------------------------------------- stage 1: scale
  function automatic logic signed [63:0] scale(input logic signed [31:0] g,
                                               input logic signed [31:0] k);
    logic signed [63:0] p;
    p = 64'(g) * 64'(k) + (64'sd1 <<< (AnisoFrac - 1));
    scale = p >>> AnisoFrac;
  endfunction
  logic s1_valid;
  logic [VB-1:0] s1_sample;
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
      s1_sample <= requests_TDATA[VB-1:0];
      s1_g[0] <= scale(requests_TDATA[47:16], anisotropy_x);
      s1_g[1] <= scale(requests_TDATA[79:48], anisotropy_y);
      s1_g[2] <= scale(requests_TDATA[111:80], anisotropy_z);
    end
  end

  // ---------------------------------------------------------------- stage 2: the products
  // (a stage of their own: multiplies and the sums behind them do not fit one clock)
  logic p2_valid;
  logic [VB-1:0] p2_sample;
  logic signed [63:0] p2_square[3], p2_lit[3];
  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) p2_valid <= 1'b0;
    else if (advance) p2_valid <= s1_valid;
  end
  always_ff @(posedge ap_clk) begin
    if (advance && s1_valid) begin
      p2_sample <= s1_sample;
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
  logic [VB-1:0] s2_sample;
  logic [63:0] s2_length2, s2_dot;
  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) s2_valid <= 1'b0;
    else if (advance) s2_valid <= p2_valid;
  end
  always_ff @(posedge ap_clk) begin
    if (advance && p2_valid) begin
      logic signed [63:0] dot;
      s2_sample <= p2_sample;
      s2_length2 <= 64'(p2_square[0]) + 64'(p2_square[1]) + 64'(p2_square[2]);
      dot = p2_lit[0] + p2_lit[1] + p2_lit[2];
      s2_dot <= dot < 0 ? 64'(-dot) : 64'(dot);
    end
  end

  // ---------------------------------------------------------------- stage 4: even normalising shift
  // The highest set bit of length^2 (0 for 0), a halving search: six levels of logic, where a
  // scan of the 64 bits would chain 64 (and cost a simulator 64 tests a clock).
  logic [6:0] top;
  always_comb begin
    logic [63:0] v;
    v = s2_length2;
    top = 0;
    for (int level = 5; level >= 0; level--) begin
      if ((v >> (1 << level)) != 0) begin
        top[level] = 1'b1;
        v = v >> (1 << level);
      end
    end
  end
  // Each step's registers are its own, in the step's generate block (g_root[i], g_divide[j]),
  // each step reading the block before: a simulator keeps each as a plain word, where slices of
  // one wide vector (Yosys 0.23 reads no packed 2-D arrays) or elements of an unpacked array
  // cost it copies and flags every clock.
  logic [Roots:0] rs_valid;
  logic [6:0] s2_shift;
  assign s2_shift = top < 61 ? ((7'd61 - top) & 7'b1111110) : 7'd0;
  // What the steps only carry waits in delay lines: the dot product and the half shift until
  // after the square root, the sample and whether the gradient is zero until after the
  // divisions (the square root's steps, the shift stage, the divisions' first stage and steps).
  logic [63:0] rs_dot_out;
  logic [5:0] rs_half_shift_out;
  delay_line #(
      .WIDTH  (70),
      .LATENCY(Roots)
  ) root_side (
      .ap_clk  (ap_clk),
      .ap_rst_n(ap_rst_n),
      .advance (advance),
      .write   (s2_valid),
      .in      ({6'(s2_shift >> 1), s2_dot}),
      .out     ({rs_half_shift_out, rs_dot_out})
  );
  logic [VB-1:0] ds_sample_out;
  logic ds_zero_out;
  delay_line #(
      .WIDTH  (VB + 1),
      .LATENCY(Roots + 2 + Quotient)
  ) sample_side (
      .ap_clk  (ap_clk),
      .ap_rst_n(ap_rst_n),
      .advance (advance),
      .write   (s2_valid),
      .in      ({s2_length2 == 0, s2_sample}),
      .out     ({ds_zero_out, ds_sample_out})
  );

  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) rs_valid <= '0;
    else if (advance) rs_valid <= {rs_valid[Roots-1:0], s2_valid};
  end

  // ---------------------------------------------------------------- 32 square-root steps
  // g_root[0] holds the shifted length^2; g_root[i] the remainder and root after step i.
  for (genvar i = 0; i <= Roots; i++) begin : g_root
    /* verilator lint_off UNUSEDSIGNAL */  // the remainder after the last step is not needed
    logic [63:0] x;  // remainder
    /* verilator lint_on UNUSEDSIGNAL */
    logic [63:0] root;
    if (i == 0) begin : g_load
      always_ff @(posedge ap_clk) begin
        if (advance && s2_valid) begin
          x <= s2_length2 << s2_shift;
          root <= 0;
        end
      end
    end else begin : g_step
      localparam logic [63:0] Bit = 64'd1 << (62 - 2 * (i - 1));
      always_ff @(posedge ap_clk) begin
        if (advance && rs_valid[i-1]) begin
          if (g_root[i-1].x >= g_root[i-1].root + Bit) begin
            x <= g_root[i-1].x - (g_root[i-1].root + Bit);
            root <= (g_root[i-1].root >> 1) + Bit;
          end else begin
            x <= g_root[i-1].x;
            root <= g_root[i-1].root >> 1;
          end
        end
      end
    end
  end

  // ---------------------------------------------------------------- two restoring divisions
  // n: |N.L|, s: the shading strength (saturating at one): remainder, divisor, quotient each.
  // 64 bits, the golden model's arithmetic: its operands are formed modulo 2^64 as here. A step
  // compares the remainder shifted down with the divisor, never the divisor shifted up, so no
  // step needs more than the operands' 64 bits.
  logic [Quotient:0] ds_valid;
  // The shifts first, a stage of their own; then the operands.
  logic dp_valid;
  logic [63:0] dp_root;
  logic [63:0] dp_dot, dp_reference, dp_strength_num;
  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) dp_valid <= 1'b0;
    else if (advance) dp_valid <= rs_valid[Roots];
  end
  always_ff @(posedge ap_clk) begin
    if (advance && rs_valid[Roots]) begin
      logic [63:0] reference;
      reference = fade_length << rs_half_shift_out;
      dp_root <= g_root[Roots].root;
      dp_dot <= rs_dot_out << rs_half_shift_out;
      dp_reference <= reference;
      dp_strength_num <= (g_root[Roots].root << N) + (reference >> 1);
    end
  end
  always_ff @(posedge ap_clk) begin
    if (!ap_rst_n) ds_valid <= '0;
    else if (advance) ds_valid <= {ds_valid[Quotient-1:0], dp_valid};
  end
  // g_divide[0] holds the operands; g_divide[j] the remainders and quotients after step j.
  for (genvar j = 0; j <= Quotient; j++) begin : g_divide
    /* verilator lint_off UNUSEDSIGNAL */  // the last step's remainders and divisors are not needed
    logic [63:0] n_rem, n_div, s_rem, s_div;
    /* verilator lint_on UNUSEDSIGNAL */
    logic [N+1:0] n_q, s_q;
    logic s_full;
    if (j == 0) begin : g_load
      always_ff @(posedge ap_clk) begin
        if (advance && dp_valid) begin
          logic [63:0] denominator;
          denominator = dp_root << LightFrac;
          n_rem <= dp_dot * NMax + (denominator >> 1);
          n_div <= denominator;
          n_q <= '0;
          s_rem <= dp_strength_num;
          s_div <= dp_reference;
          s_q <= '0;
          s_full <= (dp_strength_num >> (N + 1)) >= dp_reference;
        end
      end
    end else begin : g_step
      localparam int Bit = Quotient - j;
      always_ff @(posedge ap_clk) begin
        if (advance && ds_valid[j-1]) begin
          s_full <= g_divide[j-1].s_full;
          n_div <= g_divide[j-1].n_div;
          s_div <= g_divide[j-1].s_div;
          if ((g_divide[j-1].n_rem >> Bit) >= g_divide[j-1].n_div) begin
            n_rem <= g_divide[j-1].n_rem - (g_divide[j-1].n_div << Bit);
            n_q <= g_divide[j-1].n_q | ((N + 2)'(1) << Bit);
          end else begin
            n_rem <= g_divide[j-1].n_rem;
            n_q <= g_divide[j-1].n_q;
          end
          if (!g_divide[j-1].s_full && (g_divide[j-1].s_rem >> Bit) >= g_divide[j-1].s_div) begin
            s_rem <= g_divide[j-1].s_rem - (g_divide[j-1].s_div << Bit);
            s_q <= g_divide[j-1].s_q | ((N + 2)'(1) << Bit);
          end else begin
            s_rem <= g_divide[j-1].s_rem;
            s_q <= g_divide[j-1].s_q;
          end
        end
      end
    end
  end


  // ---------------------------------------------------------------- facing, table reads
  logic [N:0] ndotl, strength;
  always_comb begin
    logic [63:0] n, s;
    n = 64'(g_divide[Quotient].n_q);
    s = 64'(g_divide[Quotient].s_q);
    ndotl = ds_zero_out ? '0 : (n > NMax ? NMax[N:0] : n[N:0]);
    strength = ds_zero_out ? '0 : (g_divide[Quotient].s_full || s > NOne ? NOne[N:0] : s[N:0]);
  end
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
      t_entry <= rgba_table[ds_sample_out];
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
      l_alpha <= 16'(t_entry[3*C+:A]);
      for (int c = 0; c < 3; c++) begin
        logic [63:0] lit;
        lit = (64'(t_entry[C*c+:C]) * shade + (highlight << C) + (64'd1 << (R - 1))) >> R;
        l_lit[c] <= !phong ? 16'(t_entry[C*c+:C]) : (lit > 64'((1 << C) - 1) ? 16'((1 << C) - 1) : lit[15:0]);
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
