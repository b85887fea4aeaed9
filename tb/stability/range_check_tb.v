// The RTL's range checks under Icarus: a few clean cycles, then an
// out-of-range value forced into two registers of the datapath, one at a
// time; each must raise the block's $error naming the register
// (docs/stability.md). No check fires on the clean cycles
// (icarus_matches_verilator also requires a run free of errors).
`timescale 1ns / 1ps
`default_nettype none

module range_check_tb;
  parameter PromFile = "";

  reg         clk   = 1'b0;
  reg         rst_n = 1'b0;
  reg         valid = 1'b0;
  reg  [9:0]  n     = 10'd0;
  reg  [17:0] cos   = 18'd0;
  wire        out_valid;
  wire [16:0] spec;
  wire        range_err;

  brdf_block #(
    .PromFile (PromFile)
  ) dut (
    .clk_i       (clk),
    .rst_ni      (rst_n),
    .in_valid_i  (valid),
    .n_i         (n),
    .cos_i       (cos),
    .out_valid_o (out_valid),
    .spec_o      (spec),
    .range_err_o (range_err)
  );

  always #5 clk = ~clk;

  integer i;
  initial begin
    #12 rst_n = 1'b1;
    // n = 1000 (the largest a) over codes that include 1/2 (the most
    // negative c^2 - c), 1.0 and negative ones.
    for (i = 0; i < 64; i = i + 1) begin
      @(negedge clk);
      valid = 1'b1;
      n     = 10'd1000;
      cos   = i * 18'd2048 - 18'd4096;
    end
    @(negedge clk);
    $display("range_check_tb: clean cycles done");
    force dut.prod_q = 56'd1;  // positive: MUL2 is never above 0
    @(negedge clk);
    release dut.prod_q;
    @(negedge clk);
    force dut.c_q = 17'h1ffff;  // RG2 above 1.0
    @(negedge clk);
    release dut.c_q;
    repeat (8) @(negedge clk);
    $display("range_check_tb: done");
    $finish;
  end
endmodule

`default_nettype wire
