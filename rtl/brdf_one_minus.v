// ADD1 of the pipelined block (docs/pipeline.md): e = 1.0 - c. The paper's
// ADD1 forms c^2 - c after MUL1; the pipelined block forms c (1 - c), the
// same magnitude, with the subtraction first, on CW bits instead of 2f + 2.
// As one carry chain straight from c's register: 1.0 - c = ~(c - 1) + 1.0
// (mod 2^CW), and c - 1 adds the constant of all ones, so that no cell
// inverts c in front of the chain; the complement after it is each sum
// bit's own LUT, into which e's register packs.
`default_nettype none
`include "brdf_format.vh"

module brdf_one_minus #(
  parameter integer CW = `BRDF_COS_FRAC + 1  // c and e: UQ1.f
) (
  input  wire [CW-1:0] c_i,  // 0 .. 1.0
  output wire [CW-1:0] e_o   // 1.0 - c: 0 .. 1.0
);

  wire [CW-1:0] c_less_one = c_i + {CW{1'b1}};  // c - 1 (mod 2^CW)

  // ~(c - 1) = -c; adding 1.0 flips its top bit.
  assign e_o = {c_less_one[CW-1], ~c_less_one[CW-2:0]};

endmodule

`default_nettype wire
