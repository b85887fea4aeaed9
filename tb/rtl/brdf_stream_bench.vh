// What the stream wrapper's Icarus benches share (tb/rtl/brdf_stream_tb.v,
// tb/rtl/brdf_stream_replay_tb.v, tb/figures/stream_episode_tb.v), included
// in the bench's module body after its parameters PromFile and Squarings
// (from the repository root: `include "tb/rtl/brdf_stream_bench.vh"): the
// parameter OutReg, the wrapper's, 0 unless the command line sets it
// (-P<bench>.OutReg=1; here, so that a bench that names no OutReg keeps the
// fall-through wrapper whatever the wrapper's default), the wrapper's
// inputs, held in reset with no sample and no ready, its outputs, and the
// wrapper itself as dut. A bench that defines
// BRDF_STREAM_BENCH_REFERENCE before the include gets beside it a bare
// brdf_block, ref_block, fed every sample the wrapper accepts at once
// (ref_valid, ref_spec, ref_range_err); moved, whether the last rising
// edge of clk moved a sample into the wrapper; and the queue of the
// reference's results (QueueDepth deep, a localparam of the bench), with
// got, the number of results the wrapper has delivered. At a rising edge
// the bench calls queue_reference first, then check_delivery for a result
// the wrapper delivers there, before it counts it in got.

  parameter integer OutReg = 0;
  localparam integer OutW = `BRDF_OUT_BITS;

  reg                        clk = 1'b0;
  reg                        rst_n = 1'b0;
  reg                        s_valid = 1'b0;
  reg  [`BRDF_N_BITS-1:0]    s_n = 0;
  reg  [`BRDF_COS_BITS-1:0]  s_cos = 0;
  reg                        m_ready = 1'b0;
  wire                       s_ready, m_valid, m_range_err;
  wire [OutW-1:0]            m_spec;

  brdf_stream #(.PromFile(PromFile), .Squarings(Squarings), .OutReg(OutReg)) dut (
    .clk_i (clk), .rst_ni (rst_n),
    .s_valid_i (s_valid), .s_ready_o (s_ready), .s_n_i (s_n), .s_cos_i (s_cos),
    .m_valid_o (m_valid), .m_ready_i (m_ready), .m_spec_o (m_spec), .m_range_err_o (m_range_err)
  );

`ifdef BRDF_STREAM_BENCH_REFERENCE
  wire                       ref_valid, ref_range_err;
  wire [OutW-1:0]            ref_spec;

  brdf_block #(.PromFile(PromFile), .Squarings(Squarings)) ref_block (
    .clk_i (clk), .rst_ni (rst_n), .in_valid_i (s_valid & s_ready), .n_i (s_n), .cos_i (s_cos),
    .out_valid_o (ref_valid), .spec_o (ref_spec), .range_err_o (ref_range_err)
  );

  reg moved = 1'b0;
  always @(posedge clk) moved <= s_valid && s_ready;

  reg [OutW:0] expected [0:QueueDepth-1];
  integer queued = 0, got = 0;

  task queue_reference;
    if (ref_valid) begin
      expected[queued] = {ref_range_err, ref_spec};
      queued = queued + 1;
    end
  endtask

  // Every result the wrapper delivers must be the next of the queue.
  task check_delivery;
    if (got >= queued || {m_range_err, m_spec} !== expected[got]) begin
      $display("FAIL result %0d: %h, expected %h", got, {m_range_err, m_spec}, expected[got]);
      $finish;
    end
  endtask
`undef BRDF_STREAM_BENCH_REFERENCE
`endif
