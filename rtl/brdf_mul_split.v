// A product of two F-bit codes as two registered pieces (the pipelined
// block, docs/pipeline.md): lo = x * y[Split-1:0] and hi = x * y[F-1:Split],
// x * y = lo + hi * 2^Split. Each piece is at most 16 x 12 bits: one SB_MAC16
// of the UP5K, or a LUT multiplier short enough for the HX8K's clock.
`default_nettype none

module brdf_mul_split #(
  parameter  integer F     = 16,
  parameter  integer Split = 12,
  localparam integer LO_W  = F + Split,
  localparam integer HI_W  = 2 * F - Split
) (
  input  wire [F-1:0]    x_i,
  input  wire [F-1:0]    y_i,
  output wire [LO_W-1:0] lo_o,
  output wire [HI_W-1:0] hi_o
);

  assign lo_o = {{Split{1'b0}}, x_i} * {{F{1'b0}}, y_i[Split-1:0]};
  assign hi_o = {{(F - Split){1'b0}}, x_i} * {{F{1'b0}}, y_i[F-1:Split]};

endmodule

`default_nettype wire
