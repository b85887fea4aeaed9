// Adder 1 of the paper's Fig. 1: c^2 - c, with c aligned to the square's
// binary point (c * 2^f). For c in [0, 1] the value lies in [-1/4, 0], i.e.
// the code in [-2^(2f-2), 0], so DIFF_W = 2f - 1 signed bits hold it
// exactly: the bits above are copies of the sign.
`default_nettype none
`include "brdf_format.vh"

module brdf_add1 #(
  parameter  integer CW       = `BRDF_COS_FRAC + 1,  // RG2: UQ1.f
  localparam integer COS_FRAC = CW - 1,
  localparam integer SQ_W     = 2 * CW,               // UQ2.2f
  localparam integer SUB_W    = SQ_W + 1,             // any difference of two SQ_W-bit codes
  localparam integer DIFF_W   = 2 * COS_FRAC - 1      // SQ0.2f, [-2^(2f-2), 0]
) (
  input  wire [SQ_W-1:0]   sq_i,
  input  wire [CW-1:0]     c_i,
  output wire [DIFF_W-1:0] diff_o   // two's complement
);

  wire [SUB_W-1:0] sq_ext    = {1'b0, sq_i};
  wire [SUB_W-1:0] c_aligned = {{(SUB_W - CW - COS_FRAC){1'b0}}, c_i, {COS_FRAC{1'b0}}};
  wire [SUB_W-1:0] diff_full = sq_ext - c_aligned;

  assign diff_o = diff_full[DIFF_W-1:0];

  // Copies of the sign bit diff_full[DIFF_W-1] for every c in [0, 1].
  wire unused_sign_copies = ^diff_full[SUB_W-1:DIFF_W];

endmodule

`default_nettype wire
