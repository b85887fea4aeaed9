// The exp2 stage of the pow unit (docs/pow.md): from Q = n L rounded to
// UQ.InFrac, I = Q >> InFrac and g = Q mod 2^InFrac, the output
// round(2^(-I - g) 2^OutFrac), UQ1.OutFrac.
//   edge 1  the table's word of segment g >> REM_W (brdf_prom); r copied;
//           I (5 bits) and the live flag, lowered too for I >= ZERO_SHIFT
//   edge 2  the interpolator's products
//   edge 3  m = 2^Frac - D ~ 2^(-g), D the interpolated 1 - 2^(-g); UQ1.Frac
//   edge 4  spec = round(m 2^(OutFrac - Frac - I)), half up; 0 unless live
// The table (TableFile, as brdf_pow_log2's) holds 1 - 2^(-x) on 2^Index
// segments. m lies in [1/2, 1], so spec <= 1.0 with no clamp.
`default_nettype none

module brdf_pow_exp2 #(
  parameter  integer Degree    = 1,
  parameter  integer InFrac    = 13,   // G: fraction bits of Q
  parameter  integer Index     = 4,    // S_E: segment index bits
  parameter  integer Frac      = 18,   // F_E: fraction bits of m and of the table, >= OutFrac + 2
  parameter          TableFile = "",
  parameter  integer QW        = 27,   // Q: UQ14.InFrac or wider
  parameter  integer OutW      = 17,   // spec: UQ1.OutFrac
  localparam integer OUT_FRAC  = OutW - 1
) (
  input  wire            clk_i,
  input  wire            rst_ni,
  input  wire [QW-1:0]   q_i,
  input  wire            live_i,    // c > 0
  output wire [OutW-1:0] spec_o
);

  // The word: c0 < 2^(Frac - 1) (1 - 2^-x < 1/2), c1 < 2^(Frac - Index)
  // (slope h ln 2 < h), c2 < 2^(Frac - 2 Index - 1) (h^2 ln^2 2 / 2 < h^2 / 2).
  localparam integer REM_W      = InFrac - Index;
  localparam integer C0_W       = Frac - 1;
  localparam integer C1_W       = Frac - Index;
  localparam integer C2_W       = Degree == 2 ? Frac - 2 * Index - 1 : 1;
  localparam integer WORD_W     = C0_W + C1_W + (Degree == 2 ? C2_W : 0);
  localparam integer Y_W        = C0_W + 1;
  localparam integer M_W        = Frac + 1;
  localparam integer I_W        = QW - InFrac;
  localparam integer SH_W       = 5;                   // I: 0 .. ZERO_SHIFT - 1
  localparam integer ZERO_SHIFT = OUT_FRAC + 2;        // 2^-18 < 1/2 LSB
  localparam integer BASE_W     = OutW + 1;            // m >> (Frac - OutW): one bit below the LSB
  localparam [I_W-1:0]  ZERO_I  = ZERO_SHIFT[I_W-1:0];
  localparam [M_W-1:0]  ONE     = {1'b1, {Frac{1'b0}}};

  wire [I_W-1:0] i_full = q_i[QW-1:InFrac];
  wire           big    = i_full >= ZERO_I;

  wire [WORD_W-1:0] word_q;
  reg  [REM_W-1:0]  r_q;
  reg  [SH_W-1:0]   i_q, i_q2, i_q3;
  reg               live_q, live_q2, live_q3;
  wire [Y_W-1:0]    y;
  wire [M_W-1:0]    m_d;
  reg  [M_W-1:0]    m_q;
  reg  [OutW-1:0]   spec_d;
  reg  [OutW-1:0]   spec_q;

  brdf_prom #(
    .AddrW       (Index),
    .DataW       (WORD_W),
    .MemInitFile (TableFile)
  ) rom (
    .clk_i  (clk_i),
    .rst_ni (rst_ni),
    .addr_i (q_i[InFrac-1 -: Index]),
    .data_o (word_q)
  );

  brdf_pow_interp #(
    .Degree (Degree),
    .RemW   (REM_W),
    .C0W    (C0_W),
    .C1W    (C1_W),
    .C2W    (C2_W)
  ) interp (
    .clk_i  (clk_i),
    .rst_ni (rst_ni),
    .word_i (word_q),
    .r_i    (r_q),
    .y_o    (y)
  );

  // D <= 2^(Frac - 1): m in [2^(Frac - 1), 2^Frac].
  assign m_d = ONE - {{(M_W - Y_W){1'b0}}, y};

  // round(m / 2^s), s = Frac + I - OutFrac >= 1: keep one bit below the
  // output LSB (m >> (s - 1)), add it, drop it.
  wire [BASE_W-1:0] base    = m_q[M_W-1 -: BASE_W];
  wire [BASE_W-1:0] shifted = base >> i_q3;
  wire [BASE_W-1:0] rounded = shifted + {{(BASE_W - 1){1'b0}}, 1'b1};  // <= 2^OutW + 1

  always @* begin
    if (live_q3) spec_d = rounded[BASE_W-1:1];
    else         spec_d = {OutW{1'b0}};
  end

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      r_q     <= {REM_W{1'b0}};
      i_q     <= {SH_W{1'b0}};
      i_q2    <= {SH_W{1'b0}};
      i_q3    <= {SH_W{1'b0}};
      live_q  <= 1'b0;
      live_q2 <= 1'b0;
      live_q3 <= 1'b0;
      m_q     <= {M_W{1'b0}};
      spec_q  <= {OutW{1'b0}};
    end else begin
      r_q     <= q_i[REM_W-1:0];
      i_q     <= i_full[SH_W-1:0];
      i_q2    <= i_q;
      i_q3    <= i_q2;
      live_q  <= live_i & ~big;
      live_q2 <= live_q;
      live_q3 <= live_q2;
      m_q     <= m_d;
      spec_q  <= spec_d;
    end
  end

  assign spec_o = spec_q;

  // The bits of m below the one kept for the rounding, and the rounding bit
  // itself once added: dropped.
  wire unused_bits = ^{m_q[M_W-BASE_W-1:0], rounded[0]};

endmodule

`default_nettype wire
