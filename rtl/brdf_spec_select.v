// CLAMP of the pipelined block (docs/pipeline.md): of the two candidates of
// brdf_add2_resolve the one of the true carry, and 0 where that sum is
// negative, as the paper's clamp (brdf_clamp.v). The sum holds the rounding
// half already: its bits are the rounded output.
`default_nettype none
`include "brdf_format.vh"

module brdf_spec_select #(
  parameter integer OutW = `BRDF_OUT_BITS
) (
  input  wire            carry_i,
  input  wire [1:0]      neg_i,
  input  wire [OutW-1:0] bits0_i,
  input  wire [OutW-1:0] bits1_i,
  output wire [OutW-1:0] spec_o
);

  wire [OutW-1:0] bits = carry_i ? bits1_i : bits0_i;

  assign spec_o = neg_i[carry_i] ? {OutW{1'b0}} : bits;

endmodule

`default_nettype wire
