// One squaring stage of the accuracy knob (docs/accuracy.md): y squared
// exactly by a MUL1 (UQ1.f * UQ1.f = UQ2.2f), rounded to nearest back to
// UQ1.f by adding half an output LSB and dropping f bits, and used only when
// the PROM's j reaches this stage; otherwise y passes through.
// y <= 1.0 gives y^2 + 2^(f-1) < 2^(2f+1): the sum fits SQ_W bits, its top
// bit is 0 and the result is at most 1.0, so no saturation is needed.
`default_nettype none
`include "brdf_format.vh"

module brdf_square #(
  parameter  integer CW    = `BRDF_OUT_BITS,  // y: UQ1.f
  parameter  integer JW    = 1,               // j: the number of stages that square
  parameter  integer Stage = 1,               // this stage squares when j >= Stage
  localparam integer FRAC  = CW - 1,
  localparam integer SQ_W  = 2 * CW           // y^2: UQ2.2f
) (
  input  wire [CW-1:0] y_i,  // UQ1.f
  input  wire [JW-1:0] j_i,
  output wire [CW-1:0] y_o   // UQ1.f
);

  localparam [SQ_W-1:0] HALF  = {{(SQ_W - FRAC){1'b0}}, 1'b1, {(FRAC - 1){1'b0}}};
  localparam [JW-1:0]   STAGE = Stage[JW-1:0];

  wire [SQ_W-1:0] sq;
  wire [SQ_W-1:0] sq_half = sq + HALF;
  wire [CW-1:0]   rnd     = sq_half[FRAC +: CW];

  brdf_mul1 #(
    .CW (CW)
  ) mul (
    .c_i  (y_i),
    .sq_o (sq)
  );

  assign y_o = (j_i >= STAGE) ? rnd : y_i;

  // Below FRAC: dropped by the rounding. The top bit: always 0 (see above).
  wire unused_bits = ^{sq_half[FRAC-1:0], sq_half[SQ_W-1:FRAC+CW]};

endmodule

`default_nettype wire
