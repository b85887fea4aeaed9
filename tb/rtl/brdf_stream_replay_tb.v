// Icarus replay of a stream lockstep run: Icarus and Verilator on the same
// stimulus. `brdf-lockstep --stream --vectors-out P` writes the inputs of
// every clock edge to P.stim and the Verilated brdf_stream's outputs after
// that edge to P.out; this bench drives P.stim into brdf_stream and writes
// its outputs in P.out's format, so that tb/icarus/run_icarus.cmake compares
// the two files line by line.
//
//   P.stim  rst_n s_valid s_n(hex) s_cos(hex) m_ready      one line an edge
//   P.out   s_ready m_valid m_range_err m_spec(hex)        after that edge
//
//   vvp -n tb.vvp +stim=P.stim +out=icarus.out
//
// OutReg (brdf_stream_bench.vh) must be the recording's (--out-reg).
`default_nettype none
`include "brdf_format.vh"

module brdf_stream_replay_tb;

  parameter PromFile = "";
  parameter integer Squarings = 0;

`include "tb/rtl/brdf_stream_bench.vh"

  reg [1023:0] stim_path, out_path;
  integer stim, out, fields, edges;
  integer r, v, n, c, m;

  initial begin
    if (!$value$plusargs("stim=%s", stim_path) || !$value$plusargs("out=%s", out_path)) begin
      $display("FAIL: expected +stim=<file> and +out=<file>");
      $finish;
    end
    stim = $fopen(stim_path, "r");
    out = $fopen(out_path, "w");
    if (stim == 0 || out == 0) begin
      $display("FAIL: cannot open %0s or %0s", stim_path, out_path);
      $finish;
    end
    edges = 0;
    fields = $fscanf(stim, "%d %d %h %h %d\n", r, v, n, c, m);
    while (fields == 5) begin
      // Inputs change while the clock is low, as the lockstep drives them
      // on the falling edge; outputs are read 1 ns after the rising edge.
      rst_n = r[0];
      s_valid = v[0];
      s_n = n[`BRDF_N_BITS-1:0];
      s_cos = c[`BRDF_COS_BITS-1:0];
      m_ready = m[0];
      #5 clk = 1'b1;
      #1 $fwrite(out, "%b %b %b %h\n", s_ready, m_valid, m_range_err, m_spec);
      #4 clk = 1'b0;
      edges = edges + 1;
      fields = $fscanf(stim, "%d %d %h %h %d\n", r, v, n, c, m);
    end
    if (!$feof(stim)) $display("FAIL: %0s: line %0d: expected 5 fields", stim_path, edges + 1);
    else $display("PASS: %0d edges replayed", edges);
    $fclose(out);
    $finish;
  end

endmodule

`default_nettype wire
