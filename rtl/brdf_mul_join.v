// The two pieces of brdf_mul_split joined: x * y = lo + hi * 2^Split, in
// 2F bits, in one stage: brdf_join_chunks' two chunks side by side (the
// UP5K's carry chain costs about 0.3 ns a bit), the upper one picked at
// once by brdf_join_select. A squaring stage's second half joins so; MUL1
// registers the chunks between the two.
`default_nettype none

module brdf_mul_join #(
  parameter  integer F     = 16,
  parameter  integer Split = 12,
  localparam integer LO_W  = F + Split,
  localparam integer HI_W  = 2 * F - Split,
  localparam integer LOW_W = Split + HI_W / 2,  // the product's bits below the upper chunk
  localparam integer TOP_W = 2 * F - LOW_W
) (
  input  wire [LO_W-1:0] lo_i,
  input  wire [HI_W-1:0] hi_i,
  output wire [2*F-1:0]  prod_o
);

  wire [LOW_W:0]   low;
  wire [TOP_W-1:0] top0, top1;

  brdf_join_chunks #(
    .F     (F),
    .Split (Split),
    .PW    (2 * F)
  ) chunks (
    .lo_i   (lo_i),
    .hi_i   (hi_i),
    .low_o  (low),
    .top0_o (top0),
    .top1_o (top1)
  );

  brdf_join_select #(
    .LowW (LOW_W),
    .TopW (TOP_W)
  ) pick (
    .low_i  (low),
    .top0_i (top0),
    .top1_i (top1),
    .prod_o (prod_o)
  );

endmodule

`default_nettype wire
