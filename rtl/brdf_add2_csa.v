// ADD2 of the pipelined block, first half (docs/pipeline.md): the paper's
// sum c + 1/2 LSB + a (c^2 - c) = W - P, W = c 2^S + 2^(S-1), P = a c (1 - c)
// from the four pieces of brdf_mul2_split, kept as two vectors whose sum
// (mod 2^ProdW) is the paper's ADD2 output, bit for bit. No carry chain:
// -P = ~X + ~Y + ~Z + 3 with X = p11 2^(H+16) + p00 (p00 < 2^(H+16): the
// two do not overlap), Y = p10 2^H, Z = p01 2^16, and two rows of full adders
// (sum = XOR, carry = majority) reduce W + 3, ~X, ~Y, ~Z to two.
`default_nettype none
`include "brdf_format.vh"

module brdf_add2_csa #(
  parameter  integer AW    = `BRDF_A_WORD,
  parameter  integer CW    = `BRDF_COS_FRAC + 1,       // c: UQ1.f
  parameter  integer AFrac = `BRDF_A_FRAC,
  localparam integer FRAC  = CW - 1,
  localparam integer ProdW = 1 + AW + 2 * FRAC - 1,    // the paper's ADD2 width
  localparam integer S     = AFrac + FRAC,             // its fraction bits - f
  localparam integer H     = AW / 2,
  localparam integer P0_W  = H + 16,
  localparam integer P1_W  = H + 2 * FRAC - 1 - 16
) (
  input  wire [P0_W-1:0]  p00_i,
  input  wire [P1_W-1:0]  p01_i,
  input  wire [P0_W-1:0]  p10_i,
  input  wire [P1_W-1:0]  p11_i,
  input  wire [CW-1:0]    c_i,
  output wire [ProdW-1:0] sum_o,
  output wire [ProdW-1:0] carry_o
);

  // c 2^S + 2^(S-1) + 3: c's bits above S, the half below, and the three
  // ones of the three two's complements.
  wire [ProdW-1:0] w = {{(ProdW - CW - S){1'b0}}, c_i, 1'b1, {(S - 3){1'b0}}, 2'b11};
  wire [ProdW-1:0] x = {{(ProdW - P0_W - P1_W){1'b0}}, p11_i, p00_i};
  wire [ProdW-1:0] y = {{(ProdW - H - P0_W){1'b0}}, p10_i, {H{1'b0}}};
  wire [ProdW-1:0] z = {{(ProdW - 16 - P1_W){1'b0}}, p01_i, 16'b0};

  // Row 1: ~x + ~y + ~z = s1 + k1. Row 2: s1 + k1 + w = sum + carry.
  wire [ProdW-1:0] nx = ~x, ny = ~y, nz = ~z;
  wire [ProdW-1:0] s1 = nx ^ ny ^ nz;
  wire [ProdW-1:0] k1 = {(nx[ProdW-2:0] & ny[ProdW-2:0]) | (nx[ProdW-2:0] & nz[ProdW-2:0]) |
                         (ny[ProdW-2:0] & nz[ProdW-2:0]), 1'b0};

  assign sum_o   = s1 ^ k1 ^ w;
  assign carry_o = {(s1[ProdW-2:0] & k1[ProdW-2:0]) | (s1[ProdW-2:0] & w[ProdW-2:0]) |
                    (k1[ProdW-2:0] & w[ProdW-2:0]), 1'b0};

endmodule

`default_nettype wire
