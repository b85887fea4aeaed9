// Timing harness of the stream wrapper (the "stream" rows of configs.txt),
// as brdf_timing_harness.v is the block's: brdf_stream behind registers on
// both sides, four pins. s_valid_i and m_ready_i come from the shift
// register beside n and cos; s_ready_o and m_valid_o go into the XOR with
// the results, so it adds one flip-flop more than the block's harness. The
// wrapper has the default widths only.
`default_nettype none
`include "brdf_format.vh"

module brdf_stream_timing_harness #(
  parameter integer Squarings = 0,
  parameter         PromFile  = ""
) (
  input  wire clk_i,
  input  wire rst_ni,
  input  wire din_i,
  output wire dout_o
);

  localparam integer NW    = `BRDF_N_BITS;
  localparam integer CosW  = `BRDF_COS_BITS;
  localparam integer OutW  = `BRDF_OUT_BITS;
  localparam integer IN_W  = 2 + NW + CosW;  // s_valid_i, m_ready_i, s_n_i, s_cos_i
  localparam integer OUT_W = 3 + OutW;       // s_ready_o, m_valid_o, m_range_err_o, m_spec_o

  reg  [IN_W-1:0]  shift_q;
  wire [IN_W-1:0]  shift_d = {shift_q[IN_W-2:0], din_i};
  wire             s_ready, m_valid, m_range_err;
  wire [OutW-1:0]  m_spec;
  wire [OUT_W-1:0] outs = {s_ready, m_valid, m_range_err, m_spec};
  wire             dout_d = ^outs;
  reg              dout_q;

  brdf_stream #(
    .PromFile  (PromFile),
    .Squarings (Squarings)
  ) dut (
    .clk_i         (clk_i),
    .rst_ni        (rst_ni),
    .s_valid_i     (shift_q[IN_W-1]),
    .s_ready_o     (s_ready),
    .s_n_i         (shift_q[NW+CosW-1:CosW]),
    .s_cos_i       (shift_q[CosW-1:0]),
    .m_valid_o     (m_valid),
    .m_ready_i     (shift_q[IN_W-2]),
    .m_spec_o      (m_spec),
    .m_range_err_o (m_range_err)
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
