// Timing harness of the pow rows of configs.txt, as brdf_timing_harness.v is
// the block's: brdf_pow (rtl/brdf_pow.v, the same ports as brdf_block)
// behind registers on both sides, four pins; its precision and its tables
// are parameters, which the flow sets per configuration.
`default_nettype none
`include "brdf_format.vh"

module brdf_pow_timing_harness #(
  parameter integer Degree     = 1,
  parameter integer Log2Index  = 5,
  parameter integer Log2Frac   = 18,
  parameter integer Exp2InFrac = 13,
  parameter integer Exp2Index  = 4,
  parameter integer Exp2Frac   = 18,
  parameter         Log2File   = "",
  parameter         Exp2File   = ""
) (
  input  wire clk_i,
  input  wire rst_ni,
  input  wire din_i,
  output wire dout_o
);

  localparam integer NW    = `BRDF_N_BITS;
  localparam integer CosW  = `BRDF_COS_BITS;
  localparam integer OutW  = `BRDF_OUT_BITS;
  localparam integer IN_W  = 1 + NW + CosW;  // in_valid_i, n_i, cos_i
  localparam integer OUT_W = 2 + OutW;       // out_valid_o, range_err_o, spec_o

  reg  [IN_W-1:0]  shift_q;
  wire [IN_W-1:0]  shift_d = {shift_q[IN_W-2:0], din_i};
  wire             out_valid;
  wire             range_err;
  wire [OutW-1:0]  spec;
  wire [OUT_W-1:0] outs = {out_valid, range_err, spec};
  wire             dout_d = ^outs;
  reg              dout_q;

  brdf_pow #(
    .Degree     (Degree),
    .Log2Index  (Log2Index),
    .Log2Frac   (Log2Frac),
    .Exp2InFrac (Exp2InFrac),
    .Exp2Index  (Exp2Index),
    .Exp2Frac   (Exp2Frac),
    .Log2File   (Log2File),
    .Exp2File   (Exp2File)
  ) dut (
    .clk_i       (clk_i),
    .rst_ni      (rst_ni),
    .in_valid_i  (shift_q[IN_W-1]),
    .n_i         (shift_q[NW+CosW-1:CosW]),
    .cos_i       (shift_q[CosW-1:0]),
    .out_valid_o (out_valid),
    .spec_o      (spec),
    .range_err_o (range_err)
  );

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      shift_q <= {IN_W{1'b0}};
      dout_q  <= 1'b0;
    end else begin
      shift_q <= shift_d;
      dout_q  <= dout_d;
    end
  end

  assign dout_o = dout_q;

endmodule

`default_nettype wire
