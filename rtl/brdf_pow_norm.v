// NORM of the pow unit (docs/pow.md): the saturated cos c, UQ1.f, written
// as 2^(f - lz) (1 + m / 2^f): lz leading zeros of the f + 1 bits of c
// (0 for c = 1.0, f for c = 1 LSB) and the f bits below the leading one.
// c = 0 has no leading one: live_o is 0 (then lz_o and mant_o are 0), 1 for
// every other c.
`default_nettype none

module brdf_pow_norm #(
  parameter  integer CW   = 17,   // c: UQ1.f
  parameter  integer LzW  = 5,    // lz: 0 .. CW - 1
  localparam integer MANT_W = CW - 1
) (
  input  wire [CW-1:0]     c_i,
  output reg  [LzW-1:0]    lz_o,
  output wire [MANT_W-1:0] mant_o,
  output wire              live_o
);

  localparam integer   TOP     = CW - 1;
  localparam [LzW-1:0] TOP_BIT = TOP[LzW-1:0];

  // The leading one: the highest set bit wins, so scan upwards and let each
  // set bit overwrite the count of the bits below it.
  integer b;
  always @* begin
    lz_o = {LzW{1'b0}};
    for (b = 0; b < CW; b = b + 1) begin
      if (c_i[b]) lz_o = TOP_BIT - b[LzW-1:0];
    end
  end

  // c shifted left until its leading one sits at bit CW - 1; below it, m.
  wire [CW-1:0] c_shifted = c_i << lz_o;

  assign mant_o = c_shifted[MANT_W-1:0];
  assign live_o = |c_i;

  // The leading one itself (0 only for c = 0).
  wire unused_bits = c_shifted[CW-1];

endmodule

`default_nettype wire
