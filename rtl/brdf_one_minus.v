// ADD1 of the pipelined block (docs/pipeline.md): e = 1.0 - c. The paper's
// ADD1 forms c^2 - c after MUL1; the pipelined block forms c (1 - c), the
// same magnitude, with the subtraction first, on CW bits instead of 2f + 2.
// In two chunks beside one another: the low byte borrows exactly when it is
// not 0, and the upper bits take 1.0 - c's upper bits for no borrow, their
// complement (no chain) for one.
`default_nettype none
`include "brdf_format.vh"

module brdf_one_minus #(
  parameter  integer CW   = `BRDF_COS_FRAC + 1,  // c and e: UQ1.f
  localparam integer HI_W = CW - 8
) (
  input  wire [CW-1:0] c_i,  // 0 .. 1.0
  output wire [CW-1:0] e_o   // 1.0 - c: 0 .. 1.0
);

  localparam [HI_W-1:0] ONE_HI = {1'b1, {(HI_W - 1){1'b0}}};

  wire [7:0]      low     = 8'd0 - c_i[7:0];
  wire            borrow  = |c_i[7:0];
  // c below 1.0 when the low byte is not 0: its top bit is 0.
  wire [HI_W-1:0] high    = borrow ? {1'b0, ~c_i[CW-2:8]} : ONE_HI - c_i[CW-1:8];

  assign e_o = {high, low};

endmodule

`default_nettype wire
