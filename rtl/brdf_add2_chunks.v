// ADD2 of the pipelined block, second half, first stage (docs/pipeline.md):
// the carry-save pair of brdf_add2_csa added in chunks of at most 10 bits,
// each chunk for a carry in of 0 and of 1 (brdf_chunk_add), so that no
// carry chain is longer than a chunk. Of the sum only the sign and the
// output bits [S + OutW - 1 : S] are needed, the bits below S only for
// their carry:
//   L0 [9:0], L1 [19:10], L2 [S-1:20]   carry out only (L0: carry in 0)
//   U0 [S+9:S], U1 [S+OutW-1:S+10]      sum and carry out
//   U2 [ProdW-1:S+OutW]                 its top bit, the sign
// Each carry out is kept as its complement, `fit` (the chunk's sum fits in
// its bits), the top bit of the sum offset by 2^W: a LUT at the chain's
// end into which the register packs (brdf_chunk_add). brdf_add2_resolve
// picks the chunks' true carries a stage later.
`default_nettype none
`include "brdf_format.vh"

module brdf_add2_chunks #(
  parameter  integer ProdW = 1 + `BRDF_A_WORD + 2 * `BRDF_COS_FRAC - 1,
  parameter  integer S     = `BRDF_A_FRAC + `BRDF_COS_FRAC,  // sum fraction - output fraction
  parameter  integer OutW  = `BRDF_OUT_BITS,
  localparam integer L2_W  = S - 20,
  localparam integer U1_W  = OutW - 10,
  localparam integer U2_W  = ProdW - S - OutW
) (
  input  wire [ProdW-1:0] sum_i,
  input  wire [ProdW-1:0] carry_i,
  output wire             l0_fit_o,        // no carry out of L0
  output wire [1:0]       l1_fit_o,        // of L1, [h] for a carry in of h
  output wire [1:0]       l2_fit_o,        // of L2
  output wire [10:0]      u0_sum0_o,       // U0 and its fit bit, carry in 0
  output wire [10:0]      u0_sum1_o,       // carry in 1
  output wire [U1_W:0]    u1_sum0_o,       // U1 and its fit bit
  output wire [U1_W:0]    u1_sum1_o,
  output wire [1:0]       sign_o           // the top bit of U2, [h] for a carry in of h
);

  wire [10:0]     l0 = {1'b1, sum_i[9:0]} + {1'b0, carry_i[9:0]};
  wire [10:0]     l1_0, l1_1;
  wire [L2_W:0]   l2_0, l2_1;
  wire [U2_W:0]   u2_0, u2_1;

  brdf_chunk_add #(.W (10)) l1 (
    .a_i (sum_i[19:10]), .b_i (carry_i[19:10]), .sum0_o (l1_0), .sum1_o (l1_1)
  );
  brdf_chunk_add #(.W (L2_W)) l2 (
    .a_i (sum_i[S-1:20]), .b_i (carry_i[S-1:20]), .sum0_o (l2_0), .sum1_o (l2_1)
  );
  brdf_chunk_add #(.W (10)) u0 (
    .a_i (sum_i[S+9:S]), .b_i (carry_i[S+9:S]), .sum0_o (u0_sum0_o), .sum1_o (u0_sum1_o)
  );
  brdf_chunk_add #(.W (U1_W)) u1 (
    .a_i (sum_i[S+OutW-1:S+10]), .b_i (carry_i[S+OutW-1:S+10]),
    .sum0_o (u1_sum0_o), .sum1_o (u1_sum1_o)
  );
  brdf_chunk_add #(.W (U2_W)) u2 (
    .a_i (sum_i[ProdW-1:S+OutW]), .b_i (carry_i[ProdW-1:S+OutW]), .sum0_o (u2_0), .sum1_o (u2_1)
  );

  assign l0_fit_o = l0[10];
  assign l1_fit_o = {l1_1[10], l1_0[10]};
  assign l2_fit_o = {l2_1[L2_W], l2_0[L2_W]};
  assign sign_o   = {u2_1[U2_W - 1], u2_0[U2_W - 1]};

  // Below the fit bits: the low chunks' sums are not needed, U2 only for its
  // top bit (the carry out of the sum's top bit is dropped, mod 2^ProdW).
  wire unused_bits = ^{l0[9:0], l1_0[9:0], l1_1[9:0], l2_0[L2_W-1:0], l2_1[L2_W-1:0],
                       u2_0[U2_W], u2_0[U2_W-2:0], u2_1[U2_W], u2_1[U2_W-2:0]};

endmodule

`default_nettype wire
