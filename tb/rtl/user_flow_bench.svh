// What the user-flow benches share (tb/rtl/user_flow_tb.sv,
// tb/rtl/user_flow_stream_tb.sv), included at the top of the bench's module
// body from the repository root, where the README's Verilator command runs:
// `include "tb/rtl/user_flow_bench.svh". The bench gives step(), what it
// does at each falling edge (inputs change and outputs are read there, half
// a cycle away from the design's registers), and starts the run with
// run(<bench's name>, <samples>, <the most cycles it may take>, <seed>).
//
// The widths of brdf_format.vh; the clock and the reset, named as the
// design's ports (clk_i, rst_ni) so that the bench connects the design by
// name; xorshift32 random numbers; the queue of the samples taken and not
// yet answered; and the run, whose lines brdf-user-flow-check reads:
//   <name>: n <hex> cos <hex> spec <hex> range_err <0|1>
// one per result, with the inputs of the sample it answers, then
//   <name>: <count> results

  localparam int NW   = `BRDF_N_BITS;
  localparam int CosW = `BRDF_COS_BITS;
  localparam int OutW = `BRDF_OUT_BITS;

  logic clk_i  = 1'b0;
  logic rst_ni = 1'b1;

  initial forever #5 clk_i = ~clk_i;

  // xorshift32: the same numbers in every run.
  function automatic logic [31:0] next(logic [31:0] x);
    x = x ^ (x << 13);
    x = x ^ (x >> 17);
    return x ^ (x << 5);
  endfunction

  // The samples taken and not yet answered, and the cycle each was taken
  // in, oldest first.
  logic [NW-1:0]   sent_n   [$];
  logic [CosW-1:0] sent_cos [$];
  int              sent_at  [$];

  int          sent    = 0;
  int          results = 0;
  int          cycle   = 0;
  string       name;  // the bench's, at the start of every line printed
  logic [31:0] rnd;   // this cycle's random number

  function automatic void take(logic [NW-1:0] n, logic [CosW-1:0] cos);
    sent_n.push_back(n);
    sent_cos.push_back(cos);
    sent_at.push_back(cycle);
    sent++;
  endfunction

  function automatic void check_waiting();
    if (sent_n.size() == 0) $fatal(1, "%s: a result with no sample taken", name);
  endfunction

  // The cycles since the oldest sample not yet answered was taken.
  function automatic int age();
    check_waiting();
    return cycle - sent_at[0];
  endfunction

  // Prints a result with the inputs of the oldest sample, which it answers.
  function automatic void answer(logic [OutW-1:0] spec, logic range_err);
    check_waiting();
    $display("%s: n %03h cos %05h spec %05h range_err %0d", name, sent_n[0], sent_cos[0], spec,
             range_err);
    void'(sent_n.pop_front());
    void'(sent_cos.pop_front());
    void'(sent_at.pop_front());
    results++;
  endfunction

  // The reset, then at every falling edge a new random number and step(),
  // until samples results; past cycles cycles the run fails.
  task automatic run(string bench, int samples, int cycles, logic [31:0] seed);
    name = bench;
    rnd  = seed;
    #1 rst_ni = 1'b0;  // an edge the asynchronous reset sees
    repeat (2) @(negedge clk_i);
    rst_ni = 1'b1;
    while (results < samples) begin
      @(negedge clk_i);
      cycle++;
      if (cycle > cycles) $fatal(1, "%s: %0d results of %0d", name, results, samples);
      rnd = next(rnd);
      step();
    end
    $display("%s: %0d results", name, results);
    $finish;
  endtask
