// One chunk of a carry-select adder (the pipelined block, docs/pipeline.md):
// a + b for a carry in of 0 and of 1, each with its carry out on top. The
// carry of 1 is written as {a, 1} + {b, 1}, so that synthesis builds two
// independent carry chains of W bits, not one chain and an incrementer
// behind it: a later stage picks the sum once the carry in is known.
`default_nettype none

module brdf_chunk_add #(
  parameter integer W = 10
) (
  input  wire [W-1:0] a_i,
  input  wire [W-1:0] b_i,
  output wire [W:0]   sum0_o,  // a + b
  output wire [W:0]   sum1_o   // a + b + 1
);

  wire [W+1:0] with_one = {1'b0, a_i, 1'b1} + {1'b0, b_i, 1'b1};

  assign sum0_o = {1'b0, a_i} + {1'b0, b_i};
  assign sum1_o = with_one[W+1:1];

  wire unused_low = with_one[0];

endmodule

`default_nettype wire
