// A testbench as a user of brdf_block writes it, built by Verilator through
// the file list alone, from the repository root (ctest
// rtl_user_flow_verilator, tb/rtl/run_user_flow.cmake):
//
//   $ verilator --binary --timing -f rtl/brdf_block.f -GPromFile='"rom/a_coeffs.hex"' \
//       tb/rtl/user_flow_tb.sv --top-module user_flow_tb
//   $ obj_dir/Vuser_flow_tb
//
// PromFile is this top's parameter, passed on to the block, and is read at
// run time relative to the working directory. The bench drives corner cases
// and then pseudo-random samples, with bubbles, and prints one line per
// result, with the inputs that produced it:
//   user_flow_tb: n <hex> cos <hex> spec <hex> range_err <0|1>
// and at the end "user_flow_tb: <count> results"; brdf-user-flow-check
// compares every line with the golden datapath. The latency and the order of
// the results are checked here.
`default_nettype none
`include "brdf_format.vh"

module user_flow_tb #(
  parameter PromFile = ""
);

  localparam int NW      = `BRDF_N_BITS;
  localparam int CosW    = `BRDF_COS_BITS;
  localparam int OutW    = `BRDF_OUT_BITS;
  localparam int Latency = `BRDF_LATENCY;
  localparam int Random  = 3000;  // samples after the corners

  // n at and beyond both ends of 1..1000; cos at 0, 1.0, beyond both ends
  // and in between. Every pair is a sample.
  localparam int NCorners   = 12;
  localparam int CosCorners = 10;
  localparam logic [NW-1:0] CornerN [NCorners] = '{
    10'd0, 10'd1, 10'd2, 10'd3, 10'd10, 10'd100, 10'd500, 10'd999, 10'd1000, 10'd1001,
    10'd1022, 10'd1023
  };
  localparam logic [CosW-1:0] CornerCos [CosCorners] = '{
    18'h00000, 18'h00001, 18'h08000, 18'h0b505, 18'h0ffff, 18'h10000, 18'h10001, 18'h1ffff,
    18'h20000, 18'h3ffff
  };
  localparam int Samples = NCorners * CosCorners + Random;

  logic            clk      = 1'b0;
  logic            rst_n    = 1'b1;
  logic            in_valid = 1'b0;
  logic [NW-1:0]   n        = '0;
  logic [CosW-1:0] cos      = '0;
  wire             out_valid;
  wire [OutW-1:0]  spec;
  wire             range_err;

  brdf_block #(
    .PromFile (PromFile)
  ) dut (
    .clk_i       (clk),
    .rst_ni      (rst_n),
    .in_valid_i  (in_valid),
    .n_i         (n),
    .cos_i       (cos),
    .out_valid_o (out_valid),
    .spec_o      (spec),
    .range_err_o (range_err)
  );

  initial forever #5 clk = ~clk;

  // xorshift32: the same samples in every run.
  logic [31:0] rnd = 32'h2545_f491;
  function automatic logic [31:0] next(logic [31:0] x);
    x = x ^ (x << 13);
    x = x ^ (x >> 17);
    return x ^ (x << 5);
  endfunction

  // The samples taken, and the cycle each was taken in, oldest first.
  logic [NW-1:0]   sent_n   [$];
  logic [CosW-1:0] sent_cos [$];
  int              sent_at  [$];

  int sent    = 0;
  int results = 0;
  int cycle   = 0;

  // Inputs change and outputs are read at the falling edge, half a cycle
  // away from the block's registers.
  initial begin
    #1 rst_n = 1'b0;  // an edge the asynchronous reset sees
    repeat (2) @(negedge clk);
    rst_n = 1'b1;
    while (results < Samples) begin
      @(negedge clk);
      cycle++;
      if (cycle > 2 * Samples + 100) $fatal(1, "user_flow_tb: %0d results of %0d", results, Samples);
      if (out_valid) begin
        if (sent_n.size() == 0) $fatal(1, "user_flow_tb: a result with no sample taken");
        if (cycle - sent_at[0] != Latency)
          $fatal(1, "user_flow_tb: result %0d after %0d cycles, expected %0d", results,
                 cycle - sent_at[0], Latency);
        $display("user_flow_tb: n %03h cos %05h spec %05h range_err %0d", sent_n[0], sent_cos[0],
                 spec, range_err);
        void'(sent_n.pop_front());
        void'(sent_cos.pop_front());
        void'(sent_at.pop_front());
        results++;
      end
      rnd = next(rnd);
      // Every fifth cycle on average a bubble, whose inputs must not show.
      in_valid = sent < Samples && rnd[31:29] > 3'd1;
      if (sent < NCorners * CosCorners) begin
        n   = CornerN[sent / CosCorners];
        cos = CornerCos[sent % CosCorners];
      end else begin
        n   = rnd[9:0];
        // Mostly 0 .. 1.0, now and then any code (negative, above 1.0).
        cos = rnd[28] ? rnd[27:10] : {2'b00, rnd[25:10]};
      end
      if (in_valid) begin
        sent_n.push_back(n);
        sent_cos.push_back(cos);
        sent_at.push_back(cycle);
        sent++;
      end
    end
    $display("user_flow_tb: %0d results", results);
    $finish;
  end

endmodule

`default_nettype wire
