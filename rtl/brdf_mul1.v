// Multiplier 1 of the paper's Fig. 1: squares RG2. UQ1.f * UQ1.f = UQ2.2f,
// exact in twice the input width (the value is at most 1.0).
`default_nettype none
`include "brdf_format.vh"

module brdf_mul1 #(
  parameter  integer CW   = `BRDF_COS_FRAC + 1,  // RG2: UQ1.f
  localparam integer SQ_W = 2 * CW
) (
  input  wire [CW-1:0]   c_i,
  output wire [SQ_W-1:0] sq_o
);

  assign sq_o = {{CW{1'b0}}, c_i} * {{CW{1'b0}}, c_i};

endmodule

`default_nettype wire
