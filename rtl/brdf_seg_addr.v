// ADDR of the segmented quadratic (docs/seg.md; model/golden/brdf/seg_unit.h,
// address_stage): from RG's n' (1..1000) and s = 1 - c, the PROM address of
// n's set and u's segment, v = u - U_segment, and the flags that force the
// result.
//
//   x = n' (s mod 2^16) = u 2^16
//   segment = #{i in 1..7 : x >= U_i}, the boundaries U_i multiples of 1/8
//   (x >= K_i << 13: a compare of x's top bits with a constant)
//   v = ((x - U_segment) >> 1) mod 2^16: x's low bits below the boundary
//   resolution pass through; only the 4 bits above them are subtracted
//   set = n' below 64, else 64 + 8 (e - 6) + m: e n's leading one, m the
//   3 bits below it
// zero: c = 0 (s = 1.0, which the multiplier does not see) or u >= U_8;
// one: c = 1.0.
`default_nettype none
`include "brdf_format.vh"

module brdf_seg_addr #(
  localparam integer NW    = `BRDF_N_BITS,
  localparam integer CW    = `BRDF_COS_FRAC + 1,
  localparam integer SW    = `BRDF_SEG_S_BITS,
  localparam integer XW    = `BRDF_SEG_X_BITS,
  localparam integer KS    = `BRDF_SEG_BOUNDARY_SHIFT,
  localparam integer TW    = XW - KS,               // x's top bits, in 1/8 of u
  localparam integer VW    = `BRDF_SEG_V_BITS,
  localparam integer SETW  = `BRDF_SEG_SET_BITS,
  localparam integer SEGW  = `BRDF_SEG_SEG_BITS,
  localparam integer AddrW = SETW + SEGW
) (
  input  wire [NW-1:0]    n_i,     // RG: n' in 1..1000
  input  wire [CW-1:0]    s_i,     // RG: 1 - c, UQ1.16
  output wire [AddrW-1:0] addr_o,
  output wire [VW-1:0]    v_o,     // UQ1.15
  output wire             zero_o,
  output wire             one_o
);

  localparam [TW-1:0] K1 = `BRDF_SEG_BOUNDARY_1;
  localparam [TW-1:0] K2 = `BRDF_SEG_BOUNDARY_2;
  localparam [TW-1:0] K3 = `BRDF_SEG_BOUNDARY_3;
  localparam [TW-1:0] K4 = `BRDF_SEG_BOUNDARY_4;
  localparam [TW-1:0] K5 = `BRDF_SEG_BOUNDARY_5;
  localparam [TW-1:0] K6 = `BRDF_SEG_BOUNDARY_6;
  localparam [TW-1:0] K7 = `BRDF_SEG_BOUNDARY_7;
  localparam [TW-1:0] K8 = `BRDF_SEG_BOUNDARY_8;
  // v's bits above x's low KS bits: every segment is at most 2.0 wide.
  localparam integer VHW = VW + `BRDF_SEG_V_SHIFT - KS;

  wire [XW-1:0] x   = n_i * s_i[SW-1:0];
  wire [TW-1:0] top = x[XW-1:KS];

  // The boundaries rise, so the boundaries reached are a thermometer code
  // and the segment is its count, read off without an adder.
  wire [7:1] t = {top >= K7, top >= K6, top >= K5, top >= K4, top >= K3, top >= K2, top >= K1};
  wire [SEGW-1:0] seg = {t[4], t[6] | (t[2] & ~t[4]),
                         t[7] | (t[5] & ~t[6]) | (t[3] & ~t[4]) | (t[1] & ~t[2])};
  reg  [TW-1:0] k_seg;
  always @* begin
    case (seg)
      3'd0:    k_seg = {TW{1'b0}};
      3'd1:    k_seg = K1;
      3'd2:    k_seg = K2;
      3'd3:    k_seg = K3;
      3'd4:    k_seg = K4;
      3'd5:    k_seg = K5;
      3'd6:    k_seg = K6;
      default: k_seg = K7;
    endcase
  end
  wire [TW-1:0]  top_rel = top - k_seg;
  wire [VHW-1:0] v_hi    = top_rel[VHW-1:0];

  // The set: n' itself below 64, else from its leading one (6..9). Written
  // for 64 exact sets and 3 group bits; brdf_seg stops on other formats.
  reg [SETW-1:0] set_id;
  always @* begin
    if (n_i[9])      set_id = {4'b1011, n_i[8:6]};  // 64 + 24 + m
    else if (n_i[8]) set_id = {4'b1010, n_i[7:5]};  // 64 + 16 + m
    else if (n_i[7]) set_id = {4'b1001, n_i[6:4]};  // 64 +  8 + m
    else if (n_i[6]) set_id = {4'b1000, n_i[5:3]};  // 64 +  0 + m
    else               set_id = n_i[SETW-1:0];
  end

  assign addr_o = {set_id, seg};
  assign v_o    = {v_hi, x[KS-1:`BRDF_SEG_V_SHIFT]};
  assign zero_o = s_i[CW-1] || top >= K8;
  assign one_o  = ~|s_i;

  // The top bits of top_rel beyond v, and x's lowest bit, are dropped.
  wire unused_bits = ^{top_rel[TW-1:VHW], x[`BRDF_SEG_V_SHIFT-1:0]};

endmodule

`default_nettype wire
