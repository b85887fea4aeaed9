// MUL1's pieces joined, second stage (the pipelined block, docs/pipeline.md):
// the product from brdf_join_chunks' registers, its upper chunk picked by
// the lower chunk's carry out. One LUT a bit, in front of MUL2.
`default_nettype none

module brdf_join_select #(
  parameter integer LowW = 22,  // Split + CHUNK of brdf_join_chunks
  parameter integer TopW = 9
) (
  input  wire [LowW:0]      low_i,   // {no carry out of the lower chunk, the low bits}
  input  wire [TopW-1:0]    top0_i,  // the upper chunk for a carry in of 0
  input  wire [TopW-1:0]    top1_i,  // for a carry in of 1
  output wire [LowW+TopW-1:0] prod_o
);

  assign prod_o = {low_i[LowW] ? top0_i : top1_i, low_i[LowW-1:0]};

endmodule

`default_nettype wire
