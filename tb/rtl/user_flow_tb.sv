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
// the results are checked here. The clock, the reset, the random numbers,
// the queue of samples and the run are those of user_flow_stream_tb.sv too,
// in tb/rtl/user_flow_bench.svh, which Verilator resolves against the
// working directory, the repository root, as it does the file list (not
// beside this file).
`default_nettype none
`include "brdf_format.vh"

module user_flow_tb #(
  parameter PromFile = ""
);

`include "tb/rtl/user_flow_bench.svh"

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

  // The block's other ports, connected by name.
  logic            in_valid_i = 1'b0;
  logic [NW-1:0]   n_i        = '0;
  logic [CosW-1:0] cos_i      = '0;
  wire             out_valid_o;
  wire [OutW-1:0]  spec_o;
  wire             range_err_o;

  brdf_block #(
    .PromFile (PromFile)
  ) dut (.*);

  // This cycle's result, then the next cycle's inputs.
  function automatic void step();
    if (out_valid_o) begin
      if (age() != Latency)
        $fatal(1, "%s: result %0d after %0d cycles, expected %0d", name, results, age(), Latency);
      answer(spec_o, range_err_o);
    end
    // Every fifth cycle on average a bubble, whose inputs must not show.
    in_valid_i = sent < Samples && rnd[31:29] > 3'd1;
    if (sent < NCorners * CosCorners) begin
      n_i   = CornerN[sent / CosCorners];
      cos_i = CornerCos[sent % CosCorners];
    end else begin
      n_i   = rnd[9:0];
      // Mostly 0 .. 1.0, now and then any code (negative, above 1.0).
      cos_i = rnd[28] ? rnd[27:10] : {2'b00, rnd[25:10]};
    end
    if (in_valid_i) take(n_i, cos_i);
  endfunction

  initial run("user_flow_tb", Samples, 2 * Samples + 100, 32'h2545_f491);

endmodule

`default_nettype wire
