// One directed backpressure episode of brdf_stream (Squarings = 0), dumped
// as a VCD for the timing diagram docs/figures/stream_backpressure.svg
// (scripts/stream-figure draws it; docs/stream.md, "Picture").
//
// Edge c is the c-th rising edge of clk_i, from 0; the bench changes the
// inputs at the falling edges, so the values seen at edge c are those set
// at the falling edge before it. The episode:
//   edges 0, 1                      reset (rst_ni low)
//   from edge 2                     the source offers a new sample on every
//                                   clock (s_valid_i held until accepted)
//   edges StallFirst .. StallLast   the sink stalls (m_ready_i low)
//   otherwise                       the sink is ready
// The run ends after edge Edges - 1. Every transfer is printed, with the
// edge, so that the numbers in docs/stream.md can be read off a run; the
// results are checked against a bare brdf_block fed the same accepts.
// "PASS ..." or "FAIL ..." on stdout.
//
//   iverilog -g2012 -Pstream_episode_tb.PromFile='"<abs>/rom/a_coeffs.hex"' \
//            -Pstream_episode_tb.VcdFile='"episode.vcd"' \
//            -o episode.vvp -c rtl/brdf_stream.f tb/figures/stream_episode_tb.v
//   vvp -n episode.vvp
`default_nettype none
`include "brdf_format.vh"

module stream_episode_tb;

  parameter PromFile = "";
  parameter VcdFile  = "stream_episode.vcd";
  parameter integer StallFirst = 10;
  parameter integer StallLast  = 17;
  parameter integer Edges      = 28;
  localparam integer Squarings = 0;
  localparam integer QueueDepth = 64;

`define BRDF_STREAM_BENCH_REFERENCE
`include "tb/rtl/brdf_stream_bench.vh"

  integer edge_no = 0, sent = 0;

  // Rising edges at 5, 15, 25, ...: edge c at 10 c + 5.
  always #5 clk = ~clk;

  always @(posedge clk) begin
    queue_reference;
    if (s_valid && s_ready) begin
      $display("edge %0d: accept sample %0d (n %0d, cos %h)", edge_no, sent, s_n, s_cos);
      sent = sent + 1;
    end
    if (m_valid && m_ready) begin
      check_delivery;
      $display("edge %0d: deliver result %0d (spec %h)", edge_no, got, m_spec);
      got = got + 1;
    end
    if (edge_no == Edges - 1) begin
      $display("PASS %0d accepted, %0d delivered in %0d edges", sent, got, Edges);
      #5 $finish;  // at the falling edge after it
    end
    edge_no <= edge_no + 1;
  end

  // Sample i: n = i + 2, cos = 0x0e000 + i * 0x00100 (0.875 and up), so
  // that the results, about cos^n, differ and are far from 0.
  // A new one once the last has moved; edge_no is the edge to come.
  always @(negedge clk) begin
    if (edge_no >= 2) begin
      if (!s_valid || moved) begin
        s_valid <= 1'b1;
        s_n     <= sent + 2;
        s_cos   <= 18'h0e000 + sent * 18'h00100;
      end
      m_ready <= !(edge_no >= StallFirst && edge_no <= StallLast);
    end
  end

  initial begin
    $dumpfile(VcdFile);
    $dumpvars(1, dut);
    #22 rst_n = 1'b1;  // out of reset between edges 1 and 2
  end

endmodule

`default_nettype wire
