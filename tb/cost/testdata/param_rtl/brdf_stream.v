// A stand-in for rtl/brdf_stream.v with the Pipeline and OutReg parameters,
// for the checks that the timing harness hands them on
// (cost.harness_passes_*, cost.pnr_passes_*): the wrapper's ports, and
// elaboration stops, naming the rule, unless Pipeline is `EXPECT_PIPELINE
// and OutReg `EXPECT_OUT_REG (1 and 1 unless defined).
`default_nettype none
`include "brdf_format.vh"
`ifndef EXPECT_PIPELINE
`define EXPECT_PIPELINE 1
`endif
`ifndef EXPECT_OUT_REG
`define EXPECT_OUT_REG 1
`endif

module brdf_stream #(
  parameter         PromFile  = "",
  parameter integer Squarings = 0,
  parameter         PromStyle = "file",
  parameter integer Pipeline  = 0,
  parameter integer OutReg    = 0
) (
  input  wire                      clk_i,
  input  wire                      rst_ni,
  input  wire                      s_valid_i,
  output wire                      s_ready_o,
  input  wire [`BRDF_N_BITS-1:0]   s_n_i,
  input  wire [`BRDF_COS_BITS-1:0] s_cos_i,
  output wire                      m_valid_o,
  input  wire                      m_ready_i,
  output wire [`BRDF_OUT_BITS-1:0] m_spec_o,
  output wire                      m_range_err_o
);

  assign s_ready_o     = m_ready_i;
  assign m_valid_o     = s_valid_i;
  assign m_spec_o      = s_cos_i[`BRDF_OUT_BITS-1:0];
  assign m_range_err_o = 1'b0;

  if (Pipeline != `EXPECT_PIPELINE) begin : g_pipeline
    brdf_stream_stub_Pipeline_is_not_EXPECT_PIPELINE bad_pipeline ();
  end
  if (OutReg != `EXPECT_OUT_REG) begin : g_out_reg
    brdf_stream_stub_OutReg_is_not_EXPECT_OUT_REG bad_out_reg ();
  end

endmodule

`default_nettype wire
