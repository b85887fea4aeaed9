// The log2 stage of the pow unit (docs/pow.md): from lz and the mantissa m
// of c = 2^(f - lz) (1 + m / 2^f), L = lz - log2(1 + m / 2^f) ~ -log2 t, UQ5.Frac.
//   edge 1  the table's word of segment m >> REM_W (brdf_prom); r, lz copied
//   edge 2  the interpolator's products                     lz copied
//   edge 3  L = lz 2^Frac - Y, Y the interpolated log2(1 + x)
// The table (TableFile, $readmemh; under Verilator with TableFile "" the
// image its driver names) holds log2(1 + x) on 2^Index segments.
`default_nettype none

module brdf_pow_log2 #(
  parameter  integer Degree    = 1,
  parameter  integer Index     = 5,    // S_L: segment index bits
  parameter  integer Frac      = 18,   // F_L: fraction bits of L and of the table
  parameter          TableFile = "",
  parameter  integer MantW     = 16,   // m: UQ0.MantW
  parameter  integer LzW       = 5,
  localparam integer L_W       = LzW + Frac  // L <= 16: UQ5.Frac
) (
  input  wire             clk_i,
  input  wire             rst_ni,
  input  wire [LzW-1:0]   lz_i,
  input  wire [MantW-1:0] mant_i,
  output wire [L_W-1:0]   l_o
);

  // The word: c0 UQ0.Frac (log2(1 + x) < 1), c1 < 2^(Frac - Index + 1)
  // (slope h / ln 2 < 2h), c2 < 2^(Frac - 2 Index) (h^2 / (2 ln 2) < h^2).
  localparam integer REM_W  = MantW - Index;
  localparam integer C0_W   = Frac;
  localparam integer C1_W   = Frac - Index + 1;
  localparam integer C2_W   = Degree == 2 ? Frac - 2 * Index : 1;
  localparam integer WORD_W = C0_W + C1_W + (Degree == 2 ? C2_W : 0);
  localparam integer Y_W    = C0_W + 1;

  wire [WORD_W-1:0] word_q;
  reg  [REM_W-1:0]  r_q;
  reg  [LzW-1:0]    lz_q;
  reg  [LzW-1:0]    lz_q2;
  wire [Y_W-1:0]    y;
  wire [L_W-1:0]    l_d;
  reg  [L_W-1:0]    l_q;

  brdf_prom #(
    .AddrW       (Index),
    .DataW       (WORD_W),
    .MemInitFile (TableFile)
  ) rom (
    .clk_i  (clk_i),
    .rst_ni (rst_ni),
    .addr_i (mant_i[MantW-1 -: Index]),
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

  // y <= 2^Frac and, for c > 0, lz >= 1 or y = 0: L does not wrap.
  assign l_d = {lz_q2, {Frac{1'b0}}} - {{(L_W - Y_W){1'b0}}, y};

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      r_q   <= {REM_W{1'b0}};
      lz_q  <= {LzW{1'b0}};
      lz_q2 <= {LzW{1'b0}};
      l_q   <= {L_W{1'b0}};
    end else begin
      r_q   <= mant_i[REM_W-1:0];
      lz_q  <= lz_i;
      lz_q2 <= lz_q;
      l_q   <= l_d;
    end
  end

  assign l_o = l_q;

endmodule

`default_nettype wire
