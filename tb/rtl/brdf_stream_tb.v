// Icarus check of brdf_stream: a random source and sink around the wrapper
// and, beside it, a free-running brdf_block fed every accepted sample at once,
// whose results are queued; every result the wrapper delivers must be the
// next of that queue, and all of them come out. Exit by $finish, "PASS" or
// "FAIL ..." on stdout.
//
//   iverilog -g2012 -Pbrdf_stream_tb.PromFile='"<abs>/rom/a_coeffs.hex"' \
//            -o tb.vvp -c rtl/brdf_stream.f tb/rtl/brdf_stream_tb.v && vvp -n tb.vvp
`default_nettype none
`include "brdf_format.vh"

module brdf_stream_tb;

  parameter PromFile = "";
  parameter integer Squarings = 0;
  localparam integer Samples = 200;
  localparam integer OutW = `BRDF_OUT_BITS;

  reg                        clk = 1'b0;
  reg                        rst_n = 1'b0;
  reg                        s_valid = 1'b0;
  reg  [`BRDF_N_BITS-1:0]    s_n = 0;
  reg  [`BRDF_COS_BITS-1:0]  s_cos = 0;
  reg                        m_ready = 1'b0;
  wire                       s_ready, m_valid, m_range_err;
  wire [OutW-1:0]            m_spec;
  wire                       ref_valid, ref_range_err;
  wire [OutW-1:0]            ref_spec;

  brdf_stream #(.PromFile(PromFile), .Squarings(Squarings)) dut (
    .clk_i (clk), .rst_ni (rst_n),
    .s_valid_i (s_valid), .s_ready_o (s_ready), .s_n_i (s_n), .s_cos_i (s_cos),
    .m_valid_o (m_valid), .m_ready_i (m_ready), .m_spec_o (m_spec), .m_range_err_o (m_range_err)
  );

  brdf_block #(.PromFile(PromFile), .Squarings(Squarings)) ref_block (
    .clk_i (clk), .rst_ni (rst_n), .in_valid_i (s_valid & s_ready), .n_i (s_n), .cos_i (s_cos),
    .out_valid_o (ref_valid), .spec_o (ref_spec), .range_err_o (ref_range_err)
  );

  reg [OutW:0] expected [0:Samples-1];
  integer sent = 0, queued = 0, got = 0, cycle = 0, seed = 1;

  always #5 clk = ~clk;

  always @(posedge clk) begin
    cycle <= cycle + 1;
    if (ref_valid) begin
      expected[queued] = {ref_range_err, ref_spec};
      queued = queued + 1;
    end
    if (m_valid && m_ready) begin
      if (got >= queued || {m_range_err, m_spec} !== expected[got]) begin
        $display("FAIL result %0d: %h, expected %h", got, {m_range_err, m_spec}, expected[got]);
        $finish;
      end
      got = got + 1;
    end
    if (s_valid && s_ready) sent = sent + 1;
    if (got == Samples) begin
      $display("PASS %0d samples in %0d cycles", got, cycle);
      $finish;
    end
    if (cycle > 20 * Samples) begin
      $display("FAIL stuck: %0d sent, %0d delivered", sent, got);
      $finish;
    end
  end

  // New inputs after each edge: a held valid keeps its sample (AXI).
  always @(negedge clk) begin
    if (rst_n) begin
      if (!s_valid || s_ready_seen) begin
        s_valid <= (sent < Samples) && ($random(seed) % 4 != 0);
        s_n     <= $random(seed);
        s_cos   <= $random(seed);
      end
      m_ready <= (cycle < 4 * Samples) ? ($random(seed) % 3 != 0) : 1'b1;
    end
  end

  // Whether the last edge moved the sample (sampled at the edge).
  reg s_ready_seen = 1'b0;
  always @(posedge clk) s_ready_seen <= s_valid && s_ready;

  initial begin
    #12 rst_n = 1'b1;
  end

endmodule

`default_nettype wire
