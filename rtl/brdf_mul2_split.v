// MUL2 of the pipelined block (docs/pipeline.md) as four registered pieces:
// a * m with a = a_hi 2^H + a_lo (H = AW / 2 bits each) and m = m_hi 2^16 +
// m_lo, m = c (1 - c) in UQ0.2f (at most 1/4, 2f - 1 bits):
//   a * m = p00 + p10 2^H + p01 2^16 + p11 2^(H+16),  pij = a_i * m_j.
// Each piece is at most 12 x 16 bits: one SB_MAC16 of the UP5K, or a LUT
// multiplier of twelve rows on the HX8K.
`default_nettype none
`include "brdf_format.vh"

module brdf_mul2_split #(
  parameter  integer AW   = `BRDF_A_WORD,
  parameter  integer MW   = 2 * `BRDF_COS_FRAC - 1,  // m: 0 .. 2^(MW-1)
  localparam integer H    = AW / 2,                   // a_lo's bits
  localparam integer ML   = 16,                       // m_lo's bits
  localparam integer MH   = MW - ML,                  // m_hi's bits
  localparam integer P0_W = H + ML,                   // p00, p10
  localparam integer P1_W = H + MH                    // p01, p11
) (
  input  wire [AW-1:0]   a_i,
  input  wire [MW-1:0]   m_i,
  output wire [P0_W-1:0] p00_o,  // a_lo * m_lo
  output wire [P1_W-1:0] p01_o,  // a_lo * m_hi
  output wire [P0_W-1:0] p10_o,  // a_hi * m_lo
  output wire [P1_W-1:0] p11_o   // a_hi * m_hi
);

  wire [H-1:0]  a_lo = a_i[H-1:0];
  wire [H-1:0]  a_hi = a_i[AW-1:H];
  wire [ML-1:0] m_lo = m_i[ML-1:0];
  wire [MH-1:0] m_hi = m_i[MW-1:ML];

  assign p00_o = {{ML{1'b0}}, a_lo} * {{H{1'b0}}, m_lo};
  assign p01_o = {{MH{1'b0}}, a_lo} * {{H{1'b0}}, m_hi};
  assign p10_o = {{ML{1'b0}}, a_hi} * {{H{1'b0}}, m_lo};
  assign p11_o = {{MH{1'b0}}, a_hi} * {{H{1'b0}}, m_hi};

endmodule

`default_nettype wire
