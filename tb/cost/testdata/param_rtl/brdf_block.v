// A stand-in for rtl/brdf_block.v with the Pipeline parameter, for the
// checks that the timing harness hands it on (cost.harness_passes_*,
// cost.pnr_passes_*): the block's ports, and elaboration stops, naming the
// rule, unless Pipeline is `EXPECT_PIPELINE (1 unless defined).
`default_nettype none
`include "brdf_format.vh"
`ifndef EXPECT_PIPELINE
`define EXPECT_PIPELINE 1
`endif

module brdf_block #(
  parameter integer NW        = `BRDF_N_BITS,
  parameter integer CosW      = `BRDF_COS_BITS,
  parameter integer AW        = `BRDF_A_WORD,
  parameter integer AFrac     = `BRDF_A_FRAC,
  parameter integer OutW      = `BRDF_OUT_BITS,
  parameter         PromFile  = "",
  parameter integer Squarings = 0,
  parameter         PromStyle = "file",
  parameter integer Pipeline  = 0
) (
  input  wire            clk_i,
  input  wire            rst_ni,
  input  wire            in_valid_i,
  input  wire [NW-1:0]   n_i,
  input  wire [CosW-1:0] cos_i,
  output wire            out_valid_o,
  output wire [OutW-1:0] spec_o,
  output wire            range_err_o
);

  assign out_valid_o = in_valid_i;
  assign spec_o      = cos_i[OutW-1:0];
  assign range_err_o = 1'b0;

  if (Pipeline != `EXPECT_PIPELINE) begin : g_pipeline
    brdf_block_stub_Pipeline_is_not_EXPECT_PIPELINE bad_pipeline ();
  end

endmodule

`default_nettype wire
