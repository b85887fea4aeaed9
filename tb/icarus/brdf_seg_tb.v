// The segmented quadratic (rtl/brdf_seg.f, docs/seg.md) under Icarus, on
// the stimulus of unit_trace.vh, every edge written as one line;
// brdf-seg-exhaustive --check-trace compares every line with the golden
// model at its latency (run_icarus.cmake, UNIT=seg).
//
//   vvp -n tb.vvp +out=FILE [+seed=S] [+edges=N]
`default_nettype none
`include "brdf_format.vh"

module brdf_seg_tb;

  // brdf_seg's image (rom/seg/seg8.hex) and PROM style, set with iverilog -P.
  parameter PromFile  = "";
  parameter PromStyle = "file";

`include "tb/icarus/unit_trace.vh"

  // The unit's module: brdf_seg, or the mutation tests' netlist wrapper
  // (-DBRDF_SEG_MODULE=brdf_seg_seg8, tb/mutation/rtl_mutants.sh).
`ifndef BRDF_SEG_MODULE
`define BRDF_SEG_MODULE brdf_seg
`endif
  `BRDF_SEG_MODULE #(.PromFile (PromFile), .PromStyle (PromStyle)) dut (
    .clk_i (clk), .rst_ni (rst_n), .in_valid_i (in_valid), .n_i (n), .cos_i (cos),
    .out_valid_o (out_valid), .spec_o (spec), .range_err_o (range_err)
  );

endmodule

`default_nettype wire
