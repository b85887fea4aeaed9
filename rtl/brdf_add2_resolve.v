// ADD2 of the pipelined block, second stage (docs/pipeline.md): the true
// carry into bit S from the low chunks' fit bits (each the complement of
// the chunk's carry out, brdf_add2_chunks), and for either value h of
// it the output bits and the sign that the upper chunks give. Every output
// is a few LUTs of registered chunk results; brdf_spec_select picks by the
// carry a stage later.
`default_nettype none
`include "brdf_format.vh"

module brdf_add2_resolve #(
  parameter  integer OutW = `BRDF_OUT_BITS,
  localparam integer U1_W = OutW - 10
) (
  input  wire            l0_fit_i,
  input  wire [1:0]      l1_fit_i,
  input  wire [1:0]      l2_fit_i,
  input  wire [10:0]     u0_sum0_i,
  input  wire [10:0]     u0_sum1_i,
  input  wire [U1_W:0]   u1_sum0_i,
  input  wire [U1_W:0]   u1_sum1_i,
  input  wire [1:0]      sign_i,
  output wire            carry_o,   // the carry into bit S
  output wire [1:0]      neg_o,     // [h]: the sum is negative, for a carry h into bit S
  output wire [OutW-1:0] bits0_o,   // the output bits for a carry 0 into bit S
  output wire [OutW-1:0] bits1_o    // for a carry 1
);

  // The carries into bits 10 and 20: a chunk carries where it does not fit.
  wire carry_10 = ~l0_fit_i;
  wire carry_20 = ~l1_fit_i[carry_10];

  assign carry_o = ~l2_fit_i[carry_20];

  // U0's carry out picks U1's sum, whose carry out picks the sign.
  wire [U1_W:0] u1_for0 = u0_sum0_i[10] ? u1_sum0_i : u1_sum1_i;
  wire [U1_W:0] u1_for1 = u0_sum1_i[10] ? u1_sum0_i : u1_sum1_i;

  assign neg_o   = {sign_i[~u1_for1[U1_W]], sign_i[~u1_for0[U1_W]]};
  assign bits0_o = {u1_for0[U1_W-1:0], u0_sum0_i[9:0]};
  assign bits1_o = {u1_for1[U1_W-1:0], u0_sum1_i[9:0]};

endmodule

`default_nettype wire
