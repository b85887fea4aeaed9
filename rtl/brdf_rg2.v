// RG2 of the paper's Fig. 1: holds cos(gamma) saturated to [0, 1.0].
// cos_i is SQ1.f (sign, one integer bit, f = CosW - 2 fraction bits); the
// register is UQ1.f: cos <= 0 gives 0, cos >= 1.0 gives exactly 1.0.
`default_nettype none
`include "brdf_format.vh"

module brdf_rg2 #(
  parameter  integer CosW     = `BRDF_COS_BITS,
  localparam integer COS_FRAC = CosW - 2,      // sign + 1 integer bit
  localparam integer RG2_W    = COS_FRAC + 1   // 1 integer bit, no sign
) (
  input  wire            clk_i,
  input  wire            rst_ni,
  input  wire [CosW-1:0] cos_i,
  output wire [RG2_W-1:0] c_o
);

  localparam [RG2_W-1:0] ONE = {1'b1, {COS_FRAC{1'b0}}};

  // Below 0 when the sign bit is set; at or above 1.0 when the integer bit
  // is set on a non-negative code. Zero passes through as 0.
  wire             is_neg = cos_i[CosW-1];
  wire             is_big = cos_i[CosW-2];
  reg  [RG2_W-1:0] c_d;
  reg  [RG2_W-1:0] c_q;

  always @* begin
    if (is_neg) begin
      c_d = {RG2_W{1'b0}};
    end else if (is_big) begin
      c_d = ONE;
    end else begin
      c_d = cos_i[RG2_W-1:0];
    end
  end

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      c_q <= {RG2_W{1'b0}};
    end else begin
      c_q <= c_d;
    end
  end

  assign c_o = c_q;

endmodule

`default_nettype wire
