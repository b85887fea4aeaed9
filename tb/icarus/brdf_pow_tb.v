// The log2/exp2 pow unit (rtl/brdf_pow.f) under Icarus, on the stimulus of
// unit_trace.vh, every edge written as one line; brdf-pow-exhaustive
// --check-trace compares every line with the golden model at the latency
// that model defines (run_icarus.cmake, UNIT=pow).
//
//   vvp -n tb.vvp +out=FILE [+seed=S] [+edges=N]
`default_nettype none
`include "brdf_format.vh"

module brdf_pow_tb;

  // brdf_pow's precision parameters and tables: those of one configuration
  // (rom/pow/<id>.json), set with iverilog -P.
  parameter integer Degree     = 1;
  parameter integer Log2Index  = 5;
  parameter integer Log2Frac   = 18;
  parameter integer Exp2InFrac = 13;
  parameter integer Exp2Index  = 4;
  parameter integer Exp2Frac   = 18;
  parameter         Log2File   = "";
  parameter         Exp2File   = "";

`include "tb/icarus/unit_trace.vh"

  brdf_pow #(
    .Degree (Degree), .Log2Index (Log2Index), .Log2Frac (Log2Frac),
    .Exp2InFrac (Exp2InFrac), .Exp2Index (Exp2Index), .Exp2Frac (Exp2Frac),
    .Log2File (Log2File), .Exp2File (Exp2File)
  ) dut (
    .clk_i (clk), .rst_ni (rst_n), .in_valid_i (in_valid), .n_i (n), .cos_i (cos),
    .out_valid_o (out_valid), .spec_o (spec), .range_err_o (range_err)
  );

endmodule

`default_nettype wire
