// MUL1's pieces joined, first stage (the pipelined block, docs/pipeline.md):
// x * y = lo + hi * 2^Split, of which the low PW bits are kept. The low
// Split bits are lo's; above them the sum of lo and hi in two chunks side
// by side, each one carry chain: the lower chunk (CHUNK bits) with its
// carry out, the upper one (the rest) for a carry in of 0 and of 1
// (brdf_chunk_add). brdf_join_select picks the upper chunk a stage later,
// in front of MUL2, so that no chain here has a multiplexer behind it.
`default_nettype none

module brdf_join_chunks #(
  parameter  integer F     = 16,
  parameter  integer Split = 12,
  parameter  integer PW    = 2 * F - 1,       // the product's bits kept: x * y < 2^PW
  localparam integer LO_W  = F + Split,
  localparam integer HI_W  = 2 * F - Split,   // also the width of the sum above Split
  localparam integer CHUNK = HI_W / 2,        // the lower chunk of that sum
  localparam integer TOP_W = PW - Split - CHUNK  // its upper chunk, up to bit PW - 1
) (
  input  wire [LO_W-1:0]        lo_i,
  input  wire [HI_W-1:0]        hi_i,
  output wire [Split+CHUNK:0]   low_o,   // the product's low Split + CHUNK bits, and on top
                                         // the complement of the lower chunk's carry out
  output wire [TOP_W-1:0]       top0_o,  // the upper chunk for a carry in of 0
  output wire [TOP_W-1:0]       top1_o   // for a carry in of 1
);

  // lo above Split and hi, widened to one bit more than the sum's width
  // (their top bits are 0), so that the bits above the chunks are never an
  // empty range.
  wire [HI_W:0]    lo_high = {{(HI_W + 1 - F){1'b0}}, lo_i[LO_W-1:Split]};
  wire [HI_W:0]    hi_ext  = {1'b0, hi_i};
  // 2^CHUNK + the lower chunk: on top 1 where it has no carry out
  // (brdf_chunk_add: the register packs with the chain's last LUT).
  wire [CHUNK:0]   low     = {1'b1, lo_high[CHUNK-1:0]} + {1'b0, hi_ext[CHUNK-1:0]};
  wire [TOP_W:0]   top0, top1;

  brdf_chunk_add #(
    .W (TOP_W)
  ) top (
    .a_i    (lo_high[CHUNK +: TOP_W]),
    .b_i    (hi_ext[CHUNK +: TOP_W]),
    .sum0_o (top0),
    .sum1_o (top1)
  );

  assign low_o  = {low, lo_i[Split-1:0]};
  assign top0_o = top0[TOP_W-1:0];
  assign top1_o = top1[TOP_W-1:0];

  // x * y < 2^PW: the bits of the sum from PW up are 0, and so are hi's
  // there; the upper chunk's carry out (its complement on top) too.
  wire unused_bits = ^{top0[TOP_W], top1[TOP_W], lo_high[HI_W:CHUNK+TOP_W],
                       hi_ext[HI_W:CHUNK+TOP_W]};

endmodule

`default_nettype wire
