// Multiplier 2 of the paper's Fig. 1: a * (c^2 - c). The PROM word a is
// unsigned, zero-extended by one bit to a signed operand; the product of a
// (1 + AW)-bit and a DiffW-bit signed number is exact in 1 + AW + DiffW bits.
`default_nettype none
`include "brdf_format.vh"

module brdf_mul2 #(
  parameter  integer AW     = `BRDF_A_WORD,
  parameter  integer DiffW  = 2 * `BRDF_COS_FRAC - 1,
  localparam integer PROD_W = 1 + AW + DiffW
) (
  input  wire [AW-1:0]     a_i,     // UQ(AW-AF).AF
  input  wire [DiffW-1:0]  diff_i,  // two's complement, <= 0
  output wire [PROD_W-1:0] prod_o   // two's complement, <= 0
);

  // Both operands extended to the product width, a with zeros (unsigned),
  // diff with its sign, so that the truncated product is the exact one.
  wire signed [PROD_W-1:0] a_ext    = $signed({{(1 + DiffW){1'b0}}, a_i});
  wire signed [PROD_W-1:0] diff_ext = $signed({{(1 + AW){diff_i[DiffW-1]}}, diff_i});

  assign prod_o = a_ext * diff_ext;

endmodule

`default_nettype wire
