// The two pieces of brdf_mul_split joined: x * y = lo + hi * 2^Split, in
// 2F bits. The low Split bits are lo's; the rest is one carry-select add of
// two Chunk-bit chains beside one another (brdf_chunk_add), not one long
// chain: the UP5K's carry chain costs about 0.3 ns a bit.
`default_nettype none

module brdf_mul_join #(
  parameter  integer F     = 16,
  parameter  integer Split = 12,
  localparam integer LO_W  = F + Split,
  localparam integer HI_W  = 2 * F - Split,   // also the width of the sum above Split
  localparam integer CHUNK = HI_W / 2,        // the lower chunk of that sum
  localparam integer TOP_W = HI_W - CHUNK     // its upper chunk
) (
  input  wire [LO_W-1:0] lo_i,
  input  wire [HI_W-1:0] hi_i,
  output wire [2*F-1:0]  prod_o
);

  // lo above Split, widened to the sum's width (its top bits are 0).
  wire [HI_W-1:0]  lo_high = {{(HI_W - F){1'b0}}, lo_i[LO_W-1:Split]};
  wire [CHUNK:0]   low     = {1'b0, lo_high[CHUNK-1:0]} + {1'b0, hi_i[CHUNK-1:0]};
  wire [TOP_W:0]   top0, top1;

  brdf_chunk_add #(
    .W (TOP_W)
  ) top (
    .a_i    (lo_high[HI_W-1:CHUNK]),
    .b_i    (hi_i[HI_W-1:CHUNK]),
    .sum0_o (top0),
    .sum1_o (top1)
  );

  wire [TOP_W:0] top_sum = low[CHUNK] ? top1 : top0;

  assign prod_o = {top_sum[TOP_W-1:0], low[CHUNK-1:0], lo_i[Split-1:0]};

  // x * y < 2^(2F): the last carry is 0.
  wire unused_carry = top_sum[TOP_W];

endmodule

`default_nettype wire
