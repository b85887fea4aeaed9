// MUL2 of the segmented quadratic (model/golden/brdf/seg_unit.h,
// mul2_stage): P = (C << 28) - qm v + 2^29, then spec = floor(P / 2^30)
// clamped to [0, 1.0]; one forces 1.0 and zero 0. Bit for bit that, with
// the subtraction on C's width (below).
`default_nettype none
`include "brdf_format.vh"

module brdf_seg_mul2 #(
  localparam integer QW   = `BRDF_SEG_Q_BITS,
  localparam integer VW   = `BRDF_SEG_V_BITS,
  localparam integer CBW  = `BRDF_SEG_C_BITS,
  localparam integer OutW = `BRDF_OUT_BITS
) (
  input  wire [QW-1:0]   qm_i,
  input  wire [VW-1:0]   v_i,
  input  wire [CBW-1:0]  c0_i,
  input  wire            zero_i,
  input  wire            one_i,
  output reg  [OutW-1:0] spec_o
);

  localparam integer LoW  = `BRDF_SEG_C_SHIFT;         // qm v's bits below C's LSB
  localparam integer HiW  = QW + VW - LoW;              // and those above: 20
  localparam integer DW   = HiW + 2;                    // C - hi + 2, signed
  localparam [OutW-1:0] ONE = {1'b1, {(OutW - 1){1'b0}}};

  // P >> 30 = floor((C 2^28 - qm v + 2^29) / 2^30). With -qm v = ~qm v + 1,
  // ~qm v's low 28 bits plus that 1 carry into bit 28 exactly when qm v's
  // low 28 bits are 0 (lo_0): P's bits from 28 up are C + 2 + ~hi + lo_0,
  // hi the product's bits from 28 up. One adder of C's width with lo_0 as
  // its carry in (the LSB trick below), C + 2 formed beside the multiplier.
  wire [QW+VW-1:0] qv   = qm_i * v_i;
  wire [HiW-1:0]   hi   = qv[QW+VW-1:LoW];
  wire             lo_0 = ~|qv[LoW-1:0];
  wire [DW-1:0]    c_2  = {{(DW - CBW){1'b0}}, c0_i} + {{(DW - 2){1'b0}}, 2'd2};
  wire [DW:0]      sum  = {c_2, 1'b1} + {~{2'b0, hi}, lo_0};
  wire [DW-1:0]    d    = sum[DW:1];
  wire [DW-3:0]    y    = d[DW-1:2];  // signed: P >> 30, at most 2^17

  // y > 1.0 without a comparator's carry chain: a bit above 1.0's, or 1.0's
  // bit with any below it.
  wire above_one = |y[DW-4:OutW] || (y[OutW-1] && |y[OutW-2:0]);

  always @* begin
    if (one_i)                    spec_o = ONE;
    else if (zero_i || y[DW-3])   spec_o = {OutW{1'b0}};
    else if (above_one)           spec_o = ONE;
    else                          spec_o = y[OutW-1:0];
  end

  // d's two lowest bits are the fraction that the floor drops; sum's LSB
  // only carried lo_0 in.
  wire unused_low = ^{d[1:0], sum[0]};

endmodule

`default_nettype wire
