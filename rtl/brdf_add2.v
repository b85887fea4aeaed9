// Adder 2 of the paper's Fig. 1: a*(c^2 - c) + c, with c aligned to the
// product's binary point (c * 2^(AF+f)), and in the same adder the rounding
// half of the output LSB, 2^(AF+f-1): c has zeros below that point, so the
// half is one constant bit of the same operand and costs no logic.
// The sum is at most 2^(AF+2f) + 2^(AF+f-1) (the product is <= 0): it fits
// the product's width.
`default_nettype none
`include "brdf_format.vh"

module brdf_add2 #(
  parameter  integer ProdW    = 1 + `BRDF_A_WORD + 2 * `BRDF_COS_FRAC - 1,
  parameter  integer CW       = `BRDF_COS_FRAC + 1,  // RG2: UQ1.f
  parameter  integer AFrac    = `BRDF_A_FRAC,
  localparam integer COS_FRAC = CW - 1,
  localparam integer SHIFT    = AFrac + COS_FRAC,   // product fraction - output fraction
  localparam integer PAD_W    = ProdW - CW - SHIFT  // zeros above c in the aligned operand
) (
  input  wire [ProdW-1:0] prod_i,  // two's complement, SQ.(AF+2f)
  input  wire [CW-1:0]    c_i,     // UQ1.f
  output wire [ProdW-1:0] sum_o    // two's complement, SQ.(AF+2f)
);

  // c * 2^SHIFT + 2^(SHIFT-1)
  wire [ProdW-1:0] c_and_half = {{PAD_W{1'b0}}, c_i, 1'b1, {(SHIFT - 1){1'b0}}};

  assign sum_o = prod_i + c_and_half;

endmodule

`default_nettype wire
