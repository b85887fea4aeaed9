// The log2/exp2 pow unit: cos^n(gamma) as a GPU's special-function units
// compute a power, 2^(-n L) with L = -log2 cos(gamma), each of log2 and
// exp2 a table of segments with interpolation of degree 1 or 2. The rival
// of brdf_block, with exactly its ports; docs/pow.md derives the
// arithmetic, and model/golden/brdf/pow_unit.h is its bit-exact
// specification (with the configurations that set the parameters below).
//
//   edge 1      rg1: n, range flag      rg2: c = saturate(cos)
//   edge 2      norm: c = 2^(16 - lz) (1 + m / 2^16), live flag (c > 0); n mapped to 1..1000
//   edges 3-5   log2: L = lz - log2(1 + m / 2^16), UQ5.Log2Frac
//   edge 6      P = n L, Q = round(P) to UQ14.Exp2InFrac
//   edges 7-10  exp2: spec = round(2^(-Q) 2^16), 0 for c = 0 or Q >= 18
//
// The live flag (c > 0) travels with the data and forces spec to 0 when
// low: held in registers that reset to 0, it also makes the outputs 0
// while the pipeline still holds reset values.
//
// Latency LATENCY = 10 clock edges, one result per clock. Every register,
// data included, loads every cycle whether the sample is valid or not and
// resets asynchronously to 0, so the outputs are exactly the function of
// the inputs LATENCY cycles earlier, or 0 and not valid while a reset lies
// in between.
`default_nettype none
`include "brdf_format.vh"

module brdf_pow #(
  parameter integer NW         = `BRDF_N_BITS,    // n: unsigned integer
  parameter integer CosW       = `BRDF_COS_BITS,  // cos: SQ1.f
  parameter integer OutW       = `BRDF_OUT_BITS,  // spec: UQ1.f
  parameter integer Degree     = 1,               // interpolation degree of both tables, 1 or 2
  parameter integer Log2Index  = 5,               // S_L: log2 table index bits
  parameter integer Log2Frac   = 18,              // F_L: fraction bits of L
  parameter integer Exp2InFrac = 13,              // G: fraction bits of Q, < Log2Frac
  parameter integer Exp2Index  = 4,               // S_E: exp2 table index bits
  parameter integer Exp2Frac   = 18,              // F_E: fraction bits of 2^-g, >= 18
  parameter         Log2File   = "",              // $readmemh image of the log2 table
  parameter         Exp2File   = ""               // $readmemh image of the exp2 table
) (
  input  wire            clk_i,
  input  wire            rst_ni,
  input  wire            in_valid_i,
  input  wire [NW-1:0]   n_i,
  input  wire [CosW-1:0] cos_i,
  output wire            out_valid_o,
  output wire [OutW-1:0] spec_o,
  output wire            range_err_o
);

  localparam integer LATENCY  = 10;
  localparam integer COS_FRAC = CosW - 2;          // f: sign + 1 integer bit
  localparam integer RG2_W    = COS_FRAC + 1;      // c: UQ1.f
  localparam integer LZ_W     = 5;                 // lz: 0 .. f
  localparam integer L_W      = LZ_W + Log2Frac;   // L <= f = 16: UQ5.F_L
  localparam integer P_W      = NW + L_W;          // n L, exact
  localparam integer DROP     = Log2Frac - Exp2InFrac;
  localparam integer Q_W      = P_W - DROP;        // round(n L) to UQ.G
  localparam [NW-1:0] N_MIN   = `BRDF_N_MIN;
  localparam [NW-1:0] N_MAX   = `BRDF_N_MAX;
  localparam [P_W-1:0] P_HALF = {{(P_W - 1){1'b0}}, 1'b1} << (DROP - 1);

  // Edge 1: RG1, RG2
  wire [NW-1:0]    n_q;
  wire             range_err_q1;
  wire [RG2_W-1:0] c_q;

  brdf_rg1 #(
    .NW (NW)
  ) rg1 (
    .clk_i       (clk_i),
    .rst_ni      (rst_ni),
    .n_i         (n_i),
    .n_o         (n_q),
    .range_err_o (range_err_q1)
  );

  brdf_rg2 #(
    .CosW (CosW)
  ) rg2 (
    .clk_i  (clk_i),
    .rst_ni (rst_ni),
    .cos_i  (cos_i),
    .c_o    (c_q)
  );

  // Edge 2: NORM, and n as it is used: 0 as 1, above 1000 as 1000.
  wire [LZ_W-1:0]     lz_d;
  wire [COS_FRAC-1:0] mant_d;
  wire                live_d;
  reg  [NW-1:0]       n_map_d;
  reg  [LZ_W-1:0]     lz_q2;
  reg  [COS_FRAC-1:0] mant_q2;
  reg                 live_q2;
  reg  [NW-1:0]       n_q2;

  brdf_pow_norm #(
    .CW  (RG2_W),
    .LzW (LZ_W)
  ) norm (
    .c_i    (c_q),
    .lz_o   (lz_d),
    .mant_o (mant_d),
    .live_o (live_d)
  );

  always @* begin
    if (n_q < N_MIN)      n_map_d = N_MIN;
    else if (n_q > N_MAX) n_map_d = N_MAX;
    else                  n_map_d = n_q;
  end

  // Edges 3-5: LOG2; n and the live flag (c > 0) alongside.
  wire [L_W-1:0] l_q5;
  reg  [NW-1:0]  n_q3, n_q4, n_q5;
  reg            live_q3, live_q4, live_q5;

  brdf_pow_log2 #(
    .Degree    (Degree),
    .Index     (Log2Index),
    .Frac      (Log2Frac),
    .TableFile (Log2File),
    .MantW     (COS_FRAC),
    .LzW       (LZ_W)
  ) log2 (
    .clk_i  (clk_i),
    .rst_ni (rst_ni),
    .lz_i   (lz_q2),
    .mant_i (mant_q2),
    .l_o    (l_q5)
  );

  // Edge 6: MUL and RND. n L < 1000 * 16.0 < 2^14 needs no more than P_W.
  wire [P_W-1:0] p_d = {{L_W{1'b0}}, n_q5} * {{NW{1'b0}}, l_q5};
  wire [P_W-1:0] p_half = p_d + P_HALF;
  reg  [Q_W-1:0] q_q6;
  reg            live_q6;

  // Edges 7-10: EXP2.
  brdf_pow_exp2 #(
    .Degree    (Degree),
    .InFrac    (Exp2InFrac),
    .Index     (Exp2Index),
    .Frac      (Exp2Frac),
    .TableFile (Exp2File),
    .QW        (Q_W),
    .OutW      (OutW)
  ) exp2 (
    .clk_i  (clk_i),
    .rst_ni (rst_ni),
    .q_i    (q_q6),
    .live_i (live_q6),
    .spec_o (spec_o)
  );

  // The valid and range flags, LATENCY edges (rg1 holds the first range flag).
  reg [LATENCY-1:0] valid_q;
  reg [LATENCY-2:0] range_err_q;

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      lz_q2       <= {LZ_W{1'b0}};
      mant_q2     <= {COS_FRAC{1'b0}};
      live_q2     <= 1'b0;
      n_q2        <= {NW{1'b0}};
      n_q3        <= {NW{1'b0}};
      n_q4        <= {NW{1'b0}};
      n_q5        <= {NW{1'b0}};
      live_q3     <= 1'b0;
      live_q4     <= 1'b0;
      live_q5     <= 1'b0;
      q_q6        <= {Q_W{1'b0}};
      live_q6     <= 1'b0;
      valid_q     <= {LATENCY{1'b0}};
      range_err_q <= {(LATENCY - 1){1'b0}};
    end else begin
      lz_q2       <= lz_d;
      mant_q2     <= mant_d;
      live_q2     <= live_d;
      n_q2        <= n_map_d;
      n_q3        <= n_q2;
      n_q4        <= n_q3;
      n_q5        <= n_q4;
      live_q3     <= live_q2;
      live_q4     <= live_q3;
      live_q5     <= live_q4;
      q_q6        <= p_half[P_W-1:DROP];
      live_q6     <= live_q5;
      valid_q     <= {valid_q[LATENCY-2:0], in_valid_i};
      range_err_q <= {range_err_q[LATENCY-3:0], range_err_q1};
    end
  end

  assign out_valid_o = valid_q[LATENCY-1];
  assign range_err_o = range_err_q[LATENCY-2];

  // Dropped by the rounding of P.
  wire unused_bits = ^p_half[DROP-1:0];

endmodule

`default_nettype wire
