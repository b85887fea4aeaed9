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
  localparam integer QueueDepth = Samples;

`define BRDF_STREAM_BENCH_REFERENCE
`include "tb/rtl/brdf_stream_bench.vh"

  integer sent = 0, cycle = 0, seed = 1;

  always #5 clk = ~clk;

  always @(posedge clk) begin
    cycle <= cycle + 1;
    queue_reference;
    if (m_valid && m_ready) begin
      check_delivery;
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
      if (!s_valid || moved) begin
        s_valid <= (sent < Samples) && ($random(seed) % 4 != 0);
        s_n     <= $random(seed);
        s_cos   <= $random(seed);
      end
      m_ready <= (cycle < 4 * Samples) ? ($random(seed) % 3 != 0) : 1'b1;
    end
  end

  initial begin
    #12 rst_n = 1'b1;
  end

endmodule

`default_nettype wire
