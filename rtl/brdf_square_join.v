// A squaring stage of the pipelined block, its second half (docs/pipeline.md):
// y^2 from the two pieces of brdf_mul_split (y' = y below 1.0, y'^2 = lo + hi
// 2^12), rounded to nearest back to UQ1.f as brdf_square does, and used
// only when the PROM's j reaches this stage. y = 1.0 has y' = 0: its square
// is 1.0, as in brdf_square.
`default_nettype none
`include "brdf_format.vh"

// Its parameters are brdf_square's: y's width CW, j's width JW, and the
// Stage that squares when j >= Stage.
module brdf_square_join #(
  parameter integer CW = `BRDF_OUT_BITS, parameter integer JW = 1, parameter integer Stage = 1
) (
  input  wire [CW+10:0]  lo_i,  // y' * y'[11:0]
  input  wire [CW+2:0]   hi_i,  // y' * y'[15:12]
  input  wire [CW-1:0]   y_i,   // UQ1.f, the y of the pieces
  input  wire [JW-1:0]   j_i,
  output wire [CW-1:0]   y_o    // UQ1.f
);

  localparam integer FRAC = CW - 1;

  localparam [2*FRAC-1:0] HALF  = {{FRAC{1'b0}}, 1'b1, {(FRAC - 1){1'b0}}};
  localparam [JW-1:0]     STAGE = Stage[JW-1:0];
  localparam [CW-1:0]     ONE   = {1'b1, {FRAC{1'b0}}};

  wire [2*FRAC-1:0] sq;
  wire [2*FRAC:0]   sq_half = {1'b0, sq} + {1'b0, HALF};
  wire [CW-1:0]     rnd     = y_i[FRAC] ? ONE : sq_half[FRAC +: CW];

  brdf_mul_join #(
    .F     (FRAC),
    .Split (12)
  ) mul (
    .lo_i   (lo_i),
    .hi_i   (hi_i),
    .prod_o (sq)
  );

  assign y_o = (j_i >= STAGE) ? rnd : y_i;

  // Below FRAC: dropped by the rounding.
  wire unused_bits = ^sq_half[FRAC-1:0];

endmodule

`default_nettype wire
