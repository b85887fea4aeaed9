// One chunk of a carry-select adder (the pipelined block, docs/pipeline.md):
// a + b for a carry in of 0 and of 1, each offset by 2^W: the W bits of the
// sum and on top the complement of its carry out, 1 where the sum fits in
// W bits. The carry of 1 is written as {a, 1} + {b, 1}, so that synthesis
// builds two independent carry chains of W bits, not one chain and an
// incrementer behind it: a later stage picks the sum once the carry in is
// known. The offset makes the top bit a LUT at the chain's end (1 + 0 +
// carry), where the register that takes it packs; a carry out taken as it
// is leaves the chain through a cell of its own and a route, about 3 ns
// more on the UP5K.
`default_nettype none

module brdf_chunk_add #(
  parameter integer W = 10
) (
  input  wire [W-1:0] a_i,
  input  wire [W-1:0] b_i,
  output wire [W:0]   sum0_o,  // 2^W + a + b     (mod 2^(W+1))
  output wire [W:0]   sum1_o   // 2^W + a + b + 1 (mod 2^(W+1))
);

  wire [W+1:0] with_one = {1'b1, a_i, 1'b1} + {1'b0, b_i, 1'b1};

  assign sum0_o = {1'b1, a_i} + {1'b0, b_i};
  assign sum1_o = with_one[W+1:1];

  wire unused_low = with_one[0];

endmodule

`default_nettype wire
