// MUL2 of the segmented quadratic (model/golden/brdf/seg_unit.h,
// mul2_stage): P = (C << 28) - qm v + 2^29, exact in 50 bits signed, then
// spec = floor(P / 2^30) clamped to [0, 1.0]; one forces 1.0 and zero 0.
`default_nettype none
`include "brdf_format.vh"

module brdf_seg_mul2 #(
  localparam integer QW   = `BRDF_SEG_Q_BITS,
  localparam integer VW   = `BRDF_SEG_V_BITS,
  localparam integer CBW  = `BRDF_SEG_C_BITS,
  localparam integer PW   = `BRDF_SEG_P_BITS,
  localparam integer OutW = `BRDF_OUT_BITS,
  localparam integer YW   = PW - `BRDF_SEG_OUT_SHIFT  // P >> 30, signed
) (
  input  wire [QW-1:0]   qm_i,
  input  wire [VW-1:0]   v_i,
  input  wire [CBW-1:0]  c0_i,
  input  wire            zero_i,
  input  wire            one_i,
  output reg  [OutW-1:0] spec_o
);

  localparam [PW-1:0]   HALF = {{(PW - 1){1'b0}}, 1'b1} << (`BRDF_SEG_OUT_SHIFT - 1);
  localparam [OutW-1:0] ONE  = {1'b1, {(OutW - 1){1'b0}}};

  // qm v < 2^48 and C << 28 < 2^47: no overflow in PW = 50 bits.
  wire [QW+VW-1:0] qv = qm_i * v_i;
  wire [PW-1:0]    prod = {{(PW - QW - VW){1'b0}}, qv};
  wire [PW-1:0] base = {{(PW - CBW - `BRDF_SEG_C_SHIFT){1'b0}}, c0_i, {`BRDF_SEG_C_SHIFT{1'b0}}};
  wire [PW-1:0] p    = base - prod + HALF;
  wire [YW-1:0] y    = p[PW-1:`BRDF_SEG_OUT_SHIFT];

  always @* begin
    if (one_i)                                spec_o = ONE;
    else if (zero_i || y[YW-1])               spec_o = {OutW{1'b0}};
    else if (y[YW-2:0] > {{(YW - 1 - OutW){1'b0}}, ONE}) spec_o = ONE;
    else                                      spec_o = y[OutW-1:0];
  end

  // The bits below the output's LSB round, through HALF, and are dropped.
  wire unused_low = ^p[`BRDF_SEG_OUT_SHIFT-1:0];

endmodule

`default_nettype wire
