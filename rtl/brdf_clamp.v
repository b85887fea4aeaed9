// The output stage: the sum already holds the rounding half, so dropping
// its SHIFT fraction bits rounds to nearest (ties up); a negative sum
// clamps to 0. No upper clamp: the sum is at most 2^(AF+2f) + 2^(AF+f-1),
// i.e. 1.0 after the shift.
`default_nettype none
`include "brdf_format.vh"

module brdf_clamp #(
  parameter  integer ProdW    = 1 + `BRDF_A_WORD + 2 * `BRDF_COS_FRAC - 1,
  parameter  integer CW       = `BRDF_COS_FRAC + 1,  // RG2: UQ1.f
  parameter  integer AFrac    = `BRDF_A_FRAC,
  parameter  integer OutW     = `BRDF_OUT_BITS,      // UQ1.f
  localparam integer COS_FRAC = CW - 1,
  localparam integer SHIFT    = AFrac + COS_FRAC     // sum fraction - output fraction
) (
  input  wire [ProdW-1:0] sum_i,   // two's complement, SQ.(AF+2f)
  output wire [OutW-1:0]  spec_o   // UQ1.f
);

  wire is_neg = sum_i[ProdW-1];

  assign spec_o = is_neg ? {OutW{1'b0}} : sum_i[SHIFT +: OutW];

  // Below SHIFT: dropped by the rounding. Above SHIFT + OutW (but the
  // sign): zero whenever the sum is not negative.
  wire unused_bits = ^{sum_i[SHIFT-1:0], sum_i[ProdW-2:SHIFT+OutW]};

endmodule

`default_nettype wire
